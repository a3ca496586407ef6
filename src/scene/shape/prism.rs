//! `prism { [spline] [sweep] h1, h2, n, <x, z>… [open] }` (POV-Ray `prism.cpp`): closed
//! 2-D spline curves in the x-z plane swept along y from `h1` to `h2`, either straight
//! (`linear_sweep`) or towards the origin (`conic_sweep`, the curve scaled by `y`), with
//! cap and base faces unless `open`. Points inside an odd number of curves are inside.

use glam::{DVec2, DVec3};

use super::bcyl::{self, cmax, cmin};
use super::lathe::Segment;
use super::{Bounds, Geometry};
use crate::scene::geometry::{EPSILON, MAX_DISTANCE, Ray};
use crate::scene::polysolve::{MAX_ORDER, solve_polynomial};
use crate::scene::transform::Transform;
use crate::sdl::ast::{SplineKind, SweptNode, TransformOp};

/// Smallest distance a hit is accepted at (the file's own `DEPTH_TOLERANCE`).
const DEPTH_TOLERANCE: f64 = 1.0e-4;
/// POV-Ray's `BOUND_HUGE`.
const BOUND_HUGE: f64 = 2.0e10;

/// The part of a prism hit (the top two bits of `sub`).
const BASE_HIT: u32 = 1;
const CAP_HIT: u32 = 2;
const SPLINE_HIT: u32 = 3;

/// One curve segment with its bounding rectangle: `x1..x2`, `y1..y2` in space (scaled by
/// the heights for a conic sweep) and `u2`, `v1..v2` in the curve's own plane.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Entry {
    seg: Segment,
    x1: f64,
    x2: f64,
    y1: f64,
    y2: f64,
    u2: f64,
    v1: f64,
    v2: f64,
}

/// A prism.
#[derive(Debug, Clone, PartialEq)]
pub struct Prism {
    /// Object → world.
    pub transform: Transform,
    /// The spline kind.
    kind: SplineKind,
    /// `conic_sweep`.
    conic: bool,
    /// The curve segments.
    entries: Vec<Entry>,
    /// Lower and upper height.
    height1: f64,
    height2: f64,
    /// Overall bounding rectangle in space (`x1..x2`, `y1..y2` = z) and of the curve
    /// (`u1..u2`, `v1..v2`).
    x1: f64,
    x2: f64,
    y1: f64,
    y2: f64,
    u1: f64,
    u2: f64,
    v1: f64,
    v2: f64,
    /// Bits of the packed `sub` that hold the segment.
    seg_bits: u32,
    /// Whether the ends are capped (not `open`).
    pub closed: bool,
    /// Whether the cubics are solved with Sturm sequences.
    pub sturm: bool,
    /// A prism whose curve does not close: never hit (POV-Ray's `DEGENERATE_FLAG`).
    pub degenerate: bool,
}

