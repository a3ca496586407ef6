//! `plane { <normal>, distance }` (POV-Ray `planes.cpp`): the points `P` with
//! `N·P + D = 0`, where `N` is the unit normal and `D` minus the distance written; the
//! inside is the side the normal points away from.

use glam::DVec3;

use super::{Bounds, Geometry, compose};
use crate::scene::geometry::{DEPTH_TOLERANCE, EPSILON, MAX_DISTANCE, Pyramid, Ray};
use crate::scene::transform::Transform;
use crate::sdl::ast::TransformOp;

/// An infinite plane.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Plane {
    /// Unit normal (in the plane's own space when `transform` is set).
    pub normal: DVec3,
    /// `D` of `N·P + D = 0`: minus the distance written.
    pub distance: f64,
    /// Object → world transform, once a general transform was applied.
    pub transform: Option<Transform>,
}

impl Plane {
    /// The plane `normal·P = distance` for a unit `normal`.
    pub fn new(normal: DVec3, distance: f64) -> Plane {
        Plane {
            normal,
            distance: -distance,
            transform: None,
        }
    }
}

impl Geometry for Plane {
    /// `t = −(N·O + D) / (N·D)`, none when `|N·D| < ε`; accepted in
    /// `[DEPTH_TOLERANCE, MAX_DISTANCE]` (POV-Ray `Plane::Intersect`).
    #[inline]
    fn intersections(&self, ray: &Ray, hit: &mut dyn FnMut(f64, u32)) {
        let (o, d) = match &self.transform {
            None => (ray.origin, ray.direction),
            Some(t) => super::local_ray(t, ray),
        };
        let nd = self.normal.dot(d);
        if nd.abs() < EPSILON {
            return;
        }
        let t = -(self.normal.dot(o) + self.distance) / nd;
        if (DEPTH_TOLERANCE..=MAX_DISTANCE).contains(&t) {
            hit(t, 0);
        }
    }

    /// The half-line where `N·P + D < ε` grown by [`super::SPAN_MARGIN`]: from the
    /// origin's side, all of the ray or none when it runs along the plane, else up to or
    /// on from the crossing, grown again along the ray.
    #[inline]
    fn span(&self, ray: &Ray) -> Option<(f64, f64)> {
        let (o, d) = match &self.transform {
            None => (ray.origin, ray.direction),
            Some(t) => super::local_ray(t, ray),
        };
        let from = self.normal.dot(o) + self.distance;
        let nd = self.normal.dot(d);
        let m = super::SPAN_MARGIN * (1.0 + o.abs().max_element() + self.distance.abs());
        let slack = EPSILON + m;
        if nd == 0.0 {
            return Some(if from < slack {
                (f64::NEG_INFINITY, f64::INFINITY)
            } else {
                (f64::INFINITY, f64::NEG_INFINITY)
            });
        }
        let t = (slack - from) / nd;
        let pad = super::SPAN_MARGIN * (1.0 + t.abs());
        Some(if nd > 0.0 {
            (f64::NEG_INFINITY, t + pad)
        } else {
            (t - pad, f64::INFINITY)
        })
    }

    /// The quadrilateral lies wholly on one side of the plane, clear of it; a segment
    /// from an apex on that side stays there (the side is convex), and one from an apex
    /// on the other side crosses the plane within `s·L / m` of the apex, where `s` is
    /// the apex's distance to the plane, `m` the corners' least and `L` the longest edge
    /// from the apex, held below 1e-6. Only a plane without a matrix says.
    fn misses_pyramid(&self, pyramid: &Pyramid) -> bool {
        if self.transform.is_some() {
            return false;
        }
        let (normal, d) = (self.normal, self.distance);
        let apex = pyramid.apex;
        let (mut lo, mut hi, mut longest) = (f64::INFINITY, f64::NEG_INFINITY, 0.0f64);
        for c in pyramid.corners {
            let s = normal.dot(c) + d;
            lo = lo.min(s);
            hi = hi.max(s);
            longest = longest.max((c - apex).length());
        }
        // The apex's side as the intersection test computes it: `N·O + D`.
        let s0 = normal.dot(apex) + d;
        let (s0, least) = if lo > 0.0 {
            (s0, lo)
        } else if hi < 0.0 {
            (-s0, -hi)
        } else {
            return false;
        };
        let scale = 1.0 + longest + apex.abs().max_element() + d.abs();
        if least.is_nan() || least <= 1e-9 * scale {
            return false;
        }
        s0 >= 0.0 || -s0 * (longest + pyramid.margin) <= 1e-6 * least
    }

