//! `quadric { <A, E, H>, <B, C, F>, <D, G, I>, J }` (POV-Ray `quadrics.cpp`): the points
//! where `A x² + B xy + C xz + D x + E y² + F yz + G y + H z² + I z + J = 0`, kept in world
//! space (a transform rewrites the coefficients); the inside is where the sum is ≤ 0.

use glam::DVec3;

use super::{Bounds, Geometry};
use crate::scene::geometry::{EPSILON, MAX_DISTANCE, Ray};
use crate::scene::transform::Transform;
use crate::sdl::ast::TransformOp;

/// Smallest distance a quadric hit is accepted at (`quadrics.cpp`'s `DEPTH_TOLERANCE`).
const QUADRIC_DEPTH_TOLERANCE: f64 = 1e-6;
/// POV-Ray's `BOUND_HUGE`: the extent of an unbounded box.
const BOUND_HUGE: f64 = 2.0e10;
/// A box longer than this on any axis is made unbounded (`CRITICAL_LENGTH`).
const CRITICAL_LENGTH: f64 = 1.0e6;
/// A box of more volume than this marks an infinite object (`INFINITE_VOLUME`).
const INFINITE_VOLUME: f64 = BOUND_HUGE;

/// A 4×4 matrix in POV-Ray's row layout (`m[row][column]`).
type Mat = [[f64; 4]; 4];

/// `a × b`, each element summed over `k = 0…3` in order (POV-Ray `MTimesA`, `MTimesB`).
fn mat_mul(a: &Mat, b: &Mat) -> Mat {
    let mut r = [[0.0; 4]; 4];
    for (i, row) in r.iter_mut().enumerate() {
        for (c, v) in row.iter_mut().enumerate() {
            *v = a[i][0] * b[0][c] + a[i][1] * b[1][c] + a[i][2] * b[2][c] + a[i][3] * b[3][c];
        }
    }
    r
}

/// A quadric surface.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Quadric {
    /// `<A, E, H>`: the x², y², z² coefficients.
    pub square: DVec3,
    /// `<B, C, F>`: the xy, xz, yz coefficients.
    pub mixed: DVec3,
    /// `<D, G, I>`: the x, y, z coefficients.
    pub linear: DVec3,
    /// `J`.
    pub constant: f64,
    /// POV-Ray's box for it (lower corner, upper corner), unbounded as `±BOUND_HUGE/2`.
    pub bbox: Bounds,
    /// Whether its box was found from its coefficients (POV-Ray `Automatic_Bounds`),
    /// which lets a `bounded_by` on it be dropped.
    pub automatic_bounds: bool,
    /// Whether `inverse` was applied (its own box then no longer bounds the solid).
    pub inverted: bool,
}

impl Quadric {
    /// The quadric of the coefficients as written, with its box found as POV-Ray's
    /// `Parse_Quadric` does (no clipping limits).
    pub fn new(square: DVec3, mixed: DVec3, linear: DVec3, constant: f64) -> Quadric {
        let mut q = Quadric {
            square,
            mixed,
            linear,
            constant,
            bbox: (
                DVec3::splat(-BOUND_HUGE / 2.0),
                DVec3::splat(BOUND_HUGE / 2.0),
            ),
            automatic_bounds: false,
            inverted: false,
        };
        q.compute_bbox(DVec3::splat(-BOUND_HUGE), DVec3::splat(BOUND_HUGE));
        q
    }

