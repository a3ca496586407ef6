//! Surface appearance: `Pigment` (colour at a point), `Finish` (how light is reflected) and
//! the `Texture` that combines them, with POV-Ray 3.7's defaults.

use glam::Vec3;

use super::colour::Colour;
use super::transform::Transform;

/// Colour of a surface as a function of position.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Pigment {
    /// One colour everywhere (`pigment { color C }`).
    Solid(Colour),
}

impl Default for Pigment {
    /// An object without a pigment is black.
    fn default() -> Self {
        Pigment::Solid(Colour::default())
    }
}

impl Pigment {
    /// The pigment colour at a world point.
    pub fn colour_at(&self, _p: glam::DVec3) -> Colour {
        match self {
            Pigment::Solid(c) => *c,
        }
    }

    /// True when no point of the pigment lets light through.
    pub fn is_opaque(&self) -> bool {
        match self {
            Pigment::Solid(c) => c.is_opaque(),
        }
    }
}

/// Reflection properties (`finish { }`). Scalars are kept in single precision as POV-Ray
/// stores them.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Finish {
    /// Ambient factor per channel (default 0.1).
    pub ambient: Vec3,
    /// Emitted light per channel (default 0).
    pub emission: Vec3,
    /// Lambertian diffuse factor (default 0.6).
    pub diffuse: f32,
    /// Exponent on the diffuse cosine (default 1).
    pub brilliance: f32,
    /// Phong highlight amount (default 0).
    pub phong: f32,
    /// Phong exponent (default 40).
    pub phong_size: f32,
    /// Blinn specular highlight amount (default 0).
    pub specular: f32,
    /// Specular exponent, the reciprocal of `roughness` (default 1/0.05 = 20).
    pub specular_exponent: f32,
    /// How much highlights take the surface colour (default 0; `metallic` alone is 1).
    pub metallic: f32,
}

impl Default for Finish {
    fn default() -> Self {
        Finish {
            ambient: Vec3::splat(0.1),
            emission: Vec3::ZERO,
            diffuse: 0.6,
            brilliance: 1.0,
            phong: 0.0,
            phong_size: 40.0,
            specular: 0.0,
            specular_exponent: 1.0 / 0.05,
            metallic: 0.0,
        }
    }
}

/// A pigment and a finish, with the transform the texture has accumulated (its own
/// transforms followed by those of the object).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Texture {
    /// Surface colour.
    pub pigment: Pigment,
    /// Surface reflection.
    pub finish: Finish,
    /// Texture space → world.
    pub transform: Transform,
}
