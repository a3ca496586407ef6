//! `torus { major, minor [sturm] }` (POV-Ray `torus.cpp`): the points at distance `minor`
//! from the circle of radius `major` about the y axis, kept with a transform, its ray
//! quartic solved by the shared polynomial solver.

use glam::DVec3;

use super::{Bounds, Geometry};
use crate::scene::geometry::{EPSILON, MAX_DISTANCE, Ray};
use crate::scene::polysolve::{MAX_ORDER, solve_polynomial};
use crate::scene::transform::Transform;
use crate::sdl::ast::TransformOp;

/// Smallest world distance a torus hit is accepted at (`torus.cpp`'s `DEPTH_TOLERANCE`).
const TORUS_DEPTH_TOLERANCE: f64 = 1e-4;
/// The root tolerance handed to the solver (`torus.cpp`'s `ROOT_TOLERANCE`).
const TORUS_ROOT_TOLERANCE: f64 = 1e-4;

/// The quartic in `t` (highest power first) whose roots are where `p + t·d` (`d` a unit
/// vector) meets the torus of radii `big` and `small` about the y axis (POV-Ray
/// `Torus::Intersect`, whose terms the ovus's connecting surface shares).
pub(super) fn ray_quartic(p: DVec3, d: DVec3, big: f64, small: f64) -> [f64; 5] {
    let big2 = big * big;
    let small2 = small * small;
    let py2 = p.y * p.y;
    let dy2 = d.y * d.y;
    let pdy2 = p.y * d.y;
    let k1 = p.x * p.x + p.z * p.z + py2 - big2 - small2;
    let k2 = p.x * d.x + p.z * d.z + pdy2;
    [
        1.0,
        4.0 * k2,
        2.0 * (k1 + 2.0 * (k2 * k2 + big2 * dy2)),
        4.0 * (k2 * k1 + 2.0 * big2 * pdy2),
        k1 * k1 + 4.0 * big2 * (py2 - small2),
    ]
}

/// A torus about the y axis of its own space.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Torus {
    /// Radius of the circle the tube follows.
    pub major: f64,
    /// Radius of the tube.
    pub minor: f64,
    /// Own space → world (POV-Ray always keeps one for a torus).
    pub transform: Transform,
    /// Whether the quartic is solved by Sturm sequences (`sturm`).
    pub sturm: bool,
}

impl Torus {
    /// The torus of radii `major` and `minor` at the origin (POV-Ray `Parse_Torus`, which
    /// accepts any radii).
    pub fn new(major: f64, minor: f64) -> Torus {
        Torus {
            major,
            minor,
            transform: Transform::IDENTITY,
            sturm: false,
        }
    }

    /// Whether the own-space ray `p + t·d` (`d` a unit vector) meets the solid ring
    /// between the cylinders of squared radii `r1` and `r2` and the planes `y = h1`,
    /// `y = h2` at a distance in `(ε, MAX_DISTANCE)`: the top cap, the bottom cap, then
    /// the outer and the inner wall (POV-Ray `Torus::Test_Thick_Cylinder`).
    fn thick_cylinder(p: DVec3, d: DVec3, h1: f64, h2: f64, r1: f64, r2: f64) -> bool {
        if d.y.abs() < EPSILON {
            if p.y < h1 || p.y > h2 {
                return false;
            }
        } else {
            for h in [h2, h1] {
                let k = (h - p.y) / d.y;
                let u = p.x + k * d.x;
                let v = p.z + k * d.z;
                if k > EPSILON && k < MAX_DISTANCE {
                    let r = u * u + v * v;
                    if r >= r1 && r <= r2 {
                        return true;
                    }
                }
            }
        }
        let a = d.x * d.x + d.z * d.z;
        if a > EPSILON {
            let b = p.x * d.x + p.z * d.z;
            for radius2 in [r2, r1] {
                let c = p.x * p.x + p.z * p.z - radius2;
                let disc = b * b - a * c;
                if disc >= 0.0 {
                    let disc = disc.sqrt();
                    for k in [(-b + disc) / a, (-b - disc) / a] {
                        if k > EPSILON && k < MAX_DISTANCE {
                            let h = p.y + k * d.y;
                            if h >= h1 && h <= h2 {
                                return true;
                            }
                        }
                    }
                }
            }
        }
        false
    }
}

impl Geometry for Torus {
    /// In own space with the direction normalised: nothing unless the ray meets the
    /// thick cylinder around the torus; an origin beyond the sphere of radius
    /// `major + 2·minor` is first moved along the ray to that sphere; the quartic's roots
    /// are then reported last root first, as world distances, when in
    /// `(DEPTH_TOLERANCE, MAX_DISTANCE)` (POV-Ray `Torus::Intersect`,
    /// `Torus::All_Intersections`).
    fn intersections(&self, ray: &Ray, hit: &mut dyn FnMut(f64, u32)) {
        let (mut p, d) = super::local_ray(&self.transform, ray);
        let len = d.length();
        let d = d * (1.0 / len);
        let (big, small) = (self.major, self.minor);
        let r1 = if big < small {
            0.0
        } else {
            (big - small) * (big - small)
        };
        let r2 = (big + small) * (big + small);
        if !Torus::thick_cylinder(p, d, -small, small, r1, r2) {
            return;
        }
        let sphere = big + small + small;
        let dist2 = p.x * p.x + p.y * p.y + p.z * p.z;
        let mut closer = 0.0;
        if dist2 > sphere * sphere {
            closer = dist2.sqrt() - sphere;
            p += closer * d;
        }
        let c = ray_quartic(p, d, big, small);
        let mut roots = [0.0; MAX_ORDER];
        let n = solve_polynomial(4, &c, &mut roots, self.sturm, TORUS_ROOT_TOLERANCE);
        for &r in roots[..n].iter().rev() {
            let t = (r + closer) / len;
            if t > TORUS_DEPTH_TOLERANCE && t < MAX_DISTANCE {
                hit(t, 0);
            }
        }
    }

