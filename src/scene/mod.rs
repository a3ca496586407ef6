//! The scene stage: resolved camera, lights, objects and materials, with every transform
//! applied and every default filled in. Built from the syntax tree by [`build::build_scene`].

pub mod atmosphere;
pub mod build;
pub mod camera;
pub mod colour;
pub mod focal_blur;
pub mod geometry;
pub mod image_map;
pub mod interior;
pub mod light;
pub mod noise;
pub mod normal;
pub mod object;
pub mod pattern;
pub mod polysolve;
pub mod random;
pub mod settings;
pub mod shape;
pub mod spline;
pub mod texture;
pub mod transform;

pub use build::build_scene;
pub use camera::Camera;
pub use colour::Colour;
pub use light::LightSource;
pub use object::{Object, ObjectKind};
pub use settings::{GammaMode, GlobalSettings};
pub use shape::Shape;
pub use texture::{Finish, Pigment, Texture};

/// Everything needed to render an image.
#[derive(Debug, Clone, PartialEq)]
pub struct Scene {
    /// The camera.
    pub camera: Camera,
    /// Light sources in scene order (those of light groups left out).
    pub lights: Vec<LightSource>,
    /// The lights of each `light_group`, lighting only the objects whose
    /// [`ObjectFlags::light_group`](object::ObjectFlags::light_group) names the group.
    pub light_groups: Vec<Vec<LightSource>>,
    /// Objects in scene order, as POV-Ray links them to its frame: a union split into its
    /// children.
    pub objects: Vec<Object>,
    /// Colour of rays that hit nothing, as POV-Ray stores it for this gamma mode.
    pub background: Colour,
    /// Colour of rays that hit nothing when an alpha channel is written (`+UA`): the
    /// `background` as given, filter and transmit kept, or transparent black without one.
    pub background_alpha: Colour,
    /// The sky sphere, fogs and rainbows.
    pub atmosphere: atmosphere::Atmosphere,
    /// Scene-wide settings.
    pub settings: GlobalSettings,
}

impl Scene {
    /// Whether some surface has `crand`: its pixels then depend on every diffuse term
    /// traced before them in POV-Ray's order (one `crand` stream per tracer), so the
    /// image must be traced block after block on one thread.
    pub fn uses_crand(&self) -> bool {
        self.objects
            .iter()
            .any(|o| o.any_texture(&|t| t.finish.crand > 0.0))
    }
}