    /// `N·P + D < ε`.
    fn inside(&self, p: DVec3) -> bool {
        let q = self.transform.as_ref().map_or(p, |t| t.inverse_point(p));
        q.dot(self.normal) + self.distance < EPSILON
    }

    fn normal(&self, _: DVec3, _: u32) -> DVec3 {
        match &self.transform {
            None => self.normal,
            Some(t) => t.normal(self.normal).normalize(),
        }
    }

    fn bounds(&self) -> Option<Bounds> {
        None
    }

    /// Without a matrix yet, a translation changes `D` by `−N·v`, a rotation turns `N`,
    /// and a scale divides `N` by the factors and renormalises it, dividing `D` by the
    /// same length (POV-Ray `Plane::Translate`, `Rotate`, `Scale`); otherwise the matrix
    /// is kept.
    fn transform(&mut self, t: &Transform, op: &TransformOp) {
        if self.transform.is_some() {
            compose(&mut self.transform, t);
            return;
        }
        match *op {
            TransformOp::Translate(v) => {
                let e = self.normal * v;
                self.distance -= e.x + e.y + e.z;
            }
            TransformOp::Rotate(_) => self.normal = t.vector(self.normal),
            TransformOp::Scale(s) => {
                let n = self.normal / s;
                let len = n.length();
                self.normal = n / len;
                self.distance /= len;
            }
            TransformOp::Matrix(_) => compose(&mut self.transform, t),
        }
    }

    /// A plane inverts itself: `N` and `D` change sign (POV-Ray `Plane::Invert`).
    fn invert(&mut self) -> bool {
        self.normal = -self.normal;
        self.distance = -self.distance;
        true
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn hits_from_both_sides_and_misses_parallel_rays() {
        let p = Plane::new(DVec3::Y, 1.0);
        let down = Ray::new(DVec3::new(0.0, 3.0, 0.0), DVec3::NEG_Y);
        assert_eq!(p.nearest(&down, 1e-4, f64::INFINITY), Some((2.0, 0)));
        let up = Ray::new(DVec3::new(0.0, -1.0, 0.0), DVec3::Y);
        assert_eq!(p.nearest(&up, 1e-4, f64::INFINITY), Some((2.0, 0)));
        let flat = Ray::new(DVec3::new(0.0, 3.0, 0.0), DVec3::X);
        assert_eq!(p.nearest(&flat, 1e-4, f64::INFINITY), None);
        assert!(p.inside(DVec3::ZERO) && !p.inside(DVec3::new(0.0, 2.0, 0.0)));
    }

    #[test]
    fn moves_scales_and_inverts_as_pov_ray() {
        let mut p = Plane::new(DVec3::Y, 1.0);
        let op = TransformOp::Translate(DVec3::new(5.0, 2.0, 0.0));
        p.transform(&Transform::from_op(&op), &op);
        assert_eq!(p.distance, -3.0);
        let op = TransformOp::Scale(DVec3::new(1.0, 2.0, 1.0));
        p.transform(&Transform::from_op(&op), &op);
        assert_eq!((p.normal, p.distance), (DVec3::Y, -6.0));
        assert!(p.transform.is_none());
        assert!(p.invert());
        assert!(p.inside(DVec3::new(0.0, 7.0, 0.0)));
    }
}