    /// The box of an ellipsoid, an axis-aligned cylinder, cone, hyperboloid or paraboloid
    /// in normal form (no mixed terms), within `clip_min..clip_max`, kept when smaller
    /// than the current one; any length beyond `CRITICAL_LENGTH` leaves it unbounded
    /// (POV-Ray `Quadric::Compute_BBox`).
    fn compute_bbox(&mut self, clip_min: DVec3, clip_max: DVec3) {
        let (mut clip_min, mut clip_max) = (clip_min, clip_max);
        let old = self.bbox;
        let old_volume = (old.1 - old.0).element_product();
        let small = |v: f64| if v.abs() < EPSILON { 0.0 } else { v };
        let mut a = small(self.square.x);
        let mut e = small(self.square.y);
        let mut h = small(self.square.z);
        let b = small(self.mixed.x / 2.0);
        let c = small(self.mixed.y / 2.0);
        let f = small(self.mixed.z / 2.0);
        let mut d = small(self.linear.x / 2.0);
        let mut g = small(self.linear.y / 2.0);
        let mut i = small(self.linear.z / 2.0);
        let mut j = small(self.constant);

        if b != 0.0 || c != 0.0 || f != 0.0 {
            let volume = (clip_max - clip_min).element_product();
            if volume < old_volume {
                self.bbox = (clip_min, clip_max);
            }
            return;
        }

        // Move the centre to the origin.
        let mut t1 = DVec3::ZERO;
        if d != 0.0 || g != 0.0 || i != 0.0 {
            let centre = |sq: f64, lin: f64| {
                if sq != 0.0 {
                    -lin / sq
                } else if lin != 0.0 {
                    j / (2.0 * lin)
                } else {
                    0.0
                }
            };
            t1 = DVec3::new(centre(a, d), centre(e, g), centre(h, i));
            d += a * t1.x;
            g += e * t1.y;
            i += h * t1.z;
            j -= t1.x * (a * t1.x + 2.0 * d)
                + t1.y * (e * t1.y + 2.0 * g)
                + t1.z * (h * t1.z + 2.0 * i);
        }

        let mut new_min = DVec3::splat(-BOUND_HUGE / 2.0);
        let mut new_max = DVec3::splat(BOUND_HUGE / 2.0);
        clip_min -= t1;
        clip_max -= t1;

        if a < 0.0 {
            a = -a;
            d = -d;
            e = -e;
            g = -g;
            h = -h;
            i = -i;
            j = -j;
        }

        // Ellipsoid.
        if a > 0.0 && e > 0.0 && h > 0.0 && j < 0.0 {
            let r = DVec3::new((-j / a).sqrt(), (-j / e).sqrt(), (-j / h).sqrt());
            new_min = -r;
            new_max = r;
        }
        // Cylinders along x, y, z.
        if a == 0.0 && e > 0.0 && h > 0.0 && j < 0.0 {
            let (rb, rc) = ((-j / e).sqrt(), (-j / h).sqrt());
            (new_min.y, new_min.z, new_max.y, new_max.z) = (-rb, -rc, rb, rc);
        }
        if a > 0.0 && e == 0.0 && h > 0.0 && j < 0.0 {
            let (ra, rc) = ((-j / a).sqrt(), (-j / h).sqrt());
            (new_min.x, new_min.z, new_max.x, new_max.z) = (-ra, -rc, ra, rc);
        }
        if a > 0.0 && e > 0.0 && h == 0.0 && j < 0.0 {
            let (ra, rb) = ((-j / a).sqrt(), (-j / e).sqrt());
            (new_min.x, new_min.y, new_max.x, new_max.y) = (-ra, -rb, ra, rb);
        }
        // Cones along x, y, z: the radii at both clipping ends.
        if a > 0.0 && e < 0.0 && h < 0.0 && j == 0.0 {
            let (ra, rb, rc) = ((1.0 / a).sqrt(), (-1.0 / e).sqrt(), (-1.0 / h).sqrt());
            let ry = (clip_min.x * rb / ra)
                .abs()
                .max((clip_max.x * rb / ra).abs());
            let rz = (clip_min.x * rc / ra)
                .abs()
                .max((clip_max.x * rc / ra).abs());
            (new_min.y, new_min.z, new_max.y, new_max.z) = (-ry, -rz, ry, rz);
        }
        if a > 0.0 && e < 0.0 && h > 0.0 && j == 0.0 {
            let (ra, rb, rc) = ((1.0 / a).sqrt(), (-1.0 / e).sqrt(), (1.0 / h).sqrt());
            let rx = (clip_min.y * ra / rb)
                .abs()
                .max((clip_max.y * ra / rb).abs());
            let rz = (clip_min.y * rc / rb)
                .abs()
                .max((clip_max.y * rc / rb).abs());
            (new_min.x, new_min.z, new_max.x, new_max.z) = (-rx, -rz, rx, rz);
        }
        if a > 0.0 && e > 0.0 && h < 0.0 && j == 0.0 {
            let (ra, rb, rc) = ((1.0 / a).sqrt(), (1.0 / e).sqrt(), (-1.0 / h).sqrt());
            let rx = (clip_min.z * ra / rc)
                .abs()
                .max((clip_max.z * ra / rc).abs());
            let ry = (clip_min.z * rb / rc)
                .abs()
                .max((clip_max.z * rb / rc).abs());
            (new_min.x, new_min.y, new_max.x, new_max.y) = (-rx, -ry, rx, ry);
        }
        // Hyperboloids along x, y, z.
        if a > 0.0 && e < 0.0 && h < 0.0 && j > 0.0 {
            let d1 = 1.0 + a * (clip_min.x * clip_min.x);
            let d2 = 1.0 + a * (clip_max.x * clip_max.x);
            let ry = (-d1 / e).sqrt().max((-d2 / e).sqrt());
            let rz = (-d1 / h).sqrt().max((-d2 / h).sqrt());
            (new_min.y, new_min.z, new_max.y, new_max.z) = (-ry, -rz, ry, rz);
        }
        if a > 0.0 && e < 0.0 && h > 0.0 && j < 0.0 {
            let d1 = 1.0 - e * (clip_min.y * clip_min.y);
            let d2 = 1.0 - e * (clip_max.y * clip_max.y);
            let rx = (d1 / a).sqrt().max((d2 / a).sqrt());
            let rz = (d1 / h).sqrt().max((d2 / h).sqrt());
            (new_min.x, new_min.z, new_max.x, new_max.z) = (-rx, -rz, rx, rz);
        }
        if a > 0.0 && e > 0.0 && h < 0.0 && j < 0.0 {
            let d1 = 1.0 - h * (clip_min.z * clip_min.z);
            let d2 = 1.0 - h * (clip_max.z * clip_max.z);
            let rx = (d1 / a).sqrt().max((d2 / a).sqrt());
            let ry = (d1 / e).sqrt().max((d2 / e).sqrt());
            (new_min.x, new_min.y, new_max.x, new_max.y) = (-rx, -ry, rx, ry);
        }
        // Paraboloids along x, y, z.
        if a == 0.0 && d != 0.0 && e * h > 0.0 && j == 0.0 {
            let x1 = if d * e < 0.0 {
                clip_min.x.max(0.0)
            } else {
                clip_min.x
            };
            let x2 = if d * e > 0.0 {
                clip_max.x.min(0.0)
            } else {
                clip_max.x
            };
            let ry = (2.0 * d * x1 / e)
                .abs()
                .sqrt()
                .max((2.0 * d * x2 / e).abs().sqrt());
            let rz = (2.0 * d * x1 / h)
                .abs()
                .sqrt()
                .max((2.0 * d * x2 / h).abs().sqrt());
            if d * e < 0.0 {
                new_min.x = clip_min.x.max(0.0);
            }
            (new_min.y, new_min.z) = (-ry, -rz);
            if d * e > 0.0 {
                new_max.x = clip_max.x.min(0.0);
            }
            (new_max.y, new_max.z) = (ry, rz);
        }
        if e == 0.0 && g != 0.0 && a * h > 0.0 && j == 0.0 {
            let y1 = if g > 0.0 {
                clip_min.y
            } else {
                clip_min.y.max(0.0)
            };
            let y2 = if g < 0.0 {
                clip_max.y
            } else {
                clip_max.y.min(0.0)
            };
            let rx = (2.0 * g * y1 / a)
                .abs()
                .sqrt()
                .max((2.0 * g * y2 / a).abs().sqrt());
            let rz = (2.0 * g * y1 / h)
                .abs()
                .sqrt()
                .max((2.0 * g * y2 / h).abs().sqrt());
            new_min.x = -rx;
            if g < 0.0 {
                new_min.y = clip_min.y.max(0.0);
            }
            new_min.z = -rz;
            new_max.x = rx;
            if g > 0.0 {
                new_max.y = clip_max.y.min(0.0);
            }
            new_max.z = rz;
        }
        if h == 0.0 && i != 0.0 && a * e > 0.0 && j == 0.0 {
            let z1 = if i < 0.0 {
                clip_min.z.max(0.0)
            } else {
                clip_min.z
            };
            let z2 = if i > 0.0 {
                clip_max.z.min(0.0)
            } else {
                clip_max.z
            };
            let rx = (2.0 * i * z1 / a)
                .abs()
                .sqrt()
                .max((2.0 * i * z2 / a).abs().sqrt());
            let ry = (2.0 * i * z1 / e)
                .abs()
                .sqrt()
                .max((2.0 * i * z2 / e).abs().sqrt());
            (new_min.x, new_min.y) = (-rx, -ry);
            if i < 0.0 {
                new_min.z = clip_min.z.max(0.0);
            }
            (new_max.x, new_max.y) = (rx, ry);
            if i > 0.0 {
                new_max.z = clip_max.z.min(0.0);
            }
        }

        let new_min = new_min.max(clip_min);
        let new_max = new_max.min(clip_max);
        let volume = (new_max - new_min).element_product();
        if volume < old_volume {
            self.automatic_bounds = true;
            let lo = new_min + t1;
            let hi = new_max + t1;
            let len = hi - lo;
            self.bbox =
                if len.x > CRITICAL_LENGTH || len.y > CRITICAL_LENGTH || len.z > CRITICAL_LENGTH {
                    (
                        DVec3::splat(-BOUND_HUGE / 2.0),
                        DVec3::splat(BOUND_HUGE / 2.0),
                    )
                } else {
                    (lo, hi)
                };
        }
    }

