//! `sphere_sweep { linear_spline | cubic_spline | b_spline  count, <c>, r … [tolerance T] }`
//! (POV-Ray `sphsweep.cpp`): the union of the spheres whose centres and radii follow a
//! spline through (or, for a B-spline, near) the modeling spheres. Each segment's side is
//! found as the roots of a polynomial in the spline parameter (degree 2 for a linear
//! segment, 10 for a cubic one), each segment is closed at both ends, and a sphere sits at
//! every joint; the hits inside the sweep are then dropped by counting entries and exits.

use std::cell::RefCell;

use glam::DVec3;

use super::{Bounds, Geometry};
use crate::scene::geometry::{EPSILON, MAX_DISTANCE, Ray};
use crate::scene::polysolve::{MAX_ORDER, solve_polynomial};
use crate::scene::transform::Transform;
use crate::sdl::ast::{SphereSweepNode, SweepSpline, TransformOp};

/// A root-side derivative below this sends a linear segment's hit to its sphere
/// (`sphsweep.cpp`'s `ZERO_TOLERANCE`).
const ZERO_TOLERANCE: f64 = 1e-4;

/// The Catmull-Rom basis, row `k` giving the weights of the four spheres in the
/// coefficient of `uᵏ` (`sphsweep.cpp`'s `Catmull_Rom_Matrix`, halves written as POV-Ray
/// writes them).
#[allow(clippy::eq_op)]
const CATMULL_ROM: [[f64; 4]; 4] = [
    [0.0 / 2.0, 2.0 / 2.0, 0.0 / 2.0, 0.0 / 2.0],
    [-1.0 / 2.0, 0.0 / 2.0, 1.0 / 2.0, 0.0 / 2.0],
    [2.0 / 2.0, -5.0 / 2.0, 4.0 / 2.0, -1.0 / 2.0],
    [-1.0 / 2.0, 3.0 / 2.0, -3.0 / 2.0, 1.0 / 2.0],
];

/// The uniform cubic B-spline basis, same layout (`sphsweep.cpp`'s `B_Matrix`).
const B_SPLINE: [[f64; 4]; 4] = [
    [1.0 / 6.0, 4.0 / 6.0, 1.0 / 6.0, 0.0 / 6.0],
    [-3.0 / 6.0, 0.0 / 6.0, 3.0 / 6.0, 0.0 / 6.0],
    [3.0 / 6.0, -6.0 / 6.0, 3.0 / 6.0, 0.0 / 6.0],
    [-1.0 / 6.0, 3.0 / 6.0, -3.0 / 6.0, 1.0 / 6.0],
];

/// The multipliers that turn power coefficients (highest first) of degree 6 and 10 into
/// scaled Bernstein ones, for the sign test of `bezier_01` (`sphsweep.cpp`'s
/// `lcm_bezier_01`).
const LCM_6: [f64; 7] = [60.0, 10.0, 4.0, 3.0, 4.0, 10.0, 60.0];
/// As [`LCM_6`] for degree 10.
const LCM_10: [f64; 11] = [
    2520.0, 252.0, 56.0, 21.0, 12.0, 10.0, 12.0, 21.0, 56.0, 252.0, 2520.0,
];

/// Part numbers: a joint sphere is its index; a closing plane has bit 30 set, the segment
/// in the bits above the lowest and the end (0 or 1) in the lowest; a side hit has bit 31
/// set, the segment above the parameter `u`, which is kept in fixed point in the low
/// [`SphereSweep::u_bits`] bits.
const CLOSING_BIT: u32 = 1 << 30;
/// See [`CLOSING_BIT`].
const SIDE_BIT: u32 = 1 << 31;

/// A sphere: centre and radius (`SPHSWEEP_SPH`).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Ball {
    /// Centre.
    pub center: DVec3,
    /// Radius (negative after a negative uniform scale, as in POV-Ray).
    pub radius: f64,
}

/// One tubular segment: centre and radius as polynomials in `u ∈ [0, 1]`, lowest power
/// first, and its closing spheres and derivatives at both ends (`SPHSWEEP_SEG`).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
struct Segment {
    closing: [Ball; 2],
    center_deriv: [DVec3; 2],
    radius_deriv: [f64; 2],
    cubic: bool,
    center_coef: [DVec3; 4],
    radius_coef: [f64; 4],
}

