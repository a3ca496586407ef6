//! The lecture's sphere series (highlights, bump mapping, an image-mapped globe), embedded in the binary so `povrs lecture` works from any
//! folder. The files themselves live under `scenes/lecture/`.

use crate::options::{AntialiasOptions, RenderOptions};

/// One scene of the series.
#[derive(Debug, Clone, Copy)]
pub struct LectureScene {
    /// File stem, also the output name (`phong-5` → `phong-5.png`).
    pub name: &'static str,
    /// What the image shows.
    pub caption: &'static str,
    /// The scene text.
    pub source: &'static str,
}

macro_rules! lecture_scene {
    ($name:literal, $caption:literal) => {
        LectureScene {
            name: $name,
            caption: $caption,
            source: include_str!(concat!("../scenes/lecture/", $name, ".pov")),
        }
    };
}

/// The series in the lecture's order: Phong highlights, then microfacet specular.
pub const SCENES: &[LectureScene] = &[
    lecture_scene!("phong-5", "finish { phong 1 phong_size 5 }"),
    lecture_scene!("phong-10", "finish { phong 1 phong_size 10 }"),
    lecture_scene!("phong-50", "finish { phong 1 phong_size 50 }"),
    lecture_scene!("specular-0.1", "finish { specular 1 roughness 0.1 }"),
    lecture_scene!("specular-0.5", "finish { specular 1 roughness 0.5 }"),
    lecture_scene!("specular-1.0", "finish { specular 1 roughness 1.0 }"),
    lecture_scene!("bumps-0.3", "normal { bumps 0.3 scale 0.2 }"),
    lecture_scene!("bumps-0.5", "normal { bumps 0.5 scale 0.1 }"),
    lecture_scene!("bumps-1", "normal { bumps 1 scale 0.05 }"),
    lecture_scene!(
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
