//! `superellipsoid { <e, n> }` (POV-Ray `super.cpp`): the surface
//! `(|x|^(2/e) + |y|^(2/e))^(e/n) + |z|^(2/n) = 1` inside the cube `[-1, 1]³`, found by
//! sampling the ray where it crosses the nine planes that cut the shape into convex-ish
//! pieces and refining sign changes by a mix of secant and bisection steps.

use glam::DVec3;

use super::{Bounds, Geometry};
use crate::scene::geometry::{EPSILON, MAX_DISTANCE, Ray};
use crate::scene::transform::Transform;
use crate::sdl::ast::TransformOp;

/// Smallest distance a hit is accepted at (the file's own `DEPTH_TOLERANCE`).
const DEPTH_TOLERANCE: f64 = 1.0e-4;
/// A surface value this close to zero is on the surface (`ZERO_TOLERANCE`).
const ZERO_TOLERANCE: f64 = 1.0e-10;
/// The slab box the ray is clipped to (`MIN_VALUE`, `MAX_VALUE`).
const MIN_VALUE: f64 = -1.01;
const MAX_VALUE: f64 = 1.01;
/// Iterations of the root refinement (`MAX_ITERATIONS`).
const MAX_ITERATIONS: usize = 20;
/// POV-Ray's `BOUND_HUGE`.
const BOUND_HUGE: f64 = 2.0e10;
/// The planes through the origin that split the shape, as `(normal, offset)`.
const PLANES: [[f64; 4]; 9] = [
    [1.0, 1.0, 0.0, 0.0],
    [1.0, -1.0, 0.0, 0.0],
    [1.0, 0.0, 1.0, 0.0],
    [1.0, 0.0, -1.0, 0.0],
    [0.0, 1.0, 1.0, 0.0],
    [0.0, 1.0, -1.0, 0.0],
    [1.0, 0.0, 0.0, 0.0],
    [0.0, 1.0, 0.0, 0.0],
    [0.0, 0.0, 1.0, 0.0],
];

/// A superellipsoid in its own space (the unit cube) with an object → world transform.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Superellipsoid {
    /// Object → world.
    pub transform: Transform,
    /// POV-Ray's `Power`: `<2/e, e/n, 2/n>`.
    pub power: DVec3,
}

impl Superellipsoid {
    /// The superellipsoid of exponents `e` (east-west) and `n` (north-south), as
    /// POV-Ray's `Parse_Superellipsoid` sets its powers.
    pub fn new(e: f64, n: f64) -> Superellipsoid {
        Superellipsoid {
            transform: Transform::IDENTITY,
            power: DVec3::new(2.0 / e, e / n, 2.0 / n),
        }
    }

    /// `x^e` with small integer powers multiplied out (POV-Ray `Superellipsoid::power`).
    #[inline]
    fn power(x: f64, e: f64) -> f64 {
        let i = e as i32;
        if e == i as f64 {
            match i {
                0 => 1.0,
                1 => x,
                2 => x * x,
                3 => x * x * x,
                4 => {
                    let b = x * x;
                    b * b
                }
                5 => {
                    let b = x * x;
                    b * b * x
                }
                6 => {
                    let b = x * x;
                    b * b * b
                }
                _ => x.powf(e),
            }
        } else {
            x.powf(e)
        }
    }

    /// `(x^e + y^e)^(1/e)` for non-negative `x`, `y`, written to avoid overflow (POV-Ray
    /// `evaluate_g`).
    #[inline]
    fn g(x: f64, y: f64, e: f64) -> f64 {
        if x > y {
            let mut g = 1.0 + Self::power(y / x, e);
            if g != 1.0 {
                g = Self::power(g, 1.0 / e);
            }
            g * x
        } else if y != 0.0 {
            let mut g = 1.0 + Self::power(x / y, e);
            if g != 1.0 {
                g = Self::power(g, 1.0 / e);
            }
            g * y
        } else {
            0.0
        }
    }