impl Segment {
    /// The sphere at parameter `u`, evaluated in `Intersect_Segment`'s operation order.
    fn ball_at(&self, u: f64) -> Ball {
        let c = &self.center_coef;
        let r = &self.radius_coef;
        if self.cubic {
            Ball {
                center: c[0] + c[1] * u + c[2] * (u * u) + c[3] * (u * u * u),
                radius: r[3] * u * u * u + r[2] * u * u + r[1] * u + r[0],
            }
        } else {
            Ball {
                center: c[0] + c[1] * u,
                radius: r[1] * u + r[0],
            }
        }
    }
}

/// One hit in the segment's or sweep's own space: distance, the normal whose direction
/// the entry/exit count reads, and its part number.
#[derive(Debug, Clone, Copy)]
struct Hit {
    t: f64,
    normal: DVec3,
    sub: u32,
}

thread_local! {
    /// Scratch list of a ray's hits (POV-Ray allocates it per call).
    static HITS: RefCell<Vec<Hit>> = const { RefCell::new(Vec::new()) };
}

/// A sphere sweep.
#[derive(Debug, Clone, PartialEq)]
pub struct SphereSweep {
    /// The spline kind.
    pub spline: SweepSpline,
    /// The modeling spheres, moved by translations, rotations and uniform scales while no
    /// matrix is kept.
    pub modeling: Vec<Ball>,
    /// `tolerance`: the smallest distance a hit is kept at.
    pub depth_tolerance: f64,
    /// Own space → world, once a non-uniform scale or a matrix has been applied.
    pub transform: Option<Transform>,
    segments: Vec<Segment>,
    spheres: Vec<Ball>,
    u_bits: u32,
}

impl SphereSweep {
    /// The sweep of a parsed `sphere_sweep` (the parser has checked the sphere count).
    pub fn new(node: &SphereSweepNode) -> SphereSweep {
        let mut s = SphereSweep {
            spline: node.spline,
            modeling: node
                .spheres
                .iter()
                .map(|&(center, radius)| Ball { center, radius })
                .collect(),
            depth_tolerance: node.tolerance,
            transform: None,
            segments: Vec::new(),
            spheres: Vec::new(),
            u_bits: 0,
        };
        s.compute();
        s
    }

    /// The segments' polynomials, their closing spheres and derivatives, and the joint
    /// spheres (POV-Ray `SphereSweep::Compute`).
    fn compute(&mut self) {
        let m = &self.modeling;
        self.segments.clear();
        match self.spline {
            SweepSpline::Linear => {
                for i in 0..m.len().saturating_sub(1) {
                    let mut s = Segment::default();
                    s.center_coef[1] = m[i + 1].center - m[i].center;
                    s.radius_coef[1] = m[i + 1].radius - m[i].radius;
                    s.center_coef[0] = m[i].center;
                    s.radius_coef[0] = m[i].radius;
                    self.segments.push(s);
                }
            }
            SweepSpline::CatmullRom | SweepSpline::BSpline => {
                let basis = if self.spline == SweepSpline::CatmullRom {
                    &CATMULL_ROM
                } else {
                    &B_SPLINE
                };
                for i in 0..m.len().saturating_sub(3) {
                    let mut s = Segment {
                        cubic: true,
                        ..Segment::default()
                    };
                    for (k, row) in basis.iter().enumerate() {
                        let mut c = m[i].center * row[0];
                        let mut r = m[i].radius * row[0];
                        for j in 1..4 {
                            c += m[i + j].center * row[j];
                            r += row[j] * m[i + j].radius;
                        }
                        s.center_coef[k] = c;
                        s.radius_coef[k] = r;
                    }
                    self.segments.push(s);
                }
            }
        }
        for s in &mut self.segments {
            let n = if s.cubic { 4 } else { 2 };
            s.closing[0] = Ball {
                center: s.center_coef[0],
                radius: s.radius_coef[0],
            };
            s.center_deriv[0] = s.center_coef[1];
            s.radius_deriv[0] = s.radius_coef[1];
            let mut end = s.closing[0];
            for k in 1..n {
                end.center += s.center_coef[k];
                end.radius += s.radius_coef[k];
            }
            s.closing[1] = end;
            let (mut dc, mut dr) = (s.center_coef[1], s.radius_coef[1]);
            for k in 2..n {
                dc += s.center_coef[k] * k as f64;
                dr += k as f64 * s.radius_coef[k];
            }
            s.center_deriv[1] = dc;
            s.radius_deriv[1] = dr;
        }
        self.spheres.clear();
        self.spheres
            .extend(self.segments.iter().map(|s| s.closing[0]));
        if let Some(last) = self.segments.last() {
            self.spheres.push(last.closing[1]);
        }
        let n = self.segments.len() as u32;
        let seg_bits = 32 - n.saturating_sub(1).leading_zeros();
        self.u_bits = 31 - seg_bits.min(15);
    }

