//! Rays and hits, in double precision as POV-Ray computes geometry.

use glam::DVec3;

/// A ray with a unit direction.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Ray {
    /// Start point.
    pub origin: DVec3,
    /// Unit direction.
    pub direction: DVec3,
}

impl Ray {
    /// A ray from `origin` along `direction` (expected normalised).
    pub fn new(origin: DVec3, direction: DVec3) -> Self {
        Ray { origin, direction }
    }

    /// The point at distance `t`.
    pub fn at(&self, t: f64) -> DVec3 {
        self.origin + self.direction * t
    }
}

/// The segments from an apex to the points of a quadrilateral (an area light's shadow
/// rays from one point), with the planes that bound them.
#[derive(Debug, Clone, Copy)]
pub struct Pyramid {
    /// Where every segment starts.
    pub apex: DVec3,
    /// The quadrilateral's corners, in order round it.
    pub corners: [DVec3; 4],
    /// Unit outward normals of the four sides, then of the base, and how far from the
    /// apex along each the pyramid reaches (0 for the sides).
    pub faces: [(DVec3, f64); 5],
    /// Rounding margin of the tests against it, in scene units.
    pub margin: f64,
}

/// POV-Ray's "is zero" tolerance.
pub const EPSILON: f64 = 1e-10;
/// Smallest distance a shape's own intersector accepts (`DEPTH_TOLERANCE`).
pub const DEPTH_TOLERANCE: f64 = 1e-6;
/// Smallest distance any object hit is accepted at (`MIN_ISECT_DEPTH`).
pub const MIN_ISECT_DEPTH: f64 = 1e-4;
/// Hits farther than this are ignored (`MAX_DISTANCE`).
pub const MAX_DISTANCE: f64 = 1e7;
/// Shadow-ray hits must be farther than this from both ends (`SHADOW_TOLERANCE`).
pub const SHADOW_TOLERANCE: f64 = 1e-3;
