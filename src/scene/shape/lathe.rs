//! `lathe { [spline] n, <r, h>… }` (POV-Ray `lathe.cpp`): a 2-D spline curve
//! `(x(w), y(w))`, `w ∈ [0, 1]` per segment, turned about the y axis. A ray hits it where
//! `x(w)² = (distance from the axis at height y(w))²`, a polynomial in `w` of degree 2, 4 or
//! 6 for linear, quadratic and cubic or Bézier segments.

use glam::{DVec2, DVec3};

use super::bcyl::{self, BCyl, cmax, cmin};
use super::{Bounds, Geometry};
use crate::scene::geometry::{EPSILON, MAX_DISTANCE, Ray};
use crate::scene::polysolve::{MAX_ORDER, solve_polynomial};
use crate::scene::transform::Transform;
use crate::sdl::ast::{SplineKind, SweptNode, TransformOp};

/// Smallest distance a hit is accepted at (the file's own `DEPTH_TOLERANCE`).
const DEPTH_TOLERANCE: f64 = 1.0e-4;
/// POV-Ray's `BOUND_HUGE`.
const BOUND_HUGE: f64 = 2.0e10;
/// The part code of a curve hit in the packed `sub`.
const CURVE: u32 = 3;

/// One spline segment: `A·w³ + B·w² + C·w + D`, x the radius and y the height.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) struct Segment {
    pub(super) a: DVec2,
    pub(super) b: DVec2,
    pub(super) c: DVec2,
    pub(super) d: DVec2,
}

impl Segment {
    /// The segment's coefficients of one axis (`0` = x, `1` = y), highest first.
    #[inline]
    pub(super) fn axis(&self, i: usize) -> [f64; 4] {
        [self.a[i], self.b[i], self.c[i], self.d[i]]
    }

    /// The segment of `kind` starting at point `i` of `p` (POV-Ray's interpolation in
    /// `Compute_Lathe`, which `Compute_Prism` shares but for its reversed Bézier).
    pub(super) fn of(kind: SplineKind, p: &[DVec2], i: usize) -> Segment {
        let (p0, p1) = (p[i], p[i + 1]);
        match kind {
            SplineKind::Linear => Segment {
                a: DVec2::ZERO,
                b: DVec2::ZERO,
                c: -1.0 * p0 + 1.0 * p1,
                d: 1.0 * p0,
            },
            SplineKind::Quadratic => {
                let p2 = p[i + 2];
                Segment {
                    a: DVec2::ZERO,
                    b: 0.5 * p0 - 1.0 * p1 + 0.5 * p2,
                    c: -0.5 * p0 + 0.5 * p2,
                    d: 1.0 * p1,
                }
            }
            SplineKind::Cubic => {
                let (p2, p3) = (p[i + 2], p[i + 3]);
                Segment {
                    a: -0.5 * p0 + 1.5 * p1 - 1.5 * p2 + 0.5 * p3,
                    b: p0 - 2.5 * p1 + 2.0 * p2 - 0.5 * p3,
                    c: -0.5 * p0 + 0.5 * p2,
                    d: p1,
                }
            }
            SplineKind::Bezier => {
                let (p2, p3) = (p[i + 2], p[i + 3]);
                Segment {
                    a: p3 - 3.0 * p2 + 3.0 * p1 - p0,
                    b: 3.0 * p2 - 6.0 * p1 + 3.0 * p0,
                    c: 3.0 * p1 - 3.0 * p0,
                    d: p0,
                }
            }
        }
    }