    /// The part number of a side hit of segment `seg` at parameter `u`.
    fn side_sub(&self, seg: usize, u: f64) -> u32 {
        let scale = ((1u32 << self.u_bits) - 1) as f64;
        SIDE_BIT | ((seg as u32) << self.u_bits) | (u * scale).round() as u32
    }

    /// The ray (a unit direction) against sphere `b`: both crossings, nearer first, when
    /// the ray does not start outside and point away and the half chord's square exceeds
    /// `EPSILON` (POV-Ray `SphereSweep::Intersect_Sphere`).
    fn hit_ball(o: DVec3, d: DVec3, b: &Ball, sub: u32) -> Option<[Hit; 2]> {
        let r2 = b.radius * b.radius;
        let oc = b.center - o;
        let oc2 = oc.dot(oc);
        let closest = oc.dot(d);
        if oc2 >= r2 && closest < EPSILON {
            return None;
        }
        let half2 = r2 - oc2 + closest * closest;
        if half2 <= EPSILON {
            return None;
        }
        let half = half2.sqrt();
        let inv = 1.0 / b.radius;
        let at = |t: f64| Hit {
            t,
            normal: (o + d * t - b.center) * inv,
            sub,
        };
        Some([at(closest - half), at(closest + half)])
    }

    /// The ray against segment `index`: its two closing planes (the hits inside their
    /// closing spheres), then its side, whose parameters are the polynomial's roots in
    /// `[0, 1]` (POV-Ray `SphereSweep::Intersect_Segment`).
    fn hit_segment(&self, o: DVec3, d: DVec3, index: usize, out: &mut Vec<Hit>) {
        let seg = &self.segments[index];
        let closing_sub = CLOSING_BIT | (index as u32) << 1;
        for end in 0..2 {
            let deriv = seg.center_deriv[end];
            let dot1 = d.dot(deriv);
            if dot1.abs() > EPSILON {
                let ball = &seg.closing[end];
                let dot2 = (o - ball.center).dot(deriv);
                let t = -(dot2 + ball.radius * seg.radius_deriv[end]) / dot1;
                if t > -MAX_DISTANCE && t < MAX_DISTANCE {
                    let p = o + d * t;
                    let dc = p - ball.center;
                    if dc.dot(dc) < ball.radius * ball.radius {
                        let n = if end == 0 { deriv * -1.0 } else { deriv };
                        out.push(Hit {
                            t,
                            normal: normalize(n),
                            sub: closing_sub | end as u32,
                        });
                    }
                }
            }
        }

        let c = &seg.center_coef;
        let r = &seg.radius_coef;
        let mut roots = [0.0; MAX_ORDER];
        let v = o - c[0];
        if !seg.cubic {
            let b = -2.0 * c[1].dot(d);
            let cc = 2.0 * v.dot(d);
            let dd = c[1].dot(c[1]) - r[1] * r[1];
            let e = -2.0 * (v.dot(c[1]) + r[0] * r[1]);
            let f = v.dot(v) - r[0] * r[0];
            let coef = [
                4.0 * (dd * dd) - (b * b) * dd,
                4.0 * dd * e - 2.0 * b * cc * dd,
                e * e - b * cc * e + (b * b) * f,
            ];
            let n = solve_polynomial(2, &coef, &mut roots, true, 1e-10);
            for &u in roots[..n].iter().filter(|&&u| (0.0..=1.0).contains(&u)) {
                let fp0 = 2.0 * dd * u + e;
                let fp1 = b;
                if fp1.abs() > ZERO_TOLERANCE {
                    let t = -fp0 / fp1;
                    if t > -MAX_DISTANCE && t < MAX_DISTANCE {
                        let p = o + d * t;
                        let center = c[0] + c[1] * u;
                        out.push(Hit {
                            t,
                            normal: normalize(p - center),
                            sub: self.side_sub(index, u),
                        });
                    }
                } else if let Some(h) =
                    Self::hit_ball(o, d, &seg.ball_at(u), self.side_sub(index, u))
                {
                    out.extend(h);
                }
            }
        } else {
            let b = -2.0 * c[3].dot(d);
            let cc = -2.0 * c[2].dot(d);
            let dd = -2.0 * c[1].dot(d);
            let e = 2.0 * v.dot(d);
            let f = c[3].dot(c[3]) - r[3] * r[3];
            let g = 2.0 * (c[3].dot(c[2]) - r[3] * r[2]);
            let h = 2.0 * c[3].dot(c[1]) + c[2].dot(c[2]) - 2.0 * r[3] * r[1] - r[2] * r[2];
            let i = -2.0 * (c[3].dot(v) - c[2].dot(c[1]) + r[3] * r[0] + r[2] * r[1]);
            let j = -2.0 * (c[2].dot(v) + r[2] * r[0]) + c[1].dot(c[1]) - r[1] * r[1];
            let k = -2.0 * (c[1].dot(v) + r[1] * r[0]);
            let l = v.dot(v) - r[0] * r[0];
            let (b2, c2, d2) = (b * b, cc * cc, dd * dd);
            let coef = [
                36.0 * (f * f) - 9.0 * f * b2,
                60.0 * f * g - 6.0 * g * b2 - 18.0 * b * cc * f,
                48.0 * f * h + 25.0 * (g * g)
                    - 3.0 * h * b2
                    - 13.0 * b * cc * g
                    - 8.0 * f * c2
                    - 18.0 * b * dd * f,
                36.0 * f * i + 40.0 * g * h
                    - 18.0 * b * f * e
                    - 8.0 * b * cc * h
                    - 6.0 * g * c2
                    - 14.0 * b * dd * g
                    - 14.0 * cc * dd * f,
                24.0 * f * j + 30.0 * g * i + 16.0 * (h * h) - 15.0 * b * g * e - 12.0 * cc * f * e
                    + 3.0 * j * b2
                    - 3.0 * b * cc * i
                    - 4.0 * h * c2
                    - 10.0 * b * dd * h
                    - 11.0 * cc * dd * g
                    - 5.0 * f * d2,
                12.0 * f * k + 20.0 * g * j + 24.0 * h * i
                    - 12.0 * b * h * e
                    - 10.0 * cc * g * e
                    - 6.0 * dd * f * e
                    + 6.0 * k * b2
                    + 2.0 * b * cc * j
                    - 2.0 * i * c2
                    - 6.0 * b * dd * i
                    - 8.0 * cc * dd * h
                    - 4.0 * g * d2,
                10.0 * g * k + 16.0 * h * j + 9.0 * (i * i)
                    - 9.0 * b * i * e
                    - 8.0 * cc * h * e
                    - 5.0 * dd * g * e
                    + 9.0 * l * b2
                    + 7.0 * b * cc * k
                    - 2.0 * b * dd * j
                    - 5.0 * cc * dd * i
                    - 3.0 * h * d2,
                8.0 * h * k + 12.0 * i * j - 6.0 * b * j * e - 6.0 * cc * i * e - 4.0 * dd * h * e
                    + 12.0 * b * cc * l
                    + 2.0 * k * c2
                    + 2.0 * b * dd * k
                    - 2.0 * cc * dd * j
                    - 2.0 * i * d2,
                6.0 * i * k + 4.0 * (j * j) - 3.0 * b * k * e - 4.0 * cc * j * e - 3.0 * dd * i * e
                    + 4.0 * l * c2
                    + 6.0 * b * dd * l
                    + cc * dd * k
                    - j * d2,
                4.0 * j * k - 2.0 * cc * k * e - 2.0 * dd * j * e + 4.0 * cc * dd * l,
                k * k - dd * k * e + l * d2,
            ];
            let n = bezier_01(&coef, &LCM_10, &mut roots);
            // Every root in [0, 1] takes the sphere at its parameter (POV-Ray 3.7 disables
            // the envelope-point shortcut here: its "preliminary workaround for FS#81").
            for &u in roots[..n].iter().filter(|&&u| (0.0..=1.0).contains(&u)) {
                if let Some(h) = Self::hit_ball(o, d, &seg.ball_at(u), self.side_sub(index, u)) {
                    out.extend(h);
                }
            }
        }
    }

