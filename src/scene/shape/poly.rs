//! `poly { order, <coefficients> [sturm] }`, `cubic { }` and `quartic { }` (POV-Ray
//! `poly.cpp`): the zero set of a polynomial in x, y and z of degree 2 to 35, kept in its
//! own space with a transform.
//!
//! The coefficients run over the terms `xⁱ yʲ zᵏ` with `i + j + k ≤ order`, `i` from
//! `order` down, then `j` down, then `k` down: for a cubic `x³, x²y, x²z, x², xy², …, 1`.

use glam::DVec3;

use super::{Bounds, Geometry};
use crate::scene::geometry::Ray;
use crate::scene::polysolve::{MAX_ORDER, solve_polynomial};
use crate::scene::transform::Transform;
use crate::sdl::ast::TransformOp;

/// Smallest own-space distance a hit is accepted at (`poly.cpp`'s `DEPTH_TOLERANCE`).
const POLY_DEPTH_TOLERANCE: f64 = 1e-4;
/// A point is inside where the polynomial is below this (`INSIDE_TOLERANCE`).
const INSIDE_TOLERANCE: f64 = 1e-4;
/// The root tolerance handed to the solver (`poly.cpp`'s `ROOT_TOLERANCE`).
const POLY_ROOT_TOLERANCE: f64 = 1e-4;
/// Quadratic and linear ray coefficients below this count as zero (`COEFF_LIMIT`).
const COEFF_LIMIT: f64 = 1e-20;

/// Pascal's triangle up to row `MAX_ORDER`: `BINOMIALS[n][k]` is n choose k.
const BINOMIALS: [[u64; MAX_ORDER + 1]; MAX_ORDER + 1] = {
    let mut b = [[0u64; MAX_ORDER + 1]; MAX_ORDER + 1];
    let mut n = 0;
    while n <= MAX_ORDER {
        b[n][0] = 1;
        let mut k = 1;
        while k <= n {
            b[n][k] = b[n - 1][k - 1] + b[n - 1][k];
            k += 1;
        }
        n += 1;
    }
    b
};

/// How many coefficients a polynomial of degree `order` in three variables has
/// (POV-Ray `term_counts`).
pub const fn term_count(order: usize) -> usize {
    (order + 1) * (order + 2) * (order + 3) / 6
}

/// A polynomial surface.
#[derive(Debug, Clone, PartialEq)]
pub struct Poly {
    /// Degree, 2 to [`MAX_ORDER`].
    pub order: usize,
    /// [`term_count`]`(order)` coefficients in POV-Ray's term order.
    pub coeffs: Vec<f64>,
    /// Own space → world.
    pub transform: Transform,
    /// Whether a cubic or quartic ray equation is solved by Sturm sequences (`sturm`);
    /// higher degrees always are.
    pub sturm: bool,
}

impl Poly {
    /// The surface of degree `order` with `coeffs` (which must number
    /// [`term_count`]`(order)`).
    pub fn new(order: usize, coeffs: Vec<f64>) -> Poly {
        assert!((2..=MAX_ORDER).contains(&order));
        assert_eq!(coeffs.len(), term_count(order));
        Poly {
            order,
            coeffs,
            transform: Transform::IDENTITY,
            sturm: false,
        }
    }

    /// Powers `v⁰ … v^order` of each coordinate of `p`, each the previous times `v`.
    fn powers(&self, p: DVec3) -> [[f64; MAX_ORDER + 1]; 3] {
        let mut pw = [[1.0; MAX_ORDER + 1]; 3];
        for (a, v) in [p.x, p.y, p.z].into_iter().enumerate() {
            pw[a][1] = v;
            for i in 2..=self.order {
                pw[a][i] = v * pw[a][i - 1];
            }
        }
        pw
    }