impl Prism {
    /// The prism of `node` (POV-Ray `Compute_Prism`): the segments of each sub-curve, a
    /// sub-curve ending where it returns to its first point; too few points for the last
    /// segment is an error, as there.
    pub fn new(node: &SweptNode) -> Result<Prism, &'static str> {
        let p: &[DVec2] = &node.points;
        let kind = node.spline;
        let number = p.len();
        let [height1, height2] = node.heights;
        let mut entries: Vec<Entry> = Vec::with_capacity(number);
        let (mut xmax, mut ymax) = (-BOUND_HUGE, -BOUND_HUGE);
        let (mut xmin, mut ymin) = (BOUND_HUGE, BOUND_HUGE);
        let mut first = match kind {
            SplineKind::Linear => p[0],
            _ => p[1],
        };
        let near = |a: DVec2, b: DVec2| (a.x - b.x).abs() < EPSILON && (a.y - b.y).abs() < EPSILON;
        let mut i = 0;
        while i + 1 < number {
            let needed = match kind {
                SplineKind::Linear => 1,
                SplineKind::Quadratic => 2,
                _ => 3,
            };
            if i + needed >= number {
                return Err(match kind {
                    SplineKind::Linear | SplineKind::Bezier => {
                        "Too few points in prism. Prism not closed? Control points missing?"
                    }
                    _ => "Too few points in prism.",
                });
            }
            let seg = if kind == SplineKind::Bezier {
                // The Bézier runs from the fourth point back to the first here.
                let (p0, p1, p2, p3) = (p[i], p[i + 1], p[i + 2], p[i + 3]);
                Segment {
                    a: p0 - 3.0 * p1 + 3.0 * p2 - p3,
                    b: 3.0 * p1 - 6.0 * p2 + 3.0 * p3,
                    c: 3.0 * p2 - 3.0 * p3,
                    d: p3,
                }
            } else {
                Segment::of(kind, p, i)
            };
            let (lo, hi) = seg.extent(kind, p, i);
            entries.push(Entry {
                seg,
                x1: lo.x,
                x2: hi.x,
                y1: lo.y,
                y2: hi.y,
                u2: hi.x,
                v1: lo.y,
                v2: hi.y,
            });
            xmin = cmin(xmin, lo.x);
            xmax = cmax(xmax, hi.x);
            ymin = cmin(ymin, lo.y);
            ymax = cmax(ymax, hi.y);
            match kind {
                SplineKind::Linear => {
                    if near(p[i + 1], first) {
                        i += 1;
                        if i + 1 < number {
                            first = p[i + 1];
                        }
                    }
                }
                SplineKind::Quadratic => {
                    if near(p[i + 2], first) {
                        i += 2;
                        if i + 2 < number {
                            first = p[i + 2];
                        }
                    }
                }
                SplineKind::Cubic => {
                    if near(p[i + 2], first) {
                        i += 3;
                        if i + 2 < number {
                            first = p[i + 2];
                        }
                    }
                }
                SplineKind::Bezier => i += 3,
            }
            i += 1;
        }
        let mut prism = Prism {
            transform: Transform::IDENTITY,
            kind,
            conic: node.conic,
            seg_bits: bcyl::segment_bits(entries.len()),
            entries,
            height1,
            height2,
            x1: xmin,
            x2: xmax,
            y1: ymin,
            y2: ymax,
            u1: xmin,
            u2: xmax,
            v1: ymin,
            v2: ymax,
            closed: !node.open,
            sturm: node.sturm,
            degenerate: node.unclosed,
        };
        if prism.conic {
            let scaled = |lo: f64, hi: f64| {
                let v = [lo * height1, lo * height2, hi * height1, hi * height2];
                (
                    cmin(cmin(v[0], v[1]), cmin(v[2], v[3])),
                    cmax(cmax(v[0], v[1]), cmax(v[2], v[3])),
                )
            };
            for e in &mut prism.entries {
                (e.x1, e.x2) = scaled(e.x1, e.x2);
                (e.y1, e.y2) = scaled(e.y1, e.y2);
            }
            (prism.x1, prism.x2) = scaled(prism.x1, prism.x2);
            (prism.y1, prism.y2) = scaled(prism.y1, prism.y2);
        }
        Ok(prism)
    }

    /// Whether `(u, v)` is inside the curve: an odd number of segments cross the line from
    /// it towards `+u` (POV-Ray `Prism::in_curve`).
    fn in_curve(&self, u: f64, v: f64) -> bool {
        let mut crossings = 0;
        if u >= self.u1 && u <= self.u2 && v >= self.v1 && v <= self.v2 {
            let mut roots = [0.0; MAX_ORDER];
            for e in &self.entries {
                if v >= e.v1 && v <= e.v2 && u <= e.u2 {
                    let s = &e.seg;
                    let x = [s.a.y, s.b.y, s.c.y, s.d.y - v];
                    let mut n = solve_polynomial(3, &x, &mut roots, self.sturm, 0.0);
                    while n > 0 {
                        n -= 1;
                        let w = roots[n];
                        if (0.0..=1.0).contains(&w) {
                            let k = w * (w * (w * s.a.x + s.b.x) + s.c.x) + s.d.x - u;
                            if k >= 0.0 {
                                crossings += 1;
                            }
                        }
                    }
                }
            }
        }
        crossings & 1 == 1
    }
}

