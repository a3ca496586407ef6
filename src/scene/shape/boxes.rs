//! `box { <corner1>, <corner2> }` (POV-Ray `boxes.cpp`): slabs intersected axis by axis,
//! with POV-Ray's rule for picking the side hit when two slab distances nearly agree.

use glam::DVec3;

use super::{Bounds, Geometry, compose};
use crate::scene::geometry::{DEPTH_TOLERANCE, EPSILON, Ray};
use crate::scene::transform::Transform;
use crate::sdl::ast::TransformOp;

/// Slab distances closer than this are taken as one edge (`CLOSE_TOLERANCE`).
const CLOSE_TOLERANCE: f64 = 1e-6;
/// POV-Ray's `BOUND_HUGE`: the far end of the slab search.
const BOUND_HUGE: f64 = 2.0e10;

/// The side of a box: `SIDE_X_0 = 1` (the `−x` face) … `SIDE_Z_1 = 6` (the `+z` face).
const SIDE_X_0: u32 = 1;
const SIDE_X_1: u32 = 2;
const SIDE_Y_0: u32 = 3;
const SIDE_Y_1: u32 = 4;
const SIDE_Z_0: u32 = 5;
const SIDE_Z_1: u32 = 6;

/// An axis-aligned box in its own space.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BoxShape {
    /// Lower corner.
    pub min: DVec3,
    /// Upper corner.
    pub max: DVec3,
    /// Object → world transform, once a rotation or a general transform was applied.
    pub transform: Option<Transform>,
}

impl BoxShape {
    /// The box between two opposite corners, ordered per axis as POV-Ray's parser does.
    pub fn new(a: DVec3, b: DVec3) -> BoxShape {
        BoxShape {
            min: a.min(b),
            max: a.max(b),
            transform: None,
        }
    }

    /// Entry and exit distances and sides (POV-Ray `Box::Intersect`), `None` when the ray
    /// misses or the box lies behind (`exit < DEPTH_TOLERANCE`).
    #[inline]
    pub(crate) fn slabs(&self, ray: &Ray) -> Option<(f64, u32, f64, u32)> {
        let (p, d) = match &self.transform {
            None => (ray.origin, ray.direction),
            Some(t) => super::local_ray(t, ray),
        };
        slab_intersect(self.min, self.max, p, d)
    }
}

/// Entry and exit distances and sides of the ray `p + t·d` with the box of ordered corners
/// `c1`, `c2` in the ray's own space (POV-Ray `Box::Intersect` once its ray is in box
/// space); the entry distance is never below 0, and `None` means a miss or a box behind
/// (`exit < DEPTH_TOLERANCE`). Shared with the isosurface's container.
#[inline]
pub(crate) fn slab_intersect(
    c1: DVec3,
    c2: DVec3,
    p: DVec3,
    d: DVec3,
) -> Option<(f64, u32, f64, u32)> {
    let mut tmin = 0.0;
    let mut tmax = BOUND_HUGE;
    let (mut smin, mut smax) = (0, 0);

    // x: no tie rule.
    if d.x < -EPSILON || d.x > EPSILON {
        let (near, far, s_near, s_far) = if d.x < 0.0 {
            (c2.x, c1.x, SIDE_X_1, SIDE_X_0)
        } else {
            (c1.x, c2.x, SIDE_X_0, SIDE_X_1)
        };
        let t = (far - p.x) / d.x;
        if t < tmin {
            return None;
        }
        if t <= tmax {
            smax = s_far;
            tmax = t;
        }
        let t = (near - p.x) / d.x;
        if t >= tmin {
            if t > tmax {
                return None;
            }
            smin = s_near;
            tmin = t;
        }
    } else if p.x < c1.x || p.x > c2.x {
        return None;
    }

    // y: on a near-tie the side whose direction component dominates x wins.
    if d.y < -EPSILON || d.y > EPSILON {
        let (near, far, s_near, s_far) = if d.y < 0.0 {
            (c2.y, c1.y, SIDE_Y_1, SIDE_Y_0)
        } else {
            (c1.y, c2.y, SIDE_Y_0, SIDE_Y_1)
        };
        let dominant = d.y.abs() > d.x.abs();
        let t = (far - p.y) / d.y;
        if t < tmin {
            return None;
        }
        if t <= tmax - CLOSE_TOLERANCE {
            smax = s_far;
            tmax = t;
        } else if t <= tmax + CLOSE_TOLERANCE && dominant {
            smax = s_far;
        }
        let t = (near - p.y) / d.y;
        if t >= tmin + CLOSE_TOLERANCE {
            if t > tmax {
                return None;
            }
            smin = s_near;
            tmin = t;
        } else if t >= tmin - CLOSE_TOLERANCE && dominant {
            smin = s_near;
        }
    } else if p.y < c1.y || p.y > c2.y {
        return None;
    }

    // z: on a near-tie, compared with the axis of the side found so far.
    if d.z < -EPSILON || d.z > EPSILON {
        let (near, far, s_near, s_far) = if d.z < 0.0 {
            (c2.z, c1.z, SIDE_Z_1, SIDE_Z_0)
        } else {
            (c1.z, c2.z, SIDE_Z_0, SIDE_Z_1)
        };
        let beats = |side: u32| match side {
            SIDE_X_0 | SIDE_X_1 => d.z.abs() > d.x.abs(),
            SIDE_Y_0 | SIDE_Y_1 => d.z.abs() > d.y.abs(),
            _ => false,
        };
        let t = (far - p.z) / d.z;
        if t < tmin {
            return None;
        }
        if t <= tmax - CLOSE_TOLERANCE {
            smax = s_far;
            tmax = t;
        } else if t <= tmax + CLOSE_TOLERANCE && beats(smax) {
            smax = s_far;
        }
        let t = (near - p.z) / d.z;
        if t >= tmin + CLOSE_TOLERANCE {
            if t > tmax {
                return None;
            }
            smin = s_near;
            tmin = t;
        } else if t >= tmin - CLOSE_TOLERANCE && beats(smin) {
            smin = s_near;
        }
    } else if p.z < c1.z || p.z > c2.z {
        return None;
    }

    if tmax < DEPTH_TOLERANCE {
        return None;
    }
    Some((tmin, smin, tmax, smax))
}