    /// POV-Ray `SphereSweep::Find_Valid_Points`: walking the sorted hits between the first
    /// and the last, an entry (normal against the ray) is kept only from outside every part
    /// and an exit only into the outside; the others are removed.
    fn keep_valid(hits: &mut Vec<Hit>, d: DVec3) {
        let mut inside = 1i32;
        let mut i = 1;
        while i + 1 < hits.len() {
            let keep = if hits[i].normal.dot(d) < 0.0 {
                let k = inside == 0;
                inside += 1;
                k
            } else {
                let k = inside == 1;
                inside -= 1;
                k
            };
            if keep {
                i += 1;
            } else {
                hits.remove(i);
            }
        }
    }

    /// Whether own-space point `q` is inside some segment: the squared distance to the
    /// segment's sphere minus its squared radius, a polynomial in `u`, has a root in
    /// `[0, 1]` (POV-Ray `SphereSweep::Inside`; the joint spheres are not tested).
    fn inside_local(&self, q: DVec3) -> bool {
        let mut roots = [0.0; MAX_ORDER];
        for s in &self.segments {
            let c = &s.center_coef;
            let r = &s.radius_coef;
            let v = q - c[0];
            let n = if !s.cubic {
                let coef = [
                    c[1].dot(c[1]) - r[1] * r[1],
                    -2.0 * (v.dot(c[1]) + r[0] * r[1]),
                    v.dot(v) - r[0] * r[0],
                ];
                solve_polynomial(2, &coef, &mut roots, true, 1e-10)
            } else {
                let coef = [
                    c[3].dot(c[3]) - r[3] * r[3],
                    2.0 * (c[3].dot(c[2]) - r[3] * r[2]),
                    2.0 * c[3].dot(c[1]) + c[2].dot(c[2]) - 2.0 * r[3] * r[1] - r[2] * r[2],
                    -2.0 * (c[3].dot(v) - c[2].dot(c[1]) + r[3] * r[0] + r[2] * r[1]),
                    -2.0 * (c[2].dot(v) + r[2] * r[0]) + c[1].dot(c[1]) - r[1] * r[1],
                    -2.0 * (c[1].dot(v) + r[1] * r[0]),
                    v.dot(v) - r[0] * r[0],
                ];
                bezier_01(&coef, &LCM_6, &mut roots)
            };
            if roots[..n].iter().any(|u| (0.0..=1.0).contains(u)) {
                return true;
            }
        }
        false
    }