    /// The extent of the segment, `(min, max)`: its end points (all four control points
    /// of a Bézier) widened by the turning points of a quadratic or cubic one (POV-Ray
    /// `Compute_Lathe` and `Compute_Prism`).
    pub(super) fn extent(&self, kind: SplineKind, p: &[DVec2], i: usize) -> (DVec2, DVec2) {
        let (mut x, mut y) = match kind {
            SplineKind::Linear => (
                [p[i].x, p[i + 1].x, p[i].x, p[i + 1].x],
                [p[i].y, p[i + 1].y, p[i].y, p[i + 1].y],
            ),
            SplineKind::Quadratic | SplineKind::Cubic => (
                [p[i + 1].x, p[i + 2].x, p[i + 1].x, p[i + 2].x],
                [p[i + 1].y, p[i + 2].y, p[i + 1].y, p[i + 2].y],
            ),
            SplineKind::Bezier => (
                [p[i].x, p[i + 1].x, p[i + 2].x, p[i + 3].x],
                [p[i].y, p[i + 1].y, p[i + 2].y, p[i + 3].y],
            ),
        };
        if matches!(kind, SplineKind::Quadratic | SplineKind::Cubic) {
            for (axis, v) in [(0, &mut x), (1, &mut y)] {
                let [a, b, c, d] = self.axis(axis);
                let mut roots = [0.0; MAX_ORDER];
                let mut n = solve_polynomial(2, &[3.0 * a, 2.0 * b, c], &mut roots, false, 0.0);
                while n > 0 {
                    n -= 1;
                    let r = roots[n];
                    if (0.0..=1.0).contains(&r) {
                        v[n] = r * (r * (r * a + b) + c) + d;
                    }
                }
            }
        }
        (
            DVec2::new(
                cmin(cmin(x[0], x[1]), cmin(x[2], x[3])),
                cmin(cmin(y[0], y[1]), cmin(y[2], y[3])),
            ),
            DVec2::new(
                cmax(cmax(x[0], x[1]), cmax(x[2], x[3])),
                cmax(cmax(y[0], y[1]), cmax(y[2], y[3])),
            ),
        )
    }
}

/// A lathe.
#[derive(Debug, Clone, PartialEq)]
pub struct Lathe {
    /// Object → world.
    pub transform: Transform,
    /// The spline kind.
    kind: SplineKind,
    /// The segments.
    segments: Vec<Segment>,
    /// The segments' bounding rings.
    bcyl: BCyl,
    /// Smallest and largest radius, lowest and highest height.
    radius1: f64,
    radius2: f64,
    height1: f64,
    height2: f64,
    /// Bits of the packed `sub` that hold the segment.
    seg_bits: u32,
    /// Whether the polynomials are solved with Sturm sequences.
    pub sturm: bool,
}

impl Lathe {
    /// The lathe through `node.points` (enough for its spline, checked by the parser)
    /// (POV-Ray `Compute_Lathe`).
    pub fn new(node: &SweptNode) -> Lathe {
        let p: &[DVec2] = &node.points;
        let kind = node.spline;
        let count = match kind {
            SplineKind::Linear => p.len() - 1,
            SplineKind::Quadratic => p.len() - 2,
            SplineKind::Cubic => p.len() - 3,
            SplineKind::Bezier => p.len() / 4,
        };
        let step = if kind == SplineKind::Bezier { 4 } else { 1 };
        let mut segments = Vec::with_capacity(count);
        let (mut r1, mut r2, mut h1, mut h2) = (Vec::new(), Vec::new(), Vec::new(), Vec::new());
        let (mut xmax, mut ymax) = (-BOUND_HUGE, -BOUND_HUGE);
        let (mut xmin, mut ymin) = (BOUND_HUGE, BOUND_HUGE);
        for s in 0..count {
            let i = s * step;
            let seg = Segment::of(kind, p, i);
            let (lo, hi) = seg.extent(kind, p, i);
            segments.push(seg);
            r1.push(lo.x);
            r2.push(hi.x);
            h1.push(lo.y);
            h2.push(hi.y);
            xmin = cmin(xmin, lo.x);
            xmax = cmax(xmax, hi.x);
            ymin = cmin(ymin, lo.y);
            ymax = cmax(ymax, hi.y);
        }
        Lathe {
            transform: Transform::IDENTITY,
            kind,
            seg_bits: bcyl::segment_bits(segments.len()),
            segments,
            bcyl: BCyl::new(&r1, &r2, &h1, &h2),
            radius1: xmin,
            radius2: xmax,
            height1: ymin,
            height2: ymax,
            sturm: node.sturm,
        }
    }
}

/// Whether a world distance is one POV-Ray keeps (`Lathe::test_hit`).
#[inline]
fn accept(d: f64) -> bool {
    d > DEPTH_TOLERANCE && d < MAX_DISTANCE
}