    /// The coefficients as POV-Ray's symmetric-less 4×4 matrix (`Quadric_To_Matrix`).
    fn as_matrix(&self) -> Mat {
        let mut m = [[0.0; 4]; 4];
        m[0][0] = self.square.x;
        m[1][1] = self.square.y;
        m[2][2] = self.square.z;
        m[0][1] = self.mixed.x;
        m[0][2] = self.mixed.y;
        m[0][3] = self.linear.x;
        m[1][2] = self.mixed.z;
        m[1][3] = self.linear.y;
        m[2][3] = self.linear.z;
        m[3][3] = self.constant;
        m
    }

    /// Reads the coefficients back, pairing the mirrored elements (`Matrix_To_Quadric`).
    fn set_from_matrix(&mut self, m: &Mat) {
        self.square = DVec3::new(m[0][0], m[1][1], m[2][2]);
        self.mixed = DVec3::new(m[0][1] + m[1][0], m[0][2] + m[2][0], m[1][2] + m[2][1]);
        self.linear = DVec3::new(m[0][3] + m[3][0], m[1][3] + m[3][1], m[2][3] + m[3][2]);
        self.constant = m[3][3];
    }
}

impl Geometry for Quadric {
    /// The ray's quadratic `a t² + 2b t + c`: both roots `(−b ± √(b² − ac)) / a` when the
    /// discriminant is positive, or the linear root `−c / 2b` and `MAX_DISTANCE` when
    /// `a = 0`; each kept in `(DEPTH_TOLERANCE, MAX_DISTANCE)`, `+√` first (POV-Ray
    /// `Quadric::Intersect`, `Quadric::All_Intersections`).
    fn intersections(&self, ray: &Ray, hit: &mut dyn FnMut(f64, u32)) {
        let (o, d) = (ray.origin, ray.direction);
        let (qa, qe, qh) = (self.square.x, self.square.y, self.square.z);
        let (qb, qc, qf) = (self.mixed.x, self.mixed.y, self.mixed.z);
        let (qd, qg, qi) = (self.linear.x, self.linear.y, self.linear.z);
        let qj = self.constant;
        let a =
            d.x * (qa * d.x + qb * d.y + qc * d.z) + d.y * (qe * d.y + qf * d.z) + d.z * qh * d.z;
        let b = d.x * (qa * o.x + 0.5 * (qb * o.y + qc * o.z + qd))
            + d.y * (qe * o.y + 0.5 * (qb * o.x + qf * o.z + qg))
            + d.z * (qh * o.z + 0.5 * (qc * o.x + qf * o.y + qi));
        let c = o.x * (qa * o.x + qb * o.y + qc * o.z + qd)
            + o.y * (qe * o.y + qf * o.z + qg)
            + o.z * (qh * o.z + qi)
            + qj;
        let (t1, t2) = if a != 0.0 {
            let disc = b * b - a * c;
            if disc <= 0.0 {
                return;
            }
            let disc = disc.sqrt();
            ((-b + disc) / a, (-b - disc) / a)
        } else {
            if b == 0.0 {
                return;
            }
            (-0.5 * c / b, MAX_DISTANCE)
        };
        for t in [t1, t2] {
            if t > QUADRIC_DEPTH_TOLERANCE && t < MAX_DISTANCE {
                hit(t, 0);
            }
        }
    }