    /// `y² + (√(x² + z²) − major)² ≤ minor²` in own space (POV-Ray `Torus::Inside`).
    fn inside(&self, p: DVec3) -> bool {
        let q = self.transform.inverse_point(p);
        let r = (q.x * q.x + q.z * q.z).sqrt();
        let r2 = q.y * q.y + (r - self.major) * (r - self.major);
        r2 <= self.minor * self.minor
    }

    /// From the nearest point of the centre circle (the origin when the point is on the
    /// axis) to the point, carried to world space (POV-Ray `Torus::Normal`).
    fn normal(&self, p: DVec3, _: u32) -> DVec3 {
        let q = self.transform.inverse_point(p);
        let dist = (q.x * q.x + q.z * q.z).sqrt();
        let m = if dist > EPSILON {
            DVec3::new(self.major * q.x / dist, 0.0, self.major * q.z / dist)
        } else {
            DVec3::ZERO
        };
        self.transform.normal(q - m).normalize()
    }

    /// The box `±(major + minor)` across, `±minor` high, transformed (POV-Ray
    /// `Torus::Compute_BBox`).
    fn bounds(&self) -> Option<Bounds> {
        let r1 = self.minor;
        let r2 = self.major + self.minor;
        Some(
            self.transform
                .bounds(DVec3::new(-r2, -r1, -r2), DVec3::new(r2, r1, r2)),
        )
    }

    /// Every transform is composed into the matrix (POV-Ray `Torus::Transform`).
    fn transform(&mut self, t: &Transform, _: &TransformOp) {
        self.transform = self.transform.then(t);
    }

    fn sturm(&mut self, on: bool) -> bool {
        self.sturm = on;
        true
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn hits(s: &Torus, r: &Ray) -> Vec<f64> {
        let mut v = Vec::new();
        s.intersections(r, &mut |t, _| v.push(t));
        v.sort_by(f64::total_cmp);
        v
    }

    #[test]
    fn four_hits_through_the_ring_and_none_above() {
        for sturm in [false, true] {
            let mut t = Torus::new(2.0, 0.5);
            t.sturm = sturm;
            let r = Ray::new(DVec3::new(-10.0, 0.0, 0.0), DVec3::X);
            let h = hits(&t, &r);
            let want = [7.5, 8.5, 11.5, 12.5];
            assert_eq!(h.len(), 4, "{h:?}");
            for (a, b) in h.iter().zip(want) {
                assert!((a - b).abs() < 1e-9, "{h:?}");
            }
            let above = Ray::new(DVec3::new(-10.0, 0.6, 0.0), DVec3::X);
            assert!(hits(&t, &above).is_empty());
            // Down the hole: no hit.
            let hole = Ray::new(DVec3::new(0.0, 10.0, 0.0), DVec3::NEG_Y);
            assert!(hits(&t, &hole).is_empty());
        }
    }

    #[test]
    fn from_inside_the_tube() {
        let t = Torus::new(2.0, 0.5);
        let r = Ray::new(DVec3::new(2.0, 0.0, 0.0), DVec3::Y);
        let h = hits(&t, &r);
        assert_eq!(h.len(), 1);
        assert!((h[0] - 0.5).abs() < 1e-9);
        assert!(t.inside(DVec3::new(2.0, 0.0, 0.0)));
        assert!(!t.inside(DVec3::ZERO));
        let n = t.normal(r.at(h[0]), 0);
        assert!((n - DVec3::Y).length() < 1e-9, "{n}");
    }

    #[test]
    fn transformed_torus() {
        let mut t = Torus::new(2.0, 0.5);
        for op in [
            TransformOp::Rotate(DVec3::new(90.0, 0.0, 0.0)),
            TransformOp::Scale(DVec3::new(1.0, 2.0, 1.0)),
            TransformOp::Translate(DVec3::new(0.0, 0.0, 5.0)),
        ] {
            t.transform(&Transform::from_op(&op), &op);
        }
        // Now about the z axis, stretched along y, centred at z = 5.
        let r = Ray::new(DVec3::new(0.0, -10.0, 5.0), DVec3::Y);
        let h = hits(&t, &r);
        assert_eq!(h.len(), 4, "{h:?}");
        assert!(
            (h[0] - 5.0).abs() < 1e-9 && (h[3] - 15.0).abs() < 1e-9,
            "{h:?}"
        );
        let n = t.normal(r.at(h[0]), 0);
        assert!((n - DVec3::NEG_Y).length() < 1e-9, "{n}");
        let (lo, hi) = t.bounds().unwrap();
        assert!((lo - DVec3::new(-2.5, -5.0, 4.5)).length() < 1e-9, "{lo}");
        assert!((hi - DVec3::new(2.5, 5.0, 5.5)).length() < 1e-9, "{hi}");
    }
}