impl Geometry for Lathe {
    /// After the bounding tests, for each segment whose ring the ray passes (nearest first)
    /// the roots `w ∈ [0, 1]` of the segment's polynomial, last root first; the distance
    /// comes from the height `y(w)`, or for a level ray from the circle of radius `x(w)`
    /// (POV-Ray `Lathe::Intersect`).
    /// POV-Ray skips the segments that start beyond its nearest hit so far for an object
    /// outside a CSG; only farther hits are lost that way, so all are reported here.
    fn intersections(&self, ray: &Ray, hit: &mut dyn FnMut(f64, u32)) {
        let (p, d) = super::local_ray(&self.transform, ray);
        let len = d.length();
        // POV-Ray's `VInverseScaleEq`: a multiplication by the reciprocal.
        let d = d * (1.0 / len);
        let dylen = d.y * len;
        if (d.y >= 0.0 && p.y > self.height2)
            || (d.y <= 0.0 && p.y < self.height1)
            || (d.x >= 0.0 && p.x > self.radius2)
            || (d.x <= 0.0 && p.x < -self.radius2)
        {
            return;
        }
        let mut r0 = (p.x * d.z - p.z * d.x).abs();
        let r = d.x * d.x + d.z * d.z;
        if r > 0.0 {
            r0 /= r.sqrt();
        }
        if r0 > self.radius2 {
            return;
        }
        let m = d.x * p.x + d.z * p.z;
        let dy2 = d.y * d.y;
        let sturm = self.sturm;
        self.bcyl.with_intervals(p, d, |intervals| {
            let mut roots = [0.0; MAX_ORDER];
            let mut roots2 = [0.0; MAX_ORDER];
            for iv in intervals {
                let e = &self.segments[iv.n];
                let (a, b, c, dd) = (e.a, e.b, e.c, e.d);
                let dyp = dd.y - p.y;
                let last =
                    dyp * (dyp * r + 2.0 * d.y * m) + dy2 * (p.x * p.x + p.z * p.z - dd.x * dd.x);
                let second_last = 2.0 * (c.y * (dyp * r + d.y * m) - c.x * dd.x * dy2);
                let mut n1 = match self.kind {
                    SplineKind::Linear => {
                        let x = [c.y * c.y * r - c.x * c.x * dy2, second_last, last];
                        solve_polynomial(2, &x, &mut roots, false, 0.0)
                    }
                    SplineKind::Quadratic => {
                        let x = [
                            b.y * b.y * r - b.x * b.x * dy2,
                            2.0 * (b.y * c.y * r - b.x * c.x * dy2),
                            r * (2.0 * b.y * dyp + c.y * c.y) + 2.0 * b.y * d.y * m
                                - (2.0 * b.x * dd.x + c.x * c.x) * dy2,
                            second_last,
                            last,
                        ];
                        solve_polynomial(4, &x, &mut roots, sturm, 0.0)
                    }
                    SplineKind::Cubic | SplineKind::Bezier => {
                        let x = [
                            a.y * a.y * r - a.x * a.x * dy2,
                            2.0 * (a.y * b.y * r - a.x * b.x * dy2),
                            (2.0 * a.y * c.y + b.y * b.y) * r - (2.0 * a.x * c.x + b.x * b.x) * dy2,
                            2.0 * ((a.y * dd.y + b.y * c.y - a.y * p.y) * r + a.y * d.y * m
                                - (a.x * dd.x + b.x * c.x) * dy2),
                            (2.0 * b.y * dyp + c.y * c.y) * r + 2.0 * b.y * d.y * m
                                - (2.0 * b.x * dd.x + c.x * c.x) * dy2,
                            second_last,
                            last,
                        ];
                        solve_polynomial(6, &x, &mut roots, sturm, 0.0)
                    }
                };
                while n1 > 0 {
                    n1 -= 1;
                    let w = roots[n1];
                    if !(0.0..=1.0).contains(&w) {
                        continue;
                    }
                    let sub = bcyl::pack(CURVE, iv.n, w, self.seg_bits);
                    if d.y.abs() > EPSILON {
                        let k = w * (w * (w * a.y + b.y) + c.y) + dd.y - p.y;
                        if accept(k / dylen) {
                            hit(k / dylen, sub);
                        }
                    } else {
                        let k = w * (w * (w * a.x + b.x) + c.x) + dd.x;
                        let x2 = [r, 2.0 * m, p.x * p.x + p.z * p.z - k * k];
                        let mut n2 = solve_polynomial(2, &x2, &mut roots2, false, 0.0);
                        while n2 > 0 {
                            n2 -= 1;
                            if accept(roots2[n2] / len) {
                                hit(roots2[n2] / len, sub);
                            }
                        }
                    }
                }
            }
        });
    }

