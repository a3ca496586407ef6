//! `sor { n, <r, h>… [open] }` (POV-Ray `sor.cpp`): a surface of revolution about the
//! y axis whose squared radius is a cubic in the height on each segment, `r² = A·y³ +
//! B·y² + C·y + D`, through the points and with slopes taken from their neighbours; closed
//! by a base and a cap disc unless `open`.

use glam::{DVec2, DVec3};

use super::bcyl::{BCyl, cmax, cmin};
use super::{Bounds, Geometry};
use crate::scene::geometry::{EPSILON, MAX_DISTANCE, Ray};
use crate::scene::polysolve::{MAX_ORDER, solve_polynomial};
use crate::scene::transform::Transform;
use crate::sdl::ast::{SweptNode, TransformOp};

/// Smallest distance a hit is accepted at (the file's own `DEPTH_TOLERANCE`).
const DEPTH_TOLERANCE: f64 = 1.0e-4;
/// POV-Ray's `BOUND_HUGE`.
const BOUND_HUGE: f64 = 2.0e10;

/// The part of a surface of revolution hit.
const BASE_PLANE: u32 = 1;
const CAP_PLANE: u32 = 2;
const CURVE: u32 = 3;

/// A surface of revolution.
#[derive(Debug, Clone, PartialEq)]
pub struct Sor {
    /// Object → world.
    pub transform: Transform,
    /// Per segment, `A, B, C, D` of `r² = A·y³ + B·y² + C·y + D`.
    entries: Vec<[f64; 4]>,
    /// The segments' bounding rings.
    bcyl: BCyl,
    /// The largest radius.
    radius2: f64,
    /// The lowest and highest height.
    height1: f64,
    height2: f64,
    /// Squared radii of the base and cap discs.
    base_radius_squared: f64,
    cap_radius_squared: f64,
    /// Whether the ends are capped (not `open`).
    pub closed: bool,
    /// Whether the cubic is solved with Sturm sequences.
    pub sturm: bool,
}

/// POV-Ray's `MInvers`: the inverse of a 4×4 matrix by cofactors, in its operation order.
fn invert4(m: &[[f64; 4]; 4]) -> Option<[[f64; 4]; 4]> {
    let [
        [m00, m01, m02, m03],
        [m10, m11, m12, m13],
        [m20, m21, m22, m23],
        [m30, m31, m32, m33],
    ] = *m;
    let d00 = m11 * m22 * m33 + m12 * m23 * m31 + m13 * m21 * m32
        - m31 * m22 * m13
        - m32 * m23 * m11
        - m33 * m21 * m12;
    let d01 = m10 * m22 * m33 + m12 * m23 * m30 + m13 * m20 * m32
        - m30 * m22 * m13
        - m32 * m23 * m10
        - m33 * m20 * m12;
    let d02 = m10 * m21 * m33 + m11 * m23 * m30 + m13 * m20 * m31
        - m30 * m21 * m13
        - m31 * m23 * m10
        - m33 * m20 * m11;
    let d03 = m10 * m21 * m32 + m11 * m22 * m30 + m12 * m20 * m31
        - m30 * m21 * m12
        - m31 * m22 * m10
        - m32 * m20 * m11;
    let d10 = m01 * m22 * m33 + m02 * m23 * m31 + m03 * m21 * m32
        - m31 * m22 * m03
        - m32 * m23 * m01
        - m33 * m21 * m02;
    let d11 = m00 * m22 * m33 + m02 * m23 * m30 + m03 * m20 * m32
        - m30 * m22 * m03
        - m32 * m23 * m00
        - m33 * m20 * m02;
    let d12 = m00 * m21 * m33 + m01 * m23 * m30 + m03 * m20 * m31
        - m30 * m21 * m03
        - m31 * m23 * m00
        - m33 * m20 * m01;
    let d13 = m00 * m21 * m32 + m01 * m22 * m30 + m02 * m20 * m31
        - m30 * m21 * m02
        - m31 * m22 * m00
        - m32 * m20 * m01;
    let d20 = m01 * m12 * m33 + m02 * m13 * m31 + m03 * m11 * m32
        - m31 * m12 * m03
        - m32 * m13 * m01
        - m33 * m11 * m02;
    let d21 = m00 * m12 * m33 + m02 * m13 * m30 + m03 * m10 * m32
        - m30 * m12 * m03
        - m32 * m13 * m00
        - m33 * m10 * m02;
    let d22 = m00 * m11 * m33 + m01 * m13 * m30 + m03 * m10 * m31
        - m30 * m11 * m03
        - m31 * m13 * m00
        - m33 * m10 * m01;
    let d23 = m00 * m11 * m32 + m01 * m12 * m30 + m02 * m10 * m31
        - m30 * m11 * m02
        - m31 * m12 * m00
        - m32 * m10 * m01;
    let d30 = m01 * m12 * m23 + m02 * m13 * m21 + m03 * m11 * m22
        - m21 * m12 * m03
        - m22 * m13 * m01
        - m23 * m11 * m02;
    let d31 = m00 * m12 * m23 + m02 * m13 * m20 + m03 * m10 * m22
        - m20 * m12 * m03
        - m22 * m13 * m00
        - m23 * m10 * m02;
    let d32 = m00 * m11 * m23 + m01 * m13 * m20 + m03 * m10 * m21
        - m20 * m11 * m03
        - m21 * m13 * m00
        - m23 * m10 * m01;
    let d33 = m00 * m11 * m22 + m01 * m12 * m20 + m02 * m10 * m21
        - m20 * m11 * m02
        - m21 * m12 * m00
        - m22 * m10 * m01;
    let d = m00 * d00 - m01 * d01 + m02 * d02 - m03 * d03;
    if d == 0.0 {
        return None;
    }
    Some([
        [d00 / d, -d10 / d, d20 / d, -d30 / d],
        [-d01 / d, d11 / d, -d21 / d, d31 / d],
        [d02 / d, -d12 / d, d22 / d, -d32 / d],
        [-d03 / d, d13 / d, -d23 / d, d33 / d],
    ])
}