    /// The roots of a quadratic surface along the own-space ray `o + t·d` (`d` a unit
    /// vector): the ray coefficients expanded term by term, a linear root when the
    /// square term is below `COEFF_LIMIT` (none when the linear one is too), both
    /// quadratic roots when the discriminant is not negative (POV-Ray
    /// `Poly::intersect_quadratic`).
    fn quadratic_roots(&self, o: DVec3, d: DVec3, depths: &mut [f64; MAX_ORDER]) -> usize {
        let a = &self.coeffs;
        let (x, y, z) = (o.x, o.y, o.z);
        let (xx, yy, zz) = (d.x, d.y, d.z);
        let (x2, y2, z2) = (x * x, y * y, z * z);
        let (xx2, yy2, zz2) = (xx * xx, yy * yy, zz * zz);
        let ac =
            a[0] * xx2 + a[1] * xx * yy + a[2] * xx * zz + a[4] * yy2 + a[5] * yy * zz + a[7] * zz2;
        let bc = 2.0 * a[0] * x * xx
            + a[1] * (x * yy + xx * y)
            + a[2] * (x * zz + xx * z)
            + a[3] * xx
            + 2.0 * a[4] * y * yy
            + a[5] * (y * zz + yy * z)
            + a[6] * yy
            + 2.0 * a[7] * z * zz
            + a[8] * zz;
        let cc = a[0] * x2
            + a[1] * x * y
            + a[2] * x * z
            + a[3] * x
            + a[4] * y2
            + a[5] * y * z
            + a[6] * y
            + a[7] * z2
            + a[8] * z
            + a[9];
        if ac.abs() < COEFF_LIMIT {
            if bc.abs() < COEFF_LIMIT {
                return 0;
            }
            depths[0] = -cc / bc;
            return 1;
        }
        let disc = bc * bc - 4.0 * ac * cc;
        if disc < 0.0 {
            return 0;
        }
        let disc = disc.sqrt();
        let bc = -bc;
        let two_a = 2.0 * ac;
        depths[0] = (bc + disc) / two_a;
        depths[1] = (bc - disc) / two_a;
        2
    }

    /// The roots along the own-space ray `o + t·d` of a cubic or higher: every term's
    /// coordinates replaced by the ray's and multiplied out into one polynomial in `t`,
    /// whose exactly zero leading coefficients are dropped; only a result of degree 2 or
    /// more is solved (POV-Ray `Poly::intersect`).
    fn general_roots(&self, o: DVec3, d: DVec3, depths: &mut [f64; MAX_ORDER]) -> usize {
        let order = self.order;
        let pv = self.powers(o);
        let dv = self.powers(d);
        let mut eqn = [0.0; MAX_ORDER + 1];
        let mut tx = [0.0; MAX_ORDER + 1];
        let mut ty = [0.0; MAX_ORDER + 1];
        let mut tz = [0.0; MAX_ORDER + 1];
        // The expansion of (p + t·d)ⁿ for one coordinate, highest power of t first.
        let expand = |out: &mut [f64; MAX_ORDER + 1], axis: usize, n: usize| {
            for (h, slot) in out.iter_mut().enumerate().take(n + 1) {
                *slot = BINOMIALS[n][h] as f64 * dv[axis][n - h] * pv[axis][h];
            }
        };
        let mut term = 0;
        for i in (0..=order).rev() {
            expand(&mut tx, 0, i);
            for j in (0..=order - i).rev() {
                expand(&mut ty, 1, j);
                for k in (0..=order - i - j).rev() {
                    let c = self.coeffs[term];
                    term += 1;
                    if c == 0.0 {
                        continue;
                    }
                    expand(&mut tz, 2, k);
                    let offset = order - (i + j + k);
                    for (i1, &a) in tx.iter().enumerate().take(i + 1) {
                        for (j1, &b) in ty.iter().enumerate().take(j + 1) {
                            for (k1, &e) in tz.iter().enumerate().take(k + 1) {
                                let mut val = c;
                                val *= a;
                                val *= b;
                                val *= e;
                                eqn[offset + i1 + j1 + k1] += val;
                            }
                        }
                    }
                }
            }
        }
        let Some(first) = eqn[..=order].iter().position(|&c| c != 0.0) else {
            return 0;
        };
        let degree = order - first;
        if degree > 1 {
            solve_polynomial(
                degree,
                &eqn[first..=order],
                depths,
                self.sturm,
                POLY_ROOT_TOLERANCE,
            )
        } else {
            0
        }
    }