    /// An odd number of curve crossings on the ray from the point outwards along its
    /// height (POV-Ray `Lathe::Inside`).
    fn inside(&self, p: DVec3) -> bool {
        let q = self.transform.inverse_point(p);
        let mut crossings = 0;
        if q.y >= self.height1 && q.y <= self.height2 {
            let r = (q.x * q.x + q.z * q.z).sqrt();
            if r >= self.radius1 && r <= self.radius2 {
                let mut roots = [0.0; MAX_ORDER];
                for (i, e) in self.segments.iter().enumerate() {
                    let (lo, hi) = self.bcyl.heights(i);
                    if q.y >= lo - EPSILON && q.y <= hi + EPSILON {
                        let x = [e.a.y, e.b.y, e.c.y, e.d.y - q.y];
                        let mut n = solve_polynomial(3, &x, &mut roots, self.sturm, 0.0);
                        while n > 0 {
                            n -= 1;
                            let w = roots[n];
                            if (0.0..=1.0).contains(&w) {
                                let k = w * (w * (w * e.a.x + e.b.x) + e.c.x) + e.d.x - r;
                                if k >= 0.0 {
                                    crossings += 1;
                                }
                            }
                        }
                    }
                }
            }
        }
        crossings & 1 == 1
    }

    /// The profile's tangent turned a quarter about the axis, `+y` on the axis itself
    /// (POV-Ray `Lathe::Normal`); the spline parameter is recovered to full precision from
    /// the hit point.
    fn normal(&self, p: DVec3, sub: u32) -> DVec3 {
        let (_, segment, w0) = bcyl::unpack(sub, self.seg_bits);
        let e = &self.segments[segment];
        let q = self.transform.inverse_point(p);
        let r2 = q.x * q.x + q.z * q.z;
        let n = if r2 > EPSILON {
            let r = r2.sqrt();
            let w = bcyl::refine(
                w0,
                bcyl::quantum(self.seg_bits),
                [(e.axis(1), q.y), (e.axis(0), r)],
            );
            let dx = w * (3.0 * e.a.x * w + 2.0 * e.b.x) + e.c.x;
            let dy = w * (3.0 * e.a.y * w + 2.0 * e.b.y) + e.c.y;
            DVec3::new(dy * q.x, -dx * r, dy * q.z)
        } else {
            DVec3::Y
        };
        self.transform.normal(n).normalize()
    }

    /// The overall cylinder's box under the transform (POV-Ray `Lathe::Compute_BBox`).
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

    fn lathe(kind: SplineKind, points: &[(f64, f64)]) -> Lathe {
        Lathe::new(&SweptNode {
            spline: kind,
            points: points.iter().map(|&(x, y)| DVec2::new(x, y)).collect(),
            ..SweptNode::default()
        })
    }

    #[test]
    fn a_linear_cone() {
        // Radius 1 at y = 0 down to 0 at y = 1, closed by the axis.
        let l = lathe(SplineKind::Linear, &[(0.0, 0.0), (1.0, 0.0), (0.0, 1.0)]);
        let across = Ray::new(DVec3::new(-3.0, 0.5, 0.0), DVec3::X);
        let mut h = Vec::new();
        l.intersections(&across, &mut |t, s| h.push((t, s)));
        let mut ts: Vec<f64> = h.iter().map(|x| x.0).collect();
        ts.sort_by(f64::total_cmp);
        assert_eq!(ts.len(), 2, "{h:?}");
        assert!(
            (ts[0] - 2.5).abs() < 1e-9 && (ts[1] - 3.5).abs() < 1e-9,
            "{ts:?}"
        );
        let (t, s) = *h.iter().find(|x| x.0 == ts[0]).unwrap();
        let n = l.normal(across.at(t), s);
        let want = DVec3::new(-1.0, 1.0, 0.0).normalize();
        assert!((n - want).length() < 1e-9, "{n}");
        assert!(l.inside(DVec3::new(0.2, 0.5, 0.1)));
        assert!(!l.inside(DVec3::new(0.7, 0.5, 0.0)));
    }

    #[test]
    fn a_bezier_profile_is_hit_from_above() {
        let l = lathe(
            SplineKind::Bezier,
            &[(0.0, 0.0), (2.0, 0.0), (2.0, 1.0), (0.0, 1.0)],
        );
        let down = Ray::new(DVec3::new(0.5, 3.0, 0.0), DVec3::NEG_Y);
        let mut n = 0;
        l.intersections(&down, &mut |_, _| n += 1);
        assert_eq!(n, 2);
        assert!(l.inside(DVec3::new(0.5, 0.5, 0.0)));
    }
}