impl Sor {
    /// The surface through `node.points` (`<radius, height>`, at least four, checked by
    /// the parser): one cubic per run of four points, fitted to the middle two and the
    /// slopes of their neighbours, and its bounding rings (POV-Ray `Compute_Sor`).
    pub fn new(node: &SweptNode) -> Result<Sor, &'static str> {
        let p: &[DVec2] = &node.points;
        let number = p.len() - 3;
        let mut entries = Vec::with_capacity(number);
        let (mut r1, mut r2, mut h1, mut h2) = (
            Vec::with_capacity(number),
            Vec::with_capacity(number),
            Vec::with_capacity(number),
            Vec::with_capacity(number),
        );
        let (mut xmax, mut ymax) = (-BOUND_HUGE, -BOUND_HUGE);
        let (mut xmin, mut ymin) = (BOUND_HUGE, BOUND_HUGE);
        for i in 0..number {
            if (p[i + 2].y - p[i].y).abs() < EPSILON || (p[i + 3].y - p[i + 1].y).abs() < EPSILON {
                return Err("Incorrect point in surface of revolution.");
            }
            let mut k = [
                p[i + 1].x * p[i + 1].x,
                p[i + 2].x * p[i + 2].x,
                (p[i + 2].x - p[i].x) / (p[i + 2].y - p[i].y),
                (p[i + 3].x - p[i + 1].x) / (p[i + 3].y - p[i + 1].y),
            ];
            k[2] *= 2.0 * p[i + 1].x;
            k[3] *= 2.0 * p[i + 2].x;
            let w1 = p[i + 1].y;
            let w2 = p[i + 2].y;
            let mat = [
                [w1 * w1 * w1, w1 * w1, w1, 1.0],
                [w2 * w2 * w2, w2 * w2, w2, 1.0],
                [3.0 * w1 * w1, 2.0 * w1, 1.0, 0.0],
                [3.0 * w2 * w2, 2.0 * w2, 1.0, 0.0],
            ];
            let m = invert4(&mat).ok_or("Singular matrix in MInvers.")?;
            let mut c = [0.0; 4];
            for (j, cj) in c.iter_mut().enumerate() {
                let v = k[0] * m[j][0] + k[1] * m[j][1] + k[2] * m[j][2] + k[3] * m[j][3];
                *cj = if v.abs() < EPSILON { 0.0 } else { v };
            }
            let [a, b, cc, d] = c;
            entries.push(c);
            // Radius extremes inside the segment.
            let y = [p[i + 1].y, p[i + 2].y];
            let mut x = [p[i + 1].x, p[i + 2].x, p[i + 1].x, p[i + 2].x];
            let mut roots = [0.0; MAX_ORDER];
            let mut n = solve_polynomial(2, &[3.0 * a, 2.0 * b, cc], &mut roots, false, 0.0);
            while n > 0 {
                n -= 1;
                let r = roots[n];
                if r >= y[0] && r <= y[1] {
                    x[n] = (r * (r * (r * a + b) + cc) + d).sqrt();
                }
            }
            r1.push(cmin(cmin(x[0], x[1]), cmin(x[2], x[3])));
            r2.push(cmax(cmax(x[0], x[1]), cmax(x[2], x[3])));
            h1.push(y[0]);
            h2.push(y[1]);
            xmin = cmin(xmin, r1[i]);
            xmax = cmax(xmax, r2[i]);
            ymin = cmin(ymin, h1[i]);
            ymax = cmax(ymax, h2[i]);
        }
        let _ = xmin;
        let eval = |c: &[f64; 4], w: f64| w * (w * (c[0] * w + c[1]) + c[2]) + c[3];
        let cap = eval(&entries[number - 1], h2[number - 1]);
        let base = eval(&entries[0], h1[0]);
        Ok(Sor {
            transform: Transform::IDENTITY,
            bcyl: BCyl::new(&r1, &r2, &h1, &h2),
            entries,
            radius2: xmax,
            height1: ymin,
            height2: ymax,
            base_radius_squared: if base < 0.0 { 0.0 } else { base },
            cap_radius_squared: if cap < 0.0 { 0.0 } else { cap },
            closed: !node.open,
            sturm: node.sturm,
        })
    }
}