    /// The polynomial's value at own-space point `p`, adding the nonzero terms in term
    /// order (POV-Ray `Poly::inside`).
    fn value(&self, p: DVec3) -> f64 {
        let pw = self.powers(p);
        let order = self.order;
        let mut sum = 0.0;
        let mut term = 0;
        for i in (0..=order).rev() {
            for j in (0..=order - i).rev() {
                for k in (0..=order - i - j).rev() {
                    let c = self.coeffs[term];
                    if c != 0.0 {
                        sum += c * pw[0][i] * pw[1][j] * pw[2][k];
                    }
                    term += 1;
                }
            }
        }
        sum
    }

    /// The gradient at own-space point `p` by the general term walk, for degrees above 4
    /// (POV-Ray `Poly::normal0`).
    fn gradient_general(&self, p: DVec3) -> DVec3 {
        let pw = self.powers(p);
        let order = self.order;
        let mut g = DVec3::ZERO;
        let mut term = 0;
        for i in (0..=order).rev() {
            for j in (0..=order - i).rev() {
                for k in (0..=order - i - j).rev() {
                    let a = self.coeffs[term];
                    if i >= 1 {
                        g.x += i as f64 * a * (pw[0][i - 1] * pw[1][j] * pw[2][k]);
                    }
                    if j >= 1 {
                        g.y += j as f64 * a * (pw[0][i] * pw[1][j - 1] * pw[2][k]);
                    }
                    if k >= 1 {
                        g.z += k as f64 * a * (pw[0][i] * pw[1][j] * pw[2][k - 1]);
                    }
                    term += 1;
                }
            }
        }
        g
    }

    /// The gradient at own-space point `p` by the expanded partial derivatives of
    /// degrees 2 to 4 (POV-Ray `Poly::normal1`).
    fn gradient_low(&self, p: DVec3) -> DVec3 {
        let a = &self.coeffs;
        let (x, y, z) = (p.x, p.y, p.z);
        match self.order {
            2 => DVec3::new(
                2.0 * a[0] * x + a[1] * y + a[2] * z + a[3],
                a[1] * x + 2.0 * a[4] * y + a[5] * z + a[6],
                a[2] * x + a[5] * y + 2.0 * a[7] * z + a[8],
            ),
            3 => {
                let (x2, y2, z2) = (x * x, y * y, z * z);
                DVec3::new(
                    3.0 * a[0] * x2
                        + 2.0 * x * (a[1] * y + a[2] * z + a[3])
                        + a[4] * y2
                        + y * (a[5] * z + a[6])
                        + a[7] * z2
                        + a[8] * z
                        + a[9],
                    a[1] * x2
                        + x * (2.0 * a[4] * y + a[5] * z + a[6])
                        + 3.0 * a[10] * y2
                        + 2.0 * y * (a[11] * z + a[12])
                        + a[13] * z2
                        + a[14] * z
                        + a[15],
                    a[2] * x2
                        + x * (a[5] * y + 2.0 * a[7] * z + a[8])
                        + a[11] * y2
                        + y * (2.0 * a[13] * z + a[14])
                        + 3.0 * a[16] * z2
                        + 2.0 * a[17] * z
                        + a[18],
                )
            }
            _ => {
                let (x2, y2, z2) = (x * x, y * y, z * z);
                let (x3, y3, z3) = (x * x2, y * y2, z * z2);
                DVec3::new(
                    4.0 * a[0] * x3
                        + 3.0 * x2 * (a[1] * y + a[2] * z + a[3])
                        + 2.0
                            * x
                            * (a[4] * y2 + y * (a[5] * z + a[6]) + a[7] * z2 + a[8] * z + a[9])
                        + a[10] * y3
                        + y2 * (a[11] * z + a[12])
                        + y * (a[13] * z2 + a[14] * z + a[15])
                        + a[16] * z3
                        + a[17] * z2
                        + a[18] * z
                        + a[19],
                    a[1] * x3
                        + x2 * (2.0 * a[4] * y + a[5] * z + a[6])
                        + x * (3.0 * a[10] * y2
                            + 2.0 * y * (a[11] * z + a[12])
                            + a[13] * z2
                            + a[14] * z
                            + a[15])
                        + 4.0 * a[20] * y3
                        + 3.0 * y2 * (a[21] * z + a[22])
                        + 2.0 * y * (a[23] * z2 + a[24] * z + a[25])
                        + a[26] * z3
                        + a[27] * z2
                        + a[28] * z
                        + a[29],
                    a[2] * x3
                        + x2 * (a[5] * y + 2.0 * a[7] * z + a[8])
                        + x * (a[11] * y2
                            + y * (2.0 * a[13] * z + a[14])
                            + 3.0 * a[16] * z2
                            + 2.0 * a[17] * z
                            + a[18])
                        + a[21] * y3
                        + y2 * (2.0 * a[23] * z + a[24])
                        + y * (3.0 * a[26] * z2 + 2.0 * a[27] * z + a[28])
                        + 4.0 * a[30] * z3
                        + 3.0 * a[31] * z2
                        + 2.0 * a[32] * z
                        + a[33],
                )
            }
        }
    }
}