    /// The quadric's value at `p` is ≤ 0 (POV-Ray `Quadric::Inside`); an inverted one has
    /// its coefficients negated.
    fn inside(&self, p: DVec3) -> bool {
        let (qa, qe, qh) = (self.square.x, self.square.y, self.square.z);
        let (qb, qc, qf) = (self.mixed.x, self.mixed.y, self.mixed.z);
        let (qd, qg, qi) = (self.linear.x, self.linear.y, self.linear.z);
        p.x * (qa * p.x + qb * p.y + qd)
            + p.y * (qe * p.y + qf * p.z + qg)
            + p.z * (qh * p.z + qc * p.x + qi)
            + self.constant
            <= 0.0
    }

    /// The gradient, normalised; `+x` where it vanishes (POV-Ray `Quadric::Normal`).
    fn normal(&self, p: DVec3, _: u32) -> DVec3 {
        let (qa, qe, qh) = (self.square.x, self.square.y, self.square.z);
        let (qb, qc, qf) = (self.mixed.x, self.mixed.y, self.mixed.z);
        let (qd, qg, qi) = (self.linear.x, self.linear.y, self.linear.z);
        let n = DVec3::new(
            2.0 * qa * p.x + qb * p.y + qc * p.z + qd,
            qb * p.x + 2.0 * qe * p.y + qf * p.z + qg,
            qc * p.x + qf * p.y + 2.0 * qh * p.z + qi,
        );
        let len = n.length();
        if len == 0.0 {
            DVec3::X
        } else {
            n * (1.0 / len)
        }
    }