/// Whether the ray passes the rectangle `x1..x2` × `z1..z2` ahead (POV-Ray
/// `Prism::test_rectangle`, used for cubic and Bézier segments of a linear sweep).
fn test_rectangle(p: DVec3, d: DVec3, x1: f64, z1: f64, x2: f64, z2: f64) -> bool {
    let (dmin, dmax);
    if d.x.abs() > EPSILON {
        if d.x > 0.0 {
            dmin = (x1 - p.x) / d.x;
            dmax = (x2 - p.x) / d.x;
            if dmax < EPSILON {
                return false;
            }
        } else {
            dmax = (x1 - p.x) / d.x;
            if dmax < EPSILON {
                return false;
            }
            dmin = (x2 - p.x) / d.x;
        }
        if dmin > dmax {
            return false;
        }
    } else {
        if p.x < x1 || p.x > x2 {
            return false;
        }
        dmin = -BOUND_HUGE;
        dmax = BOUND_HUGE;
    }
    if d.z.abs() > EPSILON {
        let (tmin, tmax) = if d.z > 0.0 {
            ((z1 - p.z) / d.z, (z2 - p.z) / d.z)
        } else {
            ((z2 - p.z) / d.z, (z1 - p.z) / d.z)
        };
        if tmax < dmax {
            if tmax < EPSILON {
                return false;
            }
            if tmin > dmin {
                if tmin > tmax {
                    return false;
                }
            } else if dmin > tmax {
                return false;
            }
        } else if tmin > dmin && tmin > dmax {
            return false;
        }
    } else if p.z < z1 || p.z > z2 {
        return false;
    }
    true
}

/// Whether a world distance is one POV-Ray keeps.
#[inline]
fn accept(d: f64) -> bool {
    d > DEPTH_TOLERANCE && d < MAX_DISTANCE
}

impl Geometry for Prism {
    /// After the bounding rectangle, the cap then the base of a closed prism, then every
    /// segment whose rectangle the ray can reach, its roots `w ∈ [0, 1]` last first, kept
    /// when the hit height is between the two heights (POV-Ray `Prism::All_Intersections`).
    fn intersections(&self, ray: &Ray, hit: &mut dyn FnMut(f64, u32)) {
        if self.degenerate {
            return;
        }
        let (p, d) = super::local_ray(&self.transform, ray);
        let len = d.length();
        // POV-Ray's `VInverseScaleEq`: a multiplication by the reciprocal.
        let d = d * (1.0 / len);
        if (d.x >= 0.0 && p.x > self.x2)
            || (d.x <= 0.0 && p.x < self.x1)
            || (d.z >= 0.0 && p.z > self.y2)
            || (d.z <= 0.0 && p.z < self.y1)
        {
            return;
        }
        if d.y.abs() < EPSILON {
            if p.y < self.height1 || p.y > self.height2 {
                return;
            }
        } else if self.closed {
            for (h, part) in [(self.height2, CAP_HIT), (self.height1, BASE_HIT)] {
                if self.conic && h.abs() <= EPSILON {
                    continue;
                }
                let k = (h - p.y) / d.y;
                if k > DEPTH_TOLERANCE && k < MAX_DISTANCE {
                    let (mut u, mut v) = (p.x + k * d.x, p.z + k * d.z);
                    if self.conic {
                        u /= h;
                        v /= h;
                    }
                    if self.in_curve(u, v) && accept(k / len) {
                        hit(k / len, part << 30);
                    }
                }
            }
        }
        if d.x.abs() <= EPSILON && d.z.abs() <= EPSILON {
            return;
        }
        let (k1, k2, k3) = (
            p.z * d.y - p.y * d.z,
            p.y * d.x - p.x * d.y,
            p.x * d.z - p.z * d.x,
        );
        let mut roots = [0.0; MAX_ORDER];
        for (j, e) in self.entries.iter().enumerate() {
            if (d.x >= 0.0 && p.x > e.x2)
                || (d.x <= 0.0 && p.x < e.x1)
                || (d.z >= 0.0 && p.z > e.y2)
                || (d.z <= 0.0 && p.z < e.y1)
            {
                continue;
            }
            let s = &e.seg;
            let mut n = 0;
            if !self.conic {
                let last = d.z * (s.d.x - p.x) - d.x * (s.d.y - p.z);
                match self.kind {
                    SplineKind::Linear => {
                        let x0 = s.c.x * d.z - s.c.y * d.x;
                        if x0.abs() > EPSILON {
                            roots[0] = -last / x0;
                            n = 1;
                        }
                    }
                    SplineKind::Quadratic => {
                        let x = [s.b.x * d.z - s.b.y * d.x, s.c.x * d.z - s.c.y * d.x, last];
                        n = solve_polynomial(2, &x, &mut roots, false, 0.0);
                    }
                    SplineKind::Cubic | SplineKind::Bezier => {
                        if test_rectangle(p, d, e.x1, e.y1, e.x2, e.y2) {
                            let x = [
                                s.a.x * d.z - s.a.y * d.x,
                                s.b.x * d.z - s.b.y * d.x,
                                s.c.x * d.z - s.c.y * d.x,
                                last,
                            ];
                            n = solve_polynomial(3, &x, &mut roots, self.sturm, 0.0);
                        }
                    }
                }
            } else {
                let last = s.d.x * k1 + s.d.y * k2 + k3;
                match self.kind {
                    SplineKind::Linear => {
                        let x0 = s.c.x * k1 + s.c.y * k2;
                        if x0.abs() > EPSILON {
                            roots[0] = -last / x0;
                            n = 1;
                        }
                    }
                    SplineKind::Quadratic => {
                        let x = [s.b.x * k1 + s.b.y * k2, s.c.x * k1 + s.c.y * k2, last];
                        n = solve_polynomial(2, &x, &mut roots, false, 0.0);
                    }
                    SplineKind::Cubic | SplineKind::Bezier => {
                        let x = [
                            s.a.x * k1 + s.a.y * k2,
                            s.b.x * k1 + s.b.y * k2,
                            s.c.x * k1 + s.c.y * k2,
                            last,
                        ];
                        n = solve_polynomial(3, &x, &mut roots, self.sturm, 0.0);
                    }
                }
            }
            while n > 0 {
                n -= 1;
                let w = roots[n];
                if !(0.0..=1.0).contains(&w) {
                    continue;
                }
                let cx = w * (w * (w * s.a.x + s.b.x) + s.c.x) + s.d.x;
                let cz = || w * (w * (w * s.a.y + s.b.y) + s.c.y) + s.d.y;
                let k = if !self.conic {
                    if d.x.abs() > EPSILON {
                        (cx - p.x) / d.x
                    } else {
                        (cz() - p.z) / d.z
                    }
                } else {
                    let h = d.x - cx * d.y;
                    if h.abs() > EPSILON {
                        (cx * p.y - p.x) / h
                    } else {
                        let kz = cz();
                        let h = d.z - kz * d.y;
                        if h.abs() > EPSILON {
                            (kz * p.y - p.z) / h
                        } else {
                            continue;
                        }
                    }
                };
                let h = p.y + k * d.y;
                if h >= self.height1 && h <= self.height2 && accept(k / len) {
                    hit(k / len, bcyl::pack(SPLINE_HIT, j, w, self.seg_bits));
                }
            }
        }
    }