    /// The own-space normal of part `sub` at own-space point `q`.
    fn local_normal(&self, q: DVec3, sub: u32) -> DVec3 {
        if sub & SIDE_BIT != 0 {
            let seg = ((sub & !SIDE_BIT) >> self.u_bits) as usize;
            let mask = (1u32 << self.u_bits) - 1;
            let u = (sub & mask) as f64 / mask as f64;
            let Some(s) = self.segments.get(seg) else {
                return DVec3::Y;
            };
            let b = s.ball_at(u);
            if s.cubic {
                (q - b.center) * (1.0 / b.radius)
            } else {
                normalize(q - b.center)
            }
        } else if sub & CLOSING_BIT != 0 {
            let seg = ((sub & !CLOSING_BIT) >> 1) as usize;
            let Some(s) = self.segments.get(seg) else {
                return DVec3::Y;
            };
            if sub & 1 == 0 {
                normalize(s.center_deriv[0] * -1.0)
            } else {
                normalize(s.center_deriv[1])
            }
        } else {
            let Some(b) = self.spheres.get(sub as usize) else {
                return DVec3::Y;
            };
            (q - b.center) * (1.0 / b.radius)
        }
    }
}

/// POV-Ray's `VNormalizeEq`: multiplied by the reciprocal of the length.
#[inline]
fn normalize(v: DVec3) -> DVec3 {
    v * (1.0 / v.length())
}

/// POV-Ray `SphereSweep::bezier_01`: no roots when the polynomial's Bernstein
/// coefficients on `[0, 1]` (built by repeated sums of the scaled power coefficients) all
/// have one sign, else every root the shared solver finds with Sturm sequences.
fn bezier_01(coef: &[f64], lcm: &[f64], roots: &mut [f64; MAX_ORDER]) -> usize {
    let degree = coef.len() - 1;
    let mut d = [0.0; 11];
    for i in 0..=degree {
        d[i] = coef[i] * lcm[i];
    }
    let (mut non_negative, mut non_positive) = (true, true);
    for i in 0..=degree {
        non_negative = non_negative && d[degree - i] >= 0.0;
        non_positive = non_positive && d[degree - i] <= 0.0;
        if !(non_negative || non_positive) {
            return solve_polynomial(degree, coef, roots, true, 1e-10);
        }
        for j in 0..degree - i {
            d[j] += d[j + 1];
        }
    }
    0
}

