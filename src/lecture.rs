//! The lecture's sphere series, embedded in the binary so `povrs lecture` works from any
//! folder. The files themselves live under `scenes/lecture/`.

use crate::options::{AntialiasOptions, RenderOptions, Shading};

/// One scene of the series.
#[derive(Debug, Clone, Copy)]
pub struct LectureScene {
    /// File stem, also the output name (`phong-5` → `phong-5.png`).
    pub name: &'static str,
    /// What the image shows.
    pub caption: &'static str,
    /// Where the scene lives in the repository (used in messages).
    pub path: &'static str,
    /// The scene text.
    pub source: &'static str,
    /// Mesh shading used for this image.
    pub shading: Shading,
}

macro_rules! lecture_scene {
    ($name:literal, $caption:literal) => {
        lecture_scene!(
            $name,
            concat!("lecture/", $name, ".pov"),
            $caption,
            Shading::Pov
        )
    };
    ($name:literal, $file:expr, $caption:literal, $shading:expr) => {
        LectureScene {
            name: $name,
            caption: $caption,
            path: concat!("scenes/", $file),
            source: include_str!(concat!("../scenes/", $file)),
            shading: $shading,
        }
    };
}

/// The series in the lecture's order: Phong highlights, microfacet specular, then flat,
/// Gouraud and Phong shading of a triangle model (the Stanford bunny).
pub const SCENES: &[LectureScene] = &[
    lecture_scene!("phong-5", "finish { phong 1 phong_size 5 }"),
    lecture_scene!("phong-10", "finish { phong 1 phong_size 10 }"),
    lecture_scene!("phong-50", "finish { phong 1 phong_size 50 }"),
    lecture_scene!("specular-0.1", "finish { specular 1 roughness 0.1 }"),
    lecture_scene!("specular-0.5", "finish { specular 1 roughness 0.5 }"),
    lecture_scene!("specular-1.0", "finish { specular 1 roughness 1.0 }"),
    lecture_scene!(
        "bunny-flat",
        "bunny/bunny-flat.pov",
        "flat shading (face normals)",
        Shading::Pov
    ),
    lecture_scene!(
        "bunny-gouraud",
        "bunny/bunny-smooth.pov",
        "Gouraud shading (vertex colours, povrs)",
        Shading::Gouraud
    ),
    lecture_scene!(
        "bunny-phong",
        "bunny/bunny-smooth.pov",
        "Phong shading (interpolated normals)",
        Shading::Pov
    ),
];

/// How the series is rendered: 320×240 with POV-Ray's default anti-aliasing (`+A0.3 +R3`),
/// the same options as the `*-aa` references.
pub fn options() -> RenderOptions {
    RenderOptions {
        width: 320,
        height: 240,
        antialias: Some(AntialiasOptions::default()),
        ..Default::default()
    }
}
