//! `disc { <centre>, <normal>, radius [, hole radius] }` (POV-Ray `discs.cpp`): a flat
//! ring in the canonical plane `z = 0`, placed by a transform.

use glam::DVec3;

use super::{Bounds, Geometry};
use crate::scene::geometry::{DEPTH_TOLERANCE, EPSILON, MAX_DISTANCE, Ray};
use crate::scene::transform::{Transform, coordinate_transform};
use crate::sdl::ast::TransformOp;

/// POV-Ray's `SMALL_TOLERANCE`: half the thickness of a disc's bounding box.
const SMALL_TOLERANCE: f64 = 1e-3;

/// A disc or ring.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Disc {
    /// World-space unit normal.
    pub normal: DVec3,
    /// Square of the hole radius.
    pub inner2: f64,
    /// Square of the outer radius.
    pub outer2: f64,
    /// Canonical disc → world.
    pub transform: Transform,
}

impl Disc {
    /// The disc at `center` facing `normal` (not necessarily unit).
    pub fn new(center: DVec3, normal: DVec3, radius: f64, hole: f64) -> Disc {
        let normal = normal.normalize();
        Disc {
            normal,
            inner2: hole * hole,
            outer2: radius * radius,
            transform: coordinate_transform(center, normal, 1.0, 1.0),
        }
    }
}

impl Geometry for Disc {
    /// In disc space with a unit direction: `t = −P_z / D_z` (none when `|D_z| ≤ ε` or
    /// `t < 0`), hit when `hole² ≤ u² + v² ≤ radius²`; the world distance `t / |D|` must be
    /// in `(DEPTH_TOLERANCE, MAX_DISTANCE)` (POV-Ray `Disc::Intersect`).
    fn intersections(&self, ray: &Ray, hit: &mut dyn FnMut(f64, u32)) {
        let (p, d) = super::local_ray(&self.transform, ray);
        let len = d.length();
        let d = d * (1.0 / len);
        if d.z.abs() <= EPSILON {
            return;
        }
        let t = -p.z / d.z;
        if t < 0.0 {
            return;
        }
        let u = p.x + t * d.x;
        let v = p.y + t * d.y;
        let r2 = u * u + v * v;
        if r2 >= self.inner2 && r2 <= self.outer2 {
            let depth = t / len;
            if depth > DEPTH_TOLERANCE && depth < MAX_DISTANCE {
                hit(depth, 0);
            }
        }
    }

    /// Below the disc's plane (`z < 0` in disc space) is inside.
    fn inside(&self, p: DVec3) -> bool {
        self.transform.inverse_point(p).z < 0.0
    }

    fn normal(&self, _: DVec3, _: u32) -> DVec3 {
        self.normal
    }

    fn bounds(&self) -> Option<Bounds> {
        let r = self.outer2.sqrt();
        Some(self.transform.bounds(
            DVec3::new(-r, -r, -SMALL_TOLERANCE),
            DVec3::new(r, r, SMALL_TOLERANCE),
        ))
    }

    /// The normal turns by the inverse transpose and is renormalised; the matrix composes
    /// (POV-Ray `Disc::Transform`).
    fn transform(&mut self, t: &Transform, _: &TransformOp) {
        self.normal = t.normal(self.normal).normalize();
        self.transform = self.transform.then(t);
    }
}