    /// Between the heights (the upper one excluded) and inside the curve, scaled by the
    /// height for a conic sweep (POV-Ray `Prism::Inside`).
    fn inside(&self, p: DVec3) -> bool {
        let mut q = self.transform.inverse_point(p);
        if q.y >= self.height1 && q.y < self.height2 {
            if self.conic {
                if q.y.abs() > EPSILON {
                    q.x /= q.y;
                    q.z /= q.y;
                } else {
                    q.x = f64::INFINITY;
                    q.z = f64::INFINITY;
                }
            }
            return self.in_curve(q.x, q.z);
        }
        false
    }

    /// The curve's tangent turned a quarter in the x-z plane (tilted for a conic sweep),
    /// `+y` for the cap and base (POV-Ray `Prism::Normal`); the spline parameter is
    /// recovered to full precision from the hit point.
    fn normal(&self, p: DVec3, sub: u32) -> DVec3 {
        let (kind, segment, w0) = bcyl::unpack(sub, self.seg_bits);
        let mut n = DVec3::Y;
        if kind == SPLINE_HIT {
            let s = &self.entries[segment].seg;
            let q = self.transform.inverse_point(p);
            let (u, v) = if self.conic && q.y.abs() > EPSILON {
                (q.x / q.y, q.z / q.y)
            } else {
                (q.x, q.z)
            };
            let w = if self.kind == SplineKind::Linear {
                w0
            } else {
                bcyl::refine(
                    w0,
                    bcyl::quantum(self.seg_bits),
                    [(s.axis(0), u), (s.axis(1), v)],
                )
            };
            let nx = w * (3.0 * s.a.y * w + 2.0 * s.b.y) + s.c.y;
            let nz = -(w * (3.0 * s.a.x * w + 2.0 * s.b.x) + s.c.x);
            if !self.conic {
                n = DVec3::new(nx, 0.0, nz);
            } else if q.y.abs() > EPSILON {
                n = DVec3::new(nx, -(q.x * nx + q.z * nz) / q.y, nz);
            }
        }
        self.transform.normal(n).normalize()
    }