impl Geometry for Poly {
    /// In own space with the direction normalised, the roots above `DEPTH_TOLERANCE`
    /// (no upper limit), each distinct value once, in the solver's order, as world
    /// distances (POV-Ray `Poly::All_Intersections`).
    fn intersections(&self, ray: &Ray, hit: &mut dyn FnMut(f64, u32)) {
        let (o, d) = super::local_ray(&self.transform, ray);
        let len = d.length();
        let d = d * (1.0 / len);
        let mut depths = [0.0; MAX_ORDER];
        let n = if self.order == 2 {
            self.quadratic_roots(o, d, &mut depths)
        } else {
            self.general_roots(o, d, &mut depths)
        };
        for i in 0..n {
            let t = depths[i];
            if t > POLY_DEPTH_TOLERANCE && !depths[..i].contains(&t) {
                hit(t / len, 0);
            }
        }
    }

    /// The polynomial below `INSIDE_TOLERANCE` at the own-space point (POV-Ray
    /// `Poly::Inside`).
    fn inside(&self, p: DVec3) -> bool {
        self.value(self.transform.inverse_point(p)) < INSIDE_TOLERANCE
    }

    /// The gradient carried to world space, normalised; `+x` where it vanishes
    /// (POV-Ray `Poly::Normal`).
    fn normal(&self, p: DVec3, _: u32) -> DVec3 {
        let q = self.transform.inverse_point(p);
        let g = if self.order > 4 {
            self.gradient_general(q)
        } else {
            self.gradient_low(q)
        };
        let n = self.transform.normal(g);
        let len2 = n.dot(n);
        if len2 > 0.0 {
            n * (1.0 / len2.sqrt())
        } else {
            DVec3::X
        }
    }

    /// Infinite: POV-Ray gives a polynomial surface no box of its own
    /// (`Poly::Compute_BBox`); a clipping or bounding object narrows it.
    fn bounds(&self) -> Option<Bounds> {
        None
    }

    /// Every transform is composed into the matrix (POV-Ray `Poly::Transform`).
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

    fn hits(s: &Poly, r: &Ray) -> Vec<f64> {
        let mut v = Vec::new();
        s.intersections(r, &mut |t, _| v.push(t));
        v.sort_by(f64::total_cmp);
        v
    }

    /// `x⁴ + y⁴ + z⁴ − 1` as a quartic.
    fn superellipsoid() -> Poly {
        let mut c = vec![0.0; term_count(4)];
        c[0] = 1.0; // x⁴
        c[20] = 1.0; // y⁴
        c[30] = 1.0; // z⁴
        c[34] = -1.0;
        Poly::new(4, c)
    }

    #[test]
    fn term_counts_and_binomials() {
        assert_eq!(term_count(2), 10);
        assert_eq!(term_count(3), 20);
        assert_eq!(term_count(4), 35);
        assert_eq!(BINOMIALS[34][17], 2_333_606_220);
        assert_eq!(BINOMIALS[4][2], 6);
    }