impl Geometry for SphereSweep {
    /// In own space with the direction normalised: the joint spheres' hits, then each
    /// segment's, while the list has room for them (POV-Ray's `SPHSWEEP_MAX_ISECT`); sorted
    /// by distance (stably, as glibc's merge-sort `qsort`), thinned by
    /// [`SphereSweep::keep_valid`], and reported as world distances beyond the depth
    /// tolerance (POV-Ray `SphereSweep::All_Intersections`).
    fn intersections(&self, ray: &Ray, hit: &mut dyn FnMut(f64, u32)) {
        let (o, d, len) = match &self.transform {
            None => (ray.origin, ray.direction, 1.0),
            Some(t) => {
                let (o, d) = super::local_ray(t, ray);
                let len = d.length();
                (o, d * (1.0 / len), len)
            }
        };
        let max = (self.spheres.len() + self.segments.len()) * 2 + 64;
        HITS.with_borrow_mut(|hits| {
            hits.clear();
            for (i, b) in self.spheres.iter().enumerate() {
                if let Some(h) = Self::hit_ball(o, d, b, i as u32)
                    && hits.len() + 2 <= max
                {
                    for x in h {
                        if x.t > -MAX_DISTANCE && x.t < MAX_DISTANCE {
                            hits.push(x);
                        }
                    }
                }
            }
            for i in 0..self.segments.len() {
                let before = hits.len();
                self.hit_segment(o, d, i, hits);
                if hits.len() > max {
                    hits.truncate(before);
                }
            }
            if hits.is_empty() {
                return;
            }
            hits.sort_by(|a, b| a.t.partial_cmp(&b.t).unwrap_or(std::cmp::Ordering::Equal));
            Self::keep_valid(hits, d);
            for h in hits.iter() {
                let t = if self.transform.is_some() {
                    h.t / len
                } else {
                    h.t
                };
                if t > self.depth_tolerance {
                    hit(t, h.sub);
                }
            }
        });
    }

    fn inside(&self, p: DVec3) -> bool {
        let q = self.transform.as_ref().map_or(p, |t| t.inverse_point(p));
        self.inside_local(q)
    }

    /// The normal the hit was found with: from the centre of the sphere it lies on (a
    /// joint's, or the segment's sphere at the hit's parameter), or along the spline at a
    /// closing plane; carried to world space (POV-Ray `All_Intersections`).
    fn normal(&self, p: DVec3, sub: u32) -> DVec3 {
        match &self.transform {
            None => self.local_normal(p, sub),
            Some(t) => normalize(t.normal(self.local_normal(t.inverse_point(p), sub))),
        }
    }

    /// The modeling spheres' box, twice their radii for a Catmull-Rom sweep, transformed
    /// (POV-Ray `SphereSweep::Compute_BBox`).
    fn bounds(&self) -> Option<Bounds> {
        let k = if self.spline == SweepSpline::CatmullRom {
            2.0
        } else {
            1.0
        };
        let mut lo = DVec3::splat(f64::INFINITY);
        let mut hi = DVec3::splat(f64::NEG_INFINITY);
        for b in &self.modeling {
            let r = DVec3::splat(k * b.radius);
            lo = lo.min(b.center - r);
            hi = hi.max(b.center + r);
        }
        Some(match &self.transform {
            None => (lo, hi),
            Some(t) => t.bounds(lo, hi),
        })
    }

