//! The lecture's sphere series (highlights, bump mapping, an image-mapped globe), embedded in the binary so `povrs lecture` works from any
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
    /// Manifest id of POV-Ray's render of the same image, when POV-Ray can make it
    /// (Gouraud shading has no POV-Ray equivalent).
    pub reference: Option<&'static str>,
    /// A short column label (`phong_size 5`, `flat`).
    pub label: &'static str,
}

macro_rules! lecture_scene {
    ($name:literal, $file:expr, $label:literal, $caption:literal, $shading:expr, $reference:expr) => {
        LectureScene {
            name: $name,
            caption: $caption,
            path: concat!("scenes/", $file),
            source: include_str!(concat!("../scenes/", $file)),
            shading: $shading,
            reference: $reference,
            label: $label,
        }
    };
    ($name:literal, $label:literal, $caption:literal) => {
        lecture_scene!(
            $name,
            concat!("lecture/", $name, ".pov"),
            $label,
            $caption,
            Shading::Pov,
            Some(concat!($name, "-aa"))
        )
    };
}

/// The series in the lecture's order: flat, Gouraud and Phong shading of a triangle model
/// (the Stanford bunny), the Phong highlight, microfacet specular, bump mapping, and a
/// photographic texture (the planisphere).
pub const SCENES: &[LectureScene] = &[
    lecture_scene!(
        "bunny-flat",
        "bunny/bunny-flat.pov",
        "bunny flat",
        "flat shading (face normals)",
        Shading::Pov,
        Some("bunny-flat-aa")
    ),
    lecture_scene!(
        "bunny-gouraud",
        "bunny/bunny-smooth.pov",
        "bunny Gouraud",
        "Gouraud shading (vertex colours, povrs)",
        Shading::Gouraud,
        None
    ),
    lecture_scene!(
        "bunny-phong",
        "bunny/bunny-smooth.pov",
        "bunny Phong",
        "Phong shading (interpolated normals)",
        Shading::Pov,
        Some("bunny-smooth-aa")
    ),
    lecture_scene!("phong-5", "phong_size 5", "finish { phong 1 phong_size 5 }"),
    lecture_scene!(
        "phong-10",
        "phong_size 10",
        "finish { phong 1 phong_size 10 }"
    ),
    lecture_scene!(
        "phong-50",
        "phong_size 50",
        "finish { phong 1 phong_size 50 }"
    ),
    lecture_scene!(
        "specular-0.1",
        "roughness 0.1",
        "finish { specular 1 roughness 0.1 }"
    ),
    lecture_scene!(
        "specular-0.5",
        "roughness 0.5",
        "finish { specular 1 roughness 0.5 }"
    ),
    lecture_scene!(
        "specular-1.0",
        "roughness 1.0",
        "finish { specular 1 roughness 1.0 }"
    ),
    lecture_scene!(
        "bumps-0.3",
        "bumps 0.3 scale 0.2",
        "normal { bumps 0.3 scale 0.2 }"
    ),
    lecture_scene!(
        "bumps-0.5",
        "bumps 0.5 scale 0.1",
        "normal { bumps 0.5 scale 0.1 }"
    ),
    lecture_scene!(
        "bumps-1",
        "bumps 1 scale 0.05",
        "normal { bumps 1 scale 0.05 }"
    ),
    lecture_scene!(
        "planisphere",
        "planisphere",
        "pigment { image_map { gif \"planisphere.gif\" map_type 1 } }"
    ),
];

/// Files the lecture scenes read, compiled into the binary so that `povrs lecture` works
/// from any folder: (file name, contents).
pub const EMBEDDED_FILES: &[(&str, &[u8])] = &[(
    "planisphere.gif",
    include_bytes!("../scenes/lecture/planisphere.gif"),
)];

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