impl Geometry for BoxShape {
    /// The entry when beyond `DEPTH_TOLERANCE`, then the exit (POV-Ray
    /// `Box::All_Intersections`).
    #[inline]
    fn intersections(&self, ray: &Ray, hit: &mut dyn FnMut(f64, u32)) {
        if let Some((t1, s1, t2, s2)) = self.slabs(ray) {
            if t1 > DEPTH_TOLERANCE {
                hit(t1, s1);
            }
            hit(t2, s2);
        }
    }

    /// The slabs of the grown box, in its own space (a distance there is a world one).
    #[inline]
    fn span(&self, ray: &Ray) -> Option<(f64, f64)> {
        let (p, d) = match &self.transform {
            None => (ray.origin, ray.direction),
            Some(t) => super::local_ray(t, ray),
        };
        Some(super::padded_slab(p, d, self.min, self.max))
    }

    fn inside(&self, p: DVec3) -> bool {
        let q = self.transform.as_ref().map_or(p, |t| t.inverse_point(p));
        !(q.x < self.min.x
            || q.x > self.max.x
            || q.y < self.min.y
            || q.y > self.max.y
            || q.z < self.min.z
            || q.z > self.max.z)
    }

    fn normal(&self, _: DVec3, sub: u32) -> DVec3 {
        let n = match sub {
            SIDE_X_0 => DVec3::NEG_X,
            SIDE_X_1 => DVec3::X,
            SIDE_Y_0 => DVec3::NEG_Y,
            SIDE_Y_1 => DVec3::Y,
            SIDE_Z_0 => DVec3::NEG_Z,
            _ => DVec3::Z,
        };
        match &self.transform {
            None => n,
            Some(t) => t.normal(n).normalize(),
        }
    }

    fn bounds(&self) -> Option<Bounds> {
        Some(match &self.transform {
            None => (self.min, self.max),
            Some(t) => t.bounds(self.min, self.max),
        })
    }

    /// Without a matrix yet, a translation moves the corners and a scale multiplies them
    /// (reordered per axis); a rotation or a general transform keeps a matrix (POV-Ray
    /// `Box::Translate`, `Scale`, `Rotate`).
    fn transform(&mut self, t: &Transform, op: &TransformOp) {
        if self.transform.is_some() {
            compose(&mut self.transform, t);
            return;
        }
        match *op {
            TransformOp::Translate(v) => {
                self.min += v;
                self.max += v;
            }
            TransformOp::Scale(s) => {
                let (a, b) = (self.min * s, self.max * s);
                self.min = a.min(b);
                self.max = a.max(b);
            }
            TransformOp::Rotate(_) | TransformOp::Matrix(_) => compose(&mut self.transform, t),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn enters_and_leaves_through_the_right_sides() {
        let b = BoxShape::new(DVec3::splat(1.0), DVec3::splat(-1.0));
        let r = Ray::new(DVec3::new(0.0, 0.0, -5.0), DVec3::Z);
        let mut hits = Vec::new();
        b.intersections(&r, &mut |t, s| hits.push((t, s)));
        assert_eq!(hits, vec![(4.0, SIDE_Z_0), (6.0, SIDE_Z_1)]);
        // From inside only the exit counts.
        let r = Ray::new(DVec3::ZERO, DVec3::X);
        let mut hits = Vec::new();
        b.intersections(&r, &mut |t, s| hits.push((t, s)));
        assert_eq!(hits, vec![(1.0, SIDE_X_1)]);
        assert!(b.inside(DVec3::splat(0.5)) && !b.inside(DVec3::splat(1.5)));
        // A miss, and a ray running along a face.
        let r = Ray::new(DVec3::new(0.0, 2.0, -5.0), DVec3::Z);
        assert_eq!(b.nearest(&r, 1e-4, f64::INFINITY), None);
        assert_eq!(b.normal(DVec3::ZERO, SIDE_Y_0), DVec3::NEG_Y);
    }

    #[test]
    fn negative_scale_reorders_corners() {
        let mut b = BoxShape::new(DVec3::ZERO, DVec3::ONE);
        let op = TransformOp::Scale(DVec3::new(-2.0, 1.0, 1.0));
        b.transform(&Transform::from_op(&op), &op);
        assert_eq!(
            (b.min, b.max),
            (DVec3::new(-2.0, 0.0, 0.0), DVec3::new(0.0, 1.0, 1.0))
        );
        assert!(b.transform.is_none());
    }
}