    /// POV-Ray's box, `None` when its volume marks it infinite or the quadric was
    /// inverted (POV-Ray leaves inverted objects out of box overlaps).
    fn bounds(&self) -> Option<Bounds> {
        let volume = (self.bbox.1 - self.bbox.0).element_product();
        if self.inverted || volume > INFINITE_VOLUME {
            None
        } else {
            Some(self.bbox)
        }
    }

    /// `Q ← M⁻¹ · Q · (M⁻¹)ᵀ` in POV-Ray's row layout, the box carried along and held
    /// within `±BOUND_HUGE/2` (POV-Ray `Quadric::Transform`, `Recompute_BBox`).
    fn transform(&mut self, t: &Transform, _: &TransformOp) {
        let inv_cols = t.inverse.to_cols_array_2d();
        // POV-Ray's row i is glam's column i.
        let inv: Mat = inv_cols;
        let mut inv_t = [[0.0; 4]; 4];
        for (r, row) in inv_t.iter_mut().enumerate() {
            for (c, v) in row.iter_mut().enumerate() {
                *v = inv[c][r];
            }
        }
        let q = mat_mul(&mat_mul(&inv, &self.as_matrix()), &inv_t);
        self.set_from_matrix(&q);
        let (lo, hi) = t.bounds(self.bbox.0, self.bbox.1);
        let limit = DVec3::splat(BOUND_HUGE / 2.0);
        self.bbox = (lo.max(-limit), hi.min(limit));
    }