    /// The implicit function, negative inside (POV-Ray `evaluate_superellipsoid`).
    #[inline]
    fn evaluate(&self, p: DVec3) -> f64 {
        Self::g(
            Self::g(p.x.abs(), p.y.abs(), self.power.x),
            p.z.abs(),
            self.power.z,
        ) - 1.0
    }

    /// Entry and exit of the ray with the cube `[MIN_VALUE, MAX_VALUE]³` (POV-Ray
    /// `Superellipsoid::intersect_box`).
    fn cube(p: DVec3, d: DVec3) -> Option<(f64, f64)> {
        let (mut dmin, mut dmax);
        if d.x.abs() > EPSILON {
            if d.x > EPSILON {
                dmin = (MIN_VALUE - p.x) / d.x;
                dmax = (MAX_VALUE - p.x) / d.x;
                if dmax < EPSILON {
                    return None;
                }
            } else {
                dmax = (MIN_VALUE - p.x) / d.x;
                if dmax < EPSILON {
                    return None;
                }
                dmin = (MAX_VALUE - p.x) / d.x;
            }
            if dmin > dmax {
                return None;
            }
        } else {
            if p.x < MIN_VALUE || p.x > MAX_VALUE {
                return None;
            }
            dmin = -BOUND_HUGE;
            dmax = BOUND_HUGE;
        }
        for (pa, da) in [(p.y, d.y), (p.z, d.z)] {
            if da.abs() > EPSILON {
                let (tmin, tmax) = if da > EPSILON {
                    ((MIN_VALUE - pa) / da, (MAX_VALUE - pa) / da)
                } else {
                    ((MAX_VALUE - pa) / da, (MIN_VALUE - pa) / da)
                };
                if tmax < dmax {
                    if tmax < EPSILON {
                        return None;
                    }
                    if tmin > dmin {
                        if tmin > tmax {
                            return None;
                        }
                        dmin = tmin;
                    } else if dmin > tmax {
                        return None;
                    }
                    dmax = tmax;
                } else if tmin > dmin {
                    if tmin > dmax {
                        return None;
                    }
                    dmin = tmin;
                }
            } else if !(MIN_VALUE..=MAX_VALUE).contains(&pa) {
                return None;
            }
        }
        Some((dmin, dmax))
    }

    /// A point between `p0` (value `v0`) and `p1` (value `v1`, of the other sign) where the
    /// function is nearly zero (POV-Ray `solve_hit1`).
    fn solve_hit1(&self, mut v0: f64, mut p0: DVec3, mut v1: f64, mut p1: DVec3) -> DVec3 {
        for _ in 0..MAX_ITERATIONS {
            if v0.abs() < ZERO_TOLERANCE {
                return p0;
            }
            if v1.abs() < ZERO_TOLERANCE {
                return p1;
            }
            // The secant point and the midpoint.
            let x = v0.abs() / (v1 - v0).abs();
            let p2 = p0 + x * (p1 - p0);
            let v2 = self.evaluate(p2);
            let p3 = p0 + 0.5 * (p1 - p0);
            let v3 = self.evaluate(p3);
            if v2 * v3 < 0.0 {
                (v0, p0, v1, p1) = (v2, p2, v3, p3);
            } else if v2.abs() < v3.abs() {
                if v0 * v2 < 0.0 {
                    (v1, p1) = (v2, p2);
                } else {
                    (v0, p0) = (v2, p2);
                }
            } else if v0 * v3 < 0.0 {
                (v1, p1) = (v3, p3);
            } else {
                (v0, p0) = (v3, p3);
            }
        }
        if v0.abs() < v1.abs() { p0 } else { p1 }
    }

