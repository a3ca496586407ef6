//! The scene stage: resolved camera, lights, objects and materials, with every transform
//! applied and every default filled in. Built from the syntax tree by [`build::build_scene`].

pub mod build;
pub mod camera;
pub mod colour;
pub mod geometry;
pub mod image_map;
pub mod light;
pub mod mesh;
pub mod noise;
pub mod normal;
pub mod pattern;
pub mod settings;
pub mod shape;
pub mod spline;
pub mod texture;
pub mod transform;
pub mod triangle;

pub use build::build_scene;
pub use camera::Camera;
pub use colour::Colour;
pub use light::LightSource;
pub use settings::{GammaMode, GlobalSettings};
pub use shape::Shape;
pub use texture::{Finish, Pigment, Texture};

/// A renderable object: geometry plus appearance.
#[derive(Debug, Clone, PartialEq)]
pub struct Object {
    /// Geometry in world space.
    pub shape: Shape,
    /// Appearance.
    pub texture: Texture,
    /// A mesh's own textures (`texture_list`), selected per triangle.
    pub texture_list: Vec<Texture>,
    /// `no_shadow`: the object casts no shadow.
    pub no_shadow: bool,
}

impl Object {
    /// The texture of part `sub` (a mesh triangle may have its own).
    #[inline]
    pub fn texture_for(&self, sub: u32) -> &Texture {
        if let Shape::Mesh(m) = &self.shape
            && let Some(t) = m.triangles.get(sub as usize)
            && t.texture >= 0
        {
            return &self.texture_list[t.texture as usize];
        }
        &self.texture
    }

    /// The point at which `texture` evaluates its patterns for world point `p` of part
    /// `sub`: `p` itself, or `(u, v, 0)` for a `uv_mapping` texture on a mesh.
    #[inline]
    pub fn pattern_point(&self, texture: &Texture, sub: u32, p: glam::DVec3) -> glam::DVec3 {
        match (&self.shape, texture.uv_mapping) {
            (Shape::Mesh(m), true) => m.uv_at(sub as usize, p).extend(0.0),
            _ => p,
        }
    }

    /// True when no texture of the object lets light through.
    pub fn is_opaque(&self) -> bool {
        self.texture.pigment.is_opaque() && self.texture_list.iter().all(|t| t.pigment.is_opaque())
    }
}

/// Everything needed to render an image.
#[derive(Debug, Clone, PartialEq)]
pub struct Scene {
    /// The camera.
    pub camera: Camera,
    /// Light sources in scene order.
    pub lights: Vec<LightSource>,
    /// Objects in scene order.
    pub objects: Vec<Object>,
    /// Colour of rays that hit nothing, as POV-Ray stores it for this gamma mode.
    pub background: Colour,
    /// Scene-wide settings.
    pub settings: GlobalSettings,
}