/// Whether a world distance is one POV-Ray keeps (`Sor::test_hit`).
#[inline]
fn accept(d: f64) -> bool {
    d > DEPTH_TOLERANCE && d < MAX_DISTANCE
}

impl Geometry for Sor {
    /// After the bounding tests, the base disc and the cap disc of a closed one, then for
    /// each segment whose ring the ray passes (nearest first) the roots of the cubic whose
    /// height lies in the segment, last root first (POV-Ray `Sor::Intersect`).
    /// POV-Ray skips the segments that start beyond its nearest hit so far for an object
    /// outside a CSG; only farther hits are lost that way, so all are reported here.
    fn intersections(&self, ray: &Ray, hit: &mut dyn FnMut(f64, u32)) {
        let (p, d) = super::local_ray(&self.transform, ray);
        let len = d.length();
        // POV-Ray's `VInverseScaleEq`: a multiplication by the reciprocal.
        let d = d * (1.0 / len);
        if (d.y >= 0.0 && p.y > self.height2)
            || (d.y <= 0.0 && p.y < self.height1)
            || (d.x >= 0.0 && p.x > self.radius2)
            || (d.x <= 0.0 && p.x < -self.radius2)
        {
            return;
        }
        // Distance of the ray from the axis (signed, as there).
        let mut r0 = p.x * d.z - p.z * d.x;
        let a = d.x * d.x + d.z * d.z;
        if a > 0.0 {
            r0 /= a.sqrt();
        }
        if r0 > self.radius2 {
            return;
        }
        if self.closed && d.y.abs() > EPSILON {
            for (h, r2, part) in [
                (self.height1, self.base_radius_squared, BASE_PLANE),
                (self.height2, self.cap_radius_squared, CAP_PLANE),
            ] {
                if r2 > DEPTH_TOLERANCE {
                    let k = (h - p.y) / d.y;
                    let u = p.x + k * d.x;
                    let v = p.z + k * d.z;
                    if u * u + v * v <= r2 && accept(k / len) {
                        hit(k / len, part);
                    }
                }
            }
        }
        self.bcyl.with_intervals(p, d, |intervals| {
            let mut roots = [0.0; MAX_ORDER];
            for iv in intervals {
                let [ea, eb, ec, ed] = self.entries[iv.n];
                let x = [
                    ea * d.y * d.y * d.y,
                    d.y * d.y * (3.0 * ea * p.y + eb) - a,
                    d.y * (p.y * (3.0 * ea * p.y + 2.0 * eb) + ec) - 2.0 * (p.x * d.x + p.z * d.z),
                    p.y * (p.y * (ea * p.y + eb) + ec) + ed - p.x * p.x - p.z * p.z,
                ];
                let mut n = solve_polynomial(3, &x, &mut roots, self.sturm, 0.0);
                let (lo, hi) = self.bcyl.heights(iv.n);
                while n > 0 {
                    n -= 1;
                    let k = roots[n];
                    let h = p.y + k * d.y;
                    if h >= lo && h <= hi && accept(k / len) {
                        hit(k / len, CURVE | (iv.n as u32) << 2);
                    }
                }
            }
        });
    }