    /// The bounding rectangle between the heights under the transform (POV-Ray
    /// `Prism::Compute_BBox`).
    fn bounds(&self) -> Option<Bounds> {
        let lo = DVec3::new(self.x1, self.height1, self.y1);
        let size = DVec3::new(
            self.x2 - self.x1,
            self.height2 - self.height1,
            self.y2 - self.y1,
        );
        Some(self.transform.bounds(lo, lo + size))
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

    fn square(kind: SplineKind, conic: bool, open: bool) -> Prism {
        let pts: Vec<DVec2> = match kind {
            SplineKind::Linear => [
                (-1.0, -1.0),
                (1.0, -1.0),
                (1.0, 1.0),
                (-1.0, 1.0),
                (-1.0, -1.0),
            ]
            .iter()
            .map(|&(x, z)| DVec2::new(x, z))
            .collect(),
            _ => unreachable!(),
        };
        Prism::new(&SweptNode {
            spline: kind,
            conic,
            heights: if conic { [0.5, 1.0] } else { [0.0, 1.0] },
            points: pts,
            open,
            ..SweptNode::default()
        })
        .unwrap()
    }

    #[test]
    fn a_linear_square_prism_is_a_box() {
        let p = square(SplineKind::Linear, false, false);
        let across = Ray::new(DVec3::new(-3.0, 0.5, 0.2), DVec3::X);
        let mut h = Vec::new();
        p.intersections(&across, &mut |t, s| h.push((t, s)));
        let mut ts: Vec<f64> = h.iter().map(|x| x.0).collect();
        ts.sort_by(f64::total_cmp);
        assert_eq!(ts, vec![2.0, 4.0]);
        let (t, s) = *h.iter().find(|x| x.0 == 2.0).unwrap();
        let n = p.normal(across.at(t), s);
        assert!((n.x.abs() - 1.0).abs() < 1e-12, "{n}");
        let down = Ray::new(DVec3::new(0.2, 3.0, 0.3), DVec3::NEG_Y);
        let mut h = Vec::new();
        p.intersections(&down, &mut |t, s| h.push((t, s >> 30)));
        assert_eq!(h, vec![(2.0, CAP_HIT), (3.0, BASE_HIT)]);
        assert!(p.inside(DVec3::new(0.0, 0.5, 0.0)));
        assert!(!p.inside(DVec3::new(0.0, 1.0, 0.0)));
        assert!(!p.inside(DVec3::new(1.5, 0.5, 0.0)));
        let open = square(SplineKind::Linear, false, true);
        let mut n = 0;
        open.intersections(&down, &mut |_, _| n += 1);
        assert_eq!(n, 0);
    }

    #[test]
    fn a_conic_square_widens_upwards() {
        let p = square(SplineKind::Linear, true, false);
        // At y = 0.75 the square has half-width 0.75.
        let across = Ray::new(DVec3::new(-3.0, 0.75, 0.0), DVec3::X);
        let mut ts = Vec::new();
        p.intersections(&across, &mut |t, _| ts.push(t));
        ts.sort_by(f64::total_cmp);
        assert_eq!(ts.len(), 2, "{ts:?}");
        assert!(
            (ts[0] - 2.25).abs() < 1e-12 && (ts[1] - 3.75).abs() < 1e-12,
            "{ts:?}"
        );
        assert!(p.inside(DVec3::new(0.7, 0.75, 0.0)));
        assert!(!p.inside(DVec3::new(0.8, 0.75, 0.0)));
    }

    #[test]
    fn too_few_points_is_an_error() {
        let node = SweptNode {
            spline: SplineKind::Quadratic,
            heights: [0.0, 1.0],
            points: [(0.0, 0.0), (1.0, 0.0), (1.0, 1.0), (0.0, 1.0), (5.0, 5.0)]
                .iter()
                .map(|&(x, z)| DVec2::new(x, z))
                .collect(),
            ..SweptNode::default()
        };
        assert!(Prism::new(&node).is_err());
    }
}