    #[test]
    fn quartic_from_outside_and_inside() {
        for sturm in [false, true] {
            let mut p = superellipsoid();
            p.sturm = sturm;
            let r = Ray::new(DVec3::new(-5.0, 0.0, 0.0), DVec3::X);
            let h = hits(&p, &r);
            assert_eq!(h.len(), 2, "{h:?}");
            assert!(
                (h[0] - 4.0).abs() < 1e-9 && (h[1] - 6.0).abs() < 1e-9,
                "{h:?}"
            );
            let n = p.normal(r.at(h[0]), 0);
            assert!((n - DVec3::NEG_X).length() < 1e-9);
            let inner = Ray::new(DVec3::ZERO, DVec3::Y);
            let h = hits(&p, &inner);
            assert_eq!(h.len(), 1);
            assert!((h[0] - 1.0).abs() < 1e-6, "{sturm} {h:?}");
            assert!(p.inside(DVec3::ZERO) && !p.inside(DVec3::splat(0.9)));
            let miss = Ray::new(DVec3::new(-5.0, 2.0, 0.0), DVec3::X);
            assert!(hits(&p, &miss).is_empty());
        }
    }

    #[test]
    fn quadratic_and_sextic_spheres() {
        // x² + y² + z² − 1 as a poly of order 2.
        let mut c = vec![0.0; term_count(2)];
        c[0] = 1.0;
        c[4] = 1.0;
        c[7] = 1.0;
        c[9] = -1.0;
        let s = Poly::new(2, c);
        let r = Ray::new(DVec3::new(0.0, 0.0, -3.0), DVec3::Z);
        assert_eq!(hits(&s, &r), vec![2.0, 4.0]);
        // (x² + y² + z²)³ − 1: degree 6, Sturm sequences.
        let mut c = vec![0.0; term_count(6)];
        let idx = |i: usize, j: usize, k: usize| {
            let mut t = 0;
            for a in (0..=6).rev() {
                for b in (0..=6 - a).rev() {
                    for e in (0..=6 - a - b).rev() {
                        if (a, b, e) == (i, j, k) {
                            return t;
                        }
                        t += 1;
                    }
                }
            }
            unreachable!()
        };
        for (i, j, k, v) in [
            (6, 0, 0, 1.0),
            (0, 6, 0, 1.0),
            (0, 0, 6, 1.0),
            (4, 2, 0, 3.0),
            (4, 0, 2, 3.0),
            (2, 4, 0, 3.0),
            (0, 4, 2, 3.0),
            (2, 0, 4, 3.0),
            (0, 2, 4, 3.0),
            (2, 2, 2, 6.0),
        ] {
            c[idx(i, j, k)] = v;
        }
        c[term_count(6) - 1] = -1.0;
        let s6 = Poly::new(6, c);
        let h = hits(&s6, &r);
        assert_eq!(h.len(), 2, "{h:?}");
        assert!(
            (h[0] - 2.0).abs() < 1e-9 && (h[1] - 4.0).abs() < 1e-9,
            "{h:?}"
        );
        let n = s6.normal(r.at(h[0]), 0);
        assert!((n - DVec3::NEG_Z).length() < 1e-9, "{n}");
    }

    #[test]
    fn transformed_quartic() {
        let mut p = superellipsoid();
        for op in [
            TransformOp::Scale(DVec3::new(2.0, 1.0, 1.0)),
            TransformOp::Translate(DVec3::new(0.0, 3.0, 0.0)),
        ] {
            p.transform(&Transform::from_op(&op), &op);
        }
        let r = Ray::new(DVec3::new(-5.0, 3.0, 0.0), DVec3::X);
        let h = hits(&p, &r);
        assert!(
            (h[0] - 3.0).abs() < 1e-9 && (h[1] - 7.0).abs() < 1e-9,
            "{h:?}"
        );
        assert!(p.inside(DVec3::new(1.5, 3.0, 0.0)));
        assert!(!p.inside(DVec3::new(1.5, 0.0, 0.0)));
        assert_eq!(p.bounds(), None);
    }
}