    /// While no matrix is kept, a translation, rotation or uniform scale moves the
    /// modeling spheres and the sweep is recomputed; a non-uniform scale or a matrix
    /// starts one, which every later transform joins (POV-Ray `SphereSweep::Translate`,
    /// `Rotate`, `Scale`, `Transform`).
    fn transform(&mut self, t: &Transform, op: &TransformOp) {
        if let Some(existing) = self.transform.as_mut() {
            *existing = existing.then(t);
            return;
        }
        match *op {
            TransformOp::Translate(v) => {
                for b in &mut self.modeling {
                    b.center += v;
                }
            }
            TransformOp::Rotate(_) => {
                for b in &mut self.modeling {
                    b.center = t.point(b.center);
                }
            }
            TransformOp::Scale(s) if s.x == s.y && s.x == s.z => {
                for b in &mut self.modeling {
                    b.center *= s.x;
                    b.radius *= s.x;
                }
            }
            _ => {
                self.transform = Some(*t);
                return;
            }
        }
        self.compute();
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sweep(spline: SweepSpline, spheres: &[(DVec3, f64)]) -> SphereSweep {
        SphereSweep::new(&SphereSweepNode {
            spline,
            spheres: spheres.to_vec(),
            tolerance: 1e-6,
        })
    }

    fn hits(s: &SphereSweep, r: &Ray) -> Vec<(f64, u32)> {
        let mut v = Vec::new();
        s.intersections(r, &mut |t, sub| v.push((t, sub)));
        v
    }

    #[test]
    fn linear_cylinder_like_sweep() {
        let s = sweep(
            SweepSpline::Linear,
            &[
                (DVec3::new(-2.0, 0.0, 0.0), 1.0),
                (DVec3::new(2.0, 0.0, 0.0), 1.0),
            ],
        );
        // Across the middle of the tube.
        let r = Ray::new(DVec3::new(0.0, 0.0, -5.0), DVec3::Z);
        let h = hits(&s, &r);
        assert_eq!(h.len(), 2, "{h:?}");
        assert!(
            (h[0].0 - 4.0).abs() < 1e-9 && (h[1].0 - 6.0).abs() < 1e-9,
            "{h:?}"
        );
        let n = s.normal(r.at(h[0].0), h[0].1);
        assert!((n - DVec3::NEG_Z).length() < 1e-6, "{n}");
        // Along the axis: the end caps.
        let r = Ray::new(DVec3::new(-10.0, 0.0, 0.0), DVec3::X);
        let h = hits(&s, &r);
        assert_eq!(h.len(), 2, "{h:?}");
        assert!(
            (h[0].0 - 7.0).abs() < 1e-9 && (h[1].0 - 13.0).abs() < 1e-9,
            "{h:?}"
        );
        assert!(s.inside(DVec3::new(1.0, 0.5, 0.0)));
        assert!(!s.inside(DVec3::new(1.0, 1.5, 0.0)));
    }

    #[test]
    fn cubic_sweeps_meet_their_middle() {
        let pts = [
            (DVec3::new(-3.0, 0.0, 0.0), 0.5),
            (DVec3::new(-1.0, 0.0, 0.0), 0.5),
            (DVec3::new(1.0, 0.0, 0.0), 0.5),
            (DVec3::new(3.0, 0.0, 0.0), 0.5),
        ];
        for spline in [SweepSpline::CatmullRom, SweepSpline::BSpline] {
            let s = sweep(spline, &pts);
            let r = Ray::new(DVec3::new(0.0, 5.0, 0.0), DVec3::NEG_Y);
            let h = hits(&s, &r);
            assert_eq!(h.len(), 2, "{spline:?} {h:?}");
            assert!((h[0].0 - 4.5).abs() < 1e-6, "{h:?}");
            let n = s.normal(r.at(h[0].0), h[0].1);
            assert!((n - DVec3::Y).length() < 1e-5, "{n}");
            assert!(s.inside(DVec3::new(0.0, 0.2, 0.0)));
        }
    }

    #[test]
    fn non_uniform_scale_keeps_a_matrix() {
        let mut s = sweep(
            SweepSpline::Linear,
            &[
                (DVec3::new(-2.0, 0.0, 0.0), 1.0),
                (DVec3::new(2.0, 0.0, 0.0), 1.0),
            ],
        );
        let op = TransformOp::Scale(DVec3::splat(2.0));
        s.transform(&Transform::from_op(&op), &op);
        assert!(s.transform.is_none());
        assert_eq!(s.modeling[0].radius, 2.0);
        let op = TransformOp::Scale(DVec3::new(1.0, 2.0, 1.0));
        s.transform(&Transform::from_op(&op), &op);
        assert!(s.transform.is_some());
        let r = Ray::new(DVec3::new(0.0, 10.0, 0.0), DVec3::NEG_Y);
        let h = hits(&s, &r);
        assert!((h[0].0 - 6.0).abs() < 1e-9, "{h:?}");
    }
}