    /// Inside the overall cylinder and inside the radius of the first segment whose height
    /// range holds the point (POV-Ray `Sor::Inside`).
    fn inside(&self, p: DVec3) -> bool {
        let q = self.transform.inverse_point(p);
        if q.y >= self.height1 && q.y <= self.height2 {
            let r0 = q.x * q.x + q.z * q.z;
            if r0 <= self.radius2 * self.radius2 {
                for (i, e) in self.entries.iter().enumerate() {
                    let (lo, hi) = self.bcyl.heights(i);
                    if q.y >= lo && q.y <= hi {
                        let r = q.y * (q.y * (q.y * e[0] + e[1]) + e[2]) + e[3];
                        return r0 <= r;
                    }
                }
            }
        }
        false
    }

    /// `<x, −½·d(r²)/dy, z>` on the curve, ∓y on the discs (POV-Ray `Sor::Normal`).
    fn normal(&self, p: DVec3, sub: u32) -> DVec3 {
        let n = match sub & 3 {
            CURVE => {
                let q = self.transform.inverse_point(p);
                let e = &self.entries[(sub >> 2) as usize];
                let k = 0.5 * (q.y * (3.0 * e[0] * q.y + 2.0 * e[1]) + e[2]);
                DVec3::new(q.x, -k, q.z)
            }
            BASE_PLANE => DVec3::NEG_Y,
            _ => DVec3::Y,
        };
        self.transform.normal(n).normalize()
    }

    /// The overall cylinder's box under the transform (POV-Ray `Sor::Compute_BBox`).
    fn bounds(&self) -> Option<Bounds> {
        let (lo, hi) = super::bcyl::cylinder_box(self.radius2, self.height1, self.height2);
        Some(self.transform.bounds(lo, hi))
    }

    /// Every transform is kept as a matrix.
    fn transform(&mut self, t: &Transform, _: &TransformOp) {
        self.transform = self.transform.then(t);
    }

    /// `sturm` (also written among the shape's parameters) picks POV-Ray's Sturm-sequence
    /// root finder.
    fn sturm(&mut self, on: bool) -> bool {
        self.sturm = on;
        true
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn cylinder_like(open: bool) -> Sor {
        // Constant radius 1 from y = 0 to y = 2.
        let node = SweptNode {
            points: vec![
                DVec2::new(1.0, -1.0),
                DVec2::new(1.0, 0.0),
                DVec2::new(1.0, 2.0),
                DVec2::new(1.0, 3.0),
            ],
            open,
            ..SweptNode::default()
        };
        Sor::new(&node).unwrap()
    }

    #[test]
    fn a_constant_radius_is_a_cylinder() {
        let s = cylinder_like(false);
        let across = Ray::new(DVec3::new(-3.0, 1.0, 0.0), DVec3::X);
        let mut h = Vec::new();
        s.intersections(&across, &mut |t, sub| h.push((t, sub)));
        let mut ts: Vec<f64> = h.iter().map(|x| x.0).collect();
        ts.sort_by(f64::total_cmp);
        assert_eq!(ts.len(), 2, "{h:?}");
        assert!(
            (ts[0] - 2.0).abs() < 1e-9 && (ts[1] - 4.0).abs() < 1e-9,
            "{ts:?}"
        );
        let n = s.normal(across.at(ts[0]), h[0].1);
        assert!((n.x.abs() - 1.0).abs() < 1e-9, "{n}");
        let down = Ray::new(DVec3::new(0.5, 5.0, 0.0), DVec3::NEG_Y);
        let mut parts = Vec::new();
        s.intersections(&down, &mut |t, sub| parts.push((t, sub)));
        assert_eq!(parts.len(), 2, "{parts:?}");
        assert_eq!(parts[0].1, BASE_PLANE);
        assert!((parts[1].0 - 3.0).abs() < 1e-9);
        assert!(s.inside(DVec3::new(0.5, 1.0, 0.0)));
        assert!(!s.inside(DVec3::new(1.5, 1.0, 0.0)));
        let o = cylinder_like(true);
        let mut none = 0;
        o.intersections(&down, &mut |_, _| none += 1);
        assert_eq!(none, 0);
    }
}