    /// Looks for a root between `t0` and `t1` when the samples there have the same sign,
    /// by secant steps from `t0` (POV-Ray `check_hit2`; `p0` stays the point at `t0` while
    /// `v0` follows the steps, as there). Returns the (normalised-space) distance.
    fn check_hit2(
        &self,
        p: DVec3,
        d: DVec3,
        t0: f64,
        p0: DVec3,
        mut v0: f64,
        t1: f64,
    ) -> Option<f64> {
        let mut dt0 = t0;
        let mut dt1 = t0 + 0.0001 * (t1 - t0);
        let maxdelta = t1 - t0;
        let mut i = 0;
        while dt0 < t1 && i < MAX_ITERATIONS {
            let p1 = p + dt1 * d;
            let v1 = self.evaluate(p1);
            if v0 * v1 < 0.0 {
                let q = self.solve_hit1(v0, p0, v1, p1);
                return Some((q - p).length());
            }
            if v1.abs() < ZERO_TOLERANCE {
                return Some(dt1);
            }
            if (v0 > 0.0 && v1 > v0) || (v0 < 0.0 && v1 < v0) || v1 == v0 {
                return None;
            }
            let deltat = v1 * (dt1 - dt0) / (v1 - v0);
            if deltat.abs() > maxdelta {
                return None;
            }
            v0 = v1;
            dt0 = dt1;
            dt1 -= deltat;
            i += 1;
        }
        None
    }
}

/// Whether a world distance is one POV-Ray keeps (`insert_hit`).
#[inline]
fn accept(depth: f64) -> bool {
    depth > DEPTH_TOLERANCE && depth < MAX_DISTANCE
}

impl Geometry for Superellipsoid {
    /// Samples the function at the cube entry and exit and where the ray crosses the
    /// splitting planes (sorted), then reports a hit at every sample on the surface, at
    /// every sign change (refined) and where a same-sign gap hides a touching root; a
    /// hidden root that is too near ends the search (POV-Ray `Superellipsoid::Intersect`).
    /// POV-Ray stops at the first hit of an object outside a CSG; that hit is the nearest
    /// of those reported here, which is all a lone object's intersection keeps.
    fn intersections(&self, ray: &Ray, hit: &mut dyn FnMut(f64, u32)) {
        let (p, d) = super::local_ray(&self.transform, ray);
        let len = d.length();
        // POV-Ray's `VInverseScaleEq`: a multiplication by the reciprocal.
        let d = d * (1.0 / len);
        let Some((mut t1, t2)) = Self::cube(p, d) else {
            return;
        };
        if t2 < DEPTH_TOLERANCE {
            return;
        }
        if t1 < DEPTH_TOLERANCE {
            t1 = DEPTH_TOLERANCE;
        }
        let mut dists = [0.0; PLANES.len() + 2];
        dists[0] = t1;
        dists[1] = t2;
        let mut cnt = 2;
        // POV-Ray `find_ray_plane_points`: widen the span against round-off first.
        let widen = EPSILON * (t2 - t1);
        let (lo, hi) = (t1 - widen, t2 + widen);
        for pl in &PLANES {
            let dn = d.x * pl[0] + d.y * pl[1] + d.z * pl[2];
            if dn.abs() < EPSILON {
                continue;
            }
            let t = (pl[3] - (p.x * pl[0] + p.y * pl[1] + p.z * pl[2])) / dn;
            if t >= lo && t <= hi {
                dists[cnt] = t;
                cnt += 1;
            }
        }
        let dists = &mut dists[..cnt];
        dists.sort_unstable_by(f64::total_cmp);

        let mut p0 = p + dists[0] * d;
        let mut v0 = self.evaluate(p0);
        if v0.abs() < ZERO_TOLERANCE && accept(dists[0] / len) {
            hit(dists[0] / len, 0);
        }
        for i in 1..cnt {
            let p1 = p + dists[i] * d;
            let v1 = self.evaluate(p1);
            if v1.abs() < ZERO_TOLERANCE {
                if accept(dists[i] / len) {
                    hit(dists[i] / len, 0);
                }
            } else if v0 * v1 < 0.0 {
                let q = self.solve_hit1(v0, p0, v1, p1);
                let t = (q - p).length() / len;
                if accept(t) {
                    hit(t, 0);
                }
            } else if let Some(t) = self.check_hit2(p, d, dists[i - 1], p0, v0, dists[i]) {
                if accept(t / len) {
                    hit(t / len, 0);
                } else {
                    break;
                }
            }
            v0 = v1;
            p0 = p1;
        }
    }