    /// Negates every coefficient (POV-Ray `Quadric::Invert`).
    fn invert(&mut self) -> bool {
        self.square = -self.square;
        self.mixed = -self.mixed;
        self.linear = -self.linear;
        self.constant = -self.constant;
        self.inverted = !self.inverted;
        true
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn hits(s: &Quadric, r: &Ray) -> Vec<f64> {
        let mut v = Vec::new();
        s.intersections(r, &mut |t, _| v.push(t));
        v
    }

    fn unit_sphere() -> Quadric {
        Quadric::new(DVec3::ONE, DVec3::ZERO, DVec3::ZERO, -1.0)
    }

    #[test]
    fn sphere_from_outside_and_inside() {
        let q = unit_sphere();
        let r = Ray::new(DVec3::new(0.0, 0.0, -3.0), DVec3::Z);
        assert_eq!(hits(&q, &r), vec![4.0, 2.0]);
        let n = q.normal(r.at(2.0), 0);
        assert_eq!(n, DVec3::NEG_Z);
        let inner = Ray::new(DVec3::ZERO, DVec3::X);
        assert_eq!(hits(&q, &inner), vec![1.0]);
        let miss = Ray::new(DVec3::new(0.0, 2.0, -3.0), DVec3::Z);
        assert!(hits(&q, &miss).is_empty());
        assert!(q.inside(DVec3::ZERO) && !q.inside(DVec3::splat(1.0)));
        assert_eq!(q.bounds(), Some((DVec3::splat(-1.0), DVec3::splat(1.0))));
        assert!(q.automatic_bounds);
    }

    #[test]
    fn transforms_rewrite_the_coefficients() {
        let mut q = unit_sphere();
        for op in [
            TransformOp::Scale(DVec3::new(2.0, 1.0, 1.0)),
            TransformOp::Translate(DVec3::new(0.0, 0.0, 5.0)),
        ] {
            q.transform(&Transform::from_op(&op), &op);
        }
        let r = Ray::new(DVec3::new(-5.0, 0.0, 5.0), DVec3::X);
        let mut h = hits(&q, &r);
        h.sort_by(f64::total_cmp);
        assert!(
            (h[0] - 3.0).abs() < 1e-12 && (h[1] - 7.0).abs() < 1e-12,
            "{h:?}"
        );
        let (lo, hi) = q.bounds().unwrap();
        assert!((lo - DVec3::new(-2.0, -1.0, 4.0)).length() < 1e-12);
        assert!((hi - DVec3::new(2.0, 1.0, 6.0)).length() < 1e-12);
        let mut r = q;
        let op = TransformOp::Rotate(DVec3::new(0.0, 0.0, 90.0));
        r.transform(&Transform::from_op(&op), &op);
        assert!(r.inside(DVec3::new(0.0, 1.9, 5.0)) && !r.inside(DVec3::new(1.9, 0.0, 5.0)));
    }

    #[test]
    fn cylinder_is_unbounded_and_inversion_flips_the_inside() {
        // x² + z² − 1: a cylinder along y.
        let mut q = Quadric::new(DVec3::new(1.0, 0.0, 1.0), DVec3::ZERO, DVec3::ZERO, -1.0);
        assert_eq!(q.bounds(), None);
        assert!(q.inside(DVec3::new(0.0, 100.0, 0.0)));
        // A ray along the axis is parallel: a = 0 and b = 0.
        let along = Ray::new(DVec3::ZERO, DVec3::Y);
        assert!(hits(&q, &along).is_empty());
        assert!(q.invert());
        assert!(!q.inside(DVec3::ZERO) && q.inside(DVec3::new(3.0, 0.0, 0.0)));
        // A plane x = 1 written as a quadric: one linear root.
        let p = Quadric::new(DVec3::ZERO, DVec3::ZERO, DVec3::new(1.0, 0.0, 0.0), -1.0);
        let r = Ray::new(DVec3::new(-2.0, 0.0, 0.0), DVec3::X);
        assert_eq!(hits(&p, &r), vec![3.0]);
    }
}