    /// The function below ε (POV-Ray `Superellipsoid::Inside`).
    fn inside(&self, p: DVec3) -> bool {
        self.evaluate(self.transform.inverse_point(p)) < EPSILON
    }

    /// The gradient, scaled per octant to stay finite (POV-Ray `Superellipsoid::Normal`).
    fn normal(&self, p: DVec3, _: u32) -> DVec3 {
        let e = self.power;
        let mut q = self.transform.inverse_point(p);
        let mut z2n = 0.0;
        if q.z != 0.0 {
            z2n = Self::power(q.z.abs(), e.z);
            q.z = z2n / q.z;
        }
        let mut r = 0.0;
        if q.x.abs() > q.y.abs() {
            r = Self::power((q.y / q.x).abs(), e.x);
            q.x = (1.0 - z2n) / q.x;
            q.y = if q.y != 0.0 {
                (1.0 - z2n) * r / q.y
            } else {
                0.0
            };
        } else if q.y != 0.0 {
            r = Self::power((q.x / q.y).abs(), e.x);
            q.x = if q.x != 0.0 {
                (1.0 - z2n) * r / q.x
            } else {
                0.0
            };
            q.y = (1.0 - z2n) / q.y;
        }
        if q.z != 0.0 {
            q.z *= 1.0 + r;
        }
        self.transform.normal(q).normalize()
    }

    /// The cube `[-1.0001, 1.0001]³` under the transform (POV-Ray
    /// `Superellipsoid::Compute_BBox`).
    fn bounds(&self) -> Option<Bounds> {
        let lo = DVec3::splat(-1.0001);
        Some(self.transform.bounds(lo, lo + DVec3::splat(2.0002)))
    }

    /// Every transform is kept as a matrix.
    fn transform(&mut self, t: &Transform, _: &TransformOp) {
        self.transform = self.transform.then(t);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn hits(s: &Superellipsoid, r: &Ray) -> Vec<f64> {
        let mut v = Vec::new();
        s.intersections(r, &mut |t, _| v.push(t));
        v
    }

    #[test]
    fn round_one_is_a_unit_sphere() {
        let s = Superellipsoid::new(1.0, 1.0);
        let r = Ray::new(DVec3::new(0.3, 0.2, -5.0), DVec3::Z);
        let h = hits(&s, &r);
        assert_eq!(h.len(), 2, "{h:?}");
        let zz = (1.0f64 - 0.09 - 0.04).sqrt();
        assert!((h[0] - (5.0 - zz)).abs() < 1e-8, "{h:?}");
        assert!((h[1] - (5.0 + zz)).abs() < 1e-8, "{h:?}");
        let n = s.normal(r.at(h[0]), 0);
        assert!((n - DVec3::new(0.3, 0.2, -zz)).length() < 1e-6, "{n}");
        assert!(s.inside(DVec3::new(0.5, 0.5, 0.5)));
        assert!(!s.inside(DVec3::new(0.7, 0.7, 0.7)));
    }

    #[test]
    fn small_exponents_make_a_rounded_cube() {
        let s = Superellipsoid::new(0.1, 0.1);
        // Straight at a face: the hit is close to the cube face.
        let r = Ray::new(DVec3::new(0.2, 0.1, -3.0), DVec3::Z);
        let h = hits(&s, &r);
        assert!(!h.is_empty());
        assert!((h[0] - 2.0).abs() < 1e-3, "{h:?}");
        assert!(s.inside(DVec3::new(0.9, 0.9, 0.0)));
        let n = s.normal(r.at(h[0]), 0);
        assert!(n.z < -0.99, "{n}");
        // A miss.
        let r = Ray::new(DVec3::new(2.0, 0.0, -3.0), DVec3::Z);
        assert!(hits(&s, &r).is_empty());
    }
}
