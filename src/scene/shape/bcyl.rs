//! Bounding cylinders of the segments of a `lathe` or `sor` (POV-Ray `bcyl.cpp`): each
//! segment lies in a thick cylinder (a ring between two radii and two heights about the
//! y axis); a ray is tested against every distinct radius and height once, and the
//! segments it passes are visited nearest first.

use std::cell::RefCell;

use glam::DVec3;

use crate::scene::geometry::EPSILON;

/// One segment's ring: indices of its inner and outer squared radius and of its lower and
/// upper height (POV-Ray `BCYL_ENTRY`).
#[derive(Debug, Clone, Copy, PartialEq)]
struct Entry {
    r1: usize,
    r2: usize,
    h1: usize,
    h2: usize,
}

/// The bounding cylinders of a swept shape (POV-Ray `BCYL`).
#[derive(Debug, Clone, PartialEq)]
pub struct BCyl {
    /// The distinct squared radii.
    radius: Vec<f64>,
    /// The distinct heights.
    height: Vec<f64>,
    /// One ring per segment.
    entry: Vec<Entry>,
}

/// A segment the ray passes: where it enters the segment's ring (0 when it starts
/// inside) and the segment index (POV-Ray `BCYL_INT` as the interval list holds it).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Interval {
    /// Entry distance (in the shape's normalised-direction space).
    pub d: f64,
    /// Segment index.
    pub n: usize,
}

/// The ray's crossings with one radius or height (POV-Ray `BCYL_INT` as the element lists
/// hold it): the distances and, for a cylinder, the heights there; for a plane, the
/// squared distance from the axis there.
#[derive(Debug, Clone, Copy, Default)]
struct Crossing {
    n: u8,
    d: [f64; 2],
    w: [f64; 2],
}

/// Per-thread working lists, so that intersecting does not allocate once warmed up.
#[derive(Default)]
struct Scratch {
    rint: Vec<Crossing>,
    hint: Vec<Crossing>,
    intervals: Vec<Interval>,
}

thread_local! {
    static SCRATCH: RefCell<Scratch> = RefCell::new(Scratch::default());
}

/// `std::min` of C++: `b` if `b < a`, else `a`.
#[inline]
pub(super) fn cmin(a: f64, b: f64) -> f64 {
    if b < a { b } else { a }
}

/// `std::max` of C++: `b` if `a < b`, else `a`.
#[inline]
pub(super) fn cmax(a: f64, b: f64) -> f64 {
    if a < b { b } else { a }
}

impl BCyl {
    /// The rings of segments with radii `r1..r2` and heights `h1..h2` (POV-Ray
    /// `Create_BCyl`: equal values share one entry, radii are stored squared).
    pub fn new(r1: &[f64], r2: &[f64], h1: &[f64], h2: &[f64]) -> BCyl {
        let mut radius: Vec<f64> = Vec::new();
        let mut height: Vec<f64> = Vec::new();
        let index = |list: &mut Vec<f64>, v: f64| match list.iter().position(|&x| v == x) {
            Some(j) => j,
            None => {
                list.push(v);
                list.len() - 1
            }
        };
        let mut entry = Vec::with_capacity(r1.len());
        for i in 0..r1.len() {
            let r1 = index(&mut radius, r1[i]);
            let r2 = index(&mut radius, r2[i]);
            let h1 = index(&mut height, h1[i]);
            let h2 = index(&mut height, h2[i]);
            entry.push(Entry { r1, r2, h1, h2 });
        }
        for r in &mut radius {
            *r *= *r;
        }
        BCyl {
            radius,
            height,
            entry,
        }
    }

    /// Lower and upper height of segment `i`'s ring.
    #[inline]
    pub fn heights(&self, i: usize) -> (f64, f64) {
        let e = &self.entry[i];
        (self.height[e.h1], self.height[e.h2])
    }

    /// Calls `f` with the segments whose rings the ray `p + t·d` passes, sorted by entry
    /// distance, a later one placed before earlier ones at the same distance (POV-Ray
    /// `Intersect_BCyl`).
    pub fn with_intervals<R>(&self, p: DVec3, d: DVec3, f: impl FnOnce(&[Interval]) -> R) -> R {
        SCRATCH.with(|cell| match cell.try_borrow_mut() {
            Ok(mut s) => {
                let s = &mut *s;
                self.intervals(p, d, s);
                f(&s.intervals)
            }
            Err(_) => {
                let mut s = Scratch::default();
                self.intervals(p, d, &mut s);
                f(&s.intervals)
            }
        })
    }

    /// Fills `s.intervals` (POV-Ray `Intersect_BCyl`).
    fn intervals(&self, p: DVec3, d: DVec3, s: &mut Scratch) {
        self.crossings(p, d, s);
        s.intervals.clear();
        let mut dist = [0.0; 8];
        for i in 0..self.entry.len() {
            let n = self.thick_cylinder(&s.rint, &s.hint, &self.entry[i], &mut dist);
            let start = match n {
                0 => None,
                2 => {
                    if dist[0] > EPSILON {
                        Some(dist[0])
                    } else if dist[1] > EPSILON {
                        Some(0.0)
                    } else {
                        None
                    }
                }
                4 => {
                    if dist[0] > EPSILON {
                        Some(dist[0])
                    } else if dist[1] > EPSILON {
                        Some(0.0)
                    } else if dist[2] > EPSILON {
                        Some(dist[2])
                    } else if dist[3] > EPSILON {
                        Some(0.0)
                    } else {
                        None
                    }
                }
                // An odd count: taken as starting inside at the first crossing.
                _ => Some(dist[0]),
            };
            if let Some(d0) = start {
                // Before the first interval that does not start strictly nearer.
                let k = s
                    .intervals
                    .iter()
                    .position(|iv| d0.partial_cmp(&iv.d) != Some(std::cmp::Ordering::Greater))
                    .unwrap_or(s.intervals.len());
                s.intervals.insert(k, Interval { d: d0, n: i });
            }
        }
    }

    /// The ray against every distinct height plane and radius cylinder (POV-Ray
    /// `intersect_bound_elements`).
    fn crossings(&self, p: DVec3, d: DVec3, s: &mut Scratch) {
        let a = d.x * d.x + d.z * d.z;
        let b = p.x * d.x + p.z * d.z;
        let bb = b * b;
        let b2 = 2.0 * b;
        let c = p.x * p.x + p.z * p.z;
        s.hint.clear();
        if d.y < -EPSILON || d.y > EPSILON {
            for &h in &self.height {
                let k = (h - p.y) / d.y;
                s.hint.push(Crossing {
                    n: 1,
                    d: [k, 0.0],
                    w: [k * (a * k + b2) + c, 0.0],
                });
            }
        } else {
            s.hint
                .extend(std::iter::repeat_n(Crossing::default(), self.height.len()));
        }
        s.rint.clear();
        for &r in &self.radius {
            let mut x = Crossing::default();
            if r > EPSILON {
                let disc = bb - a * (c - r);
                if disc > 0.0 {
                    let disc = disc.sqrt();
                    let k0 = (-b + disc) / a;
                    let k1 = (-b - disc) / a;
                    x = Crossing {
                        n: 2,
                        d: [k0, k1],
                        w: [p.y + k0 * d.y, p.y + k1 * d.y],
                    };
                }
            }
            s.rint.push(x);
        }
    }

    /// The sorted crossings of the ray with one segment's ring: its cap and base inside the
    /// ring, its inner and outer cylinder between the heights (POV-Ray
    /// `intersect_thick_cylinder`).
    fn thick_cylinder(
        &self,
        rint: &[Crossing],
        hint: &[Crossing],
        e: &Entry,
        dist: &mut [f64; 8],
    ) -> usize {
        let mut n = 0;
        let (rlo, rhi) = (self.radius[e.r1], self.radius[e.r2]);
        let (hlo, hhi) = (self.height[e.h1], self.height[e.h2]);
        for h in [e.h2, e.h1] {
            if hint[h].n != 0 {
                let r = hint[h].w[0];
                if r >= rlo && r <= rhi {
                    dist[n] = hint[h].d[0];
                    n += 1;
                }
            }
        }
        for r in [e.r1, e.r2] {
            if rint[r].n != 0 {
                for j in 0..2 {
                    let h = rint[r].w[j];
                    if h >= hlo && h <= hhi {
                        dist[n] = rint[r].d[j];
                        n += 1;
                    }
                }
            }
        }
        // Bubble sort, as there.
        for i in 0..n {
            for j in 0..n - i - 1 {
                if dist[j] > dist[j + 1] {
                    dist.swap(j, j + 1);
                }
            }
        }
        n
    }
}

/// Packs the part of a spline-shape hit into a `sub`: `kind` (two bits), the segment
/// and the spline parameter `w ∈ [0, 1]` quantised to the bits left; the normal refines
/// `w` again from the hit point ([`refine`]).
#[inline]
pub(super) fn pack(kind: u32, segment: usize, w: f64, seg_bits: u32) -> u32 {
    let w_bits = 30 - seg_bits;
    let scale = ((1u32 << w_bits) - 1) as f64;
    let q = (w.clamp(0.0, 1.0) * scale).round() as u32;
    (kind << 30) | ((segment as u32) << w_bits) | q
}

/// The kind, segment and approximate parameter packed by [`pack`].
#[inline]
pub(super) fn unpack(sub: u32, seg_bits: u32) -> (u32, usize, f64) {
    let w_bits = 30 - seg_bits;
    let mask = (1u32 << w_bits) - 1;
    let kind = sub >> 30;
    let segment = ((sub & 0x3fff_ffff) >> w_bits) as usize;
    (kind, segment, (sub & mask) as f64 / mask as f64)
}

/// Bits needed for segment indices `0..count` (at least one, at most 16).
pub(super) fn segment_bits(count: usize) -> u32 {
    (usize::BITS - count.saturating_sub(1).leading_zeros()).clamp(1, 16)
}

/// Newton steps from `w0` on the cubic `a·w³ + b·w² + c·w + d = target` (coefficients per
/// axis of a spline segment, `f` choosing the better-conditioned of two equations), giving
/// back the spline parameter of a hit to full precision from its quantised value; `w0` is
/// kept when the steps do not settle near it.
pub(super) fn refine(w0: f64, quantum: f64, eqs: [([f64; 4], f64); 2]) -> f64 {
    let slope = |c: &[f64; 4], w: f64| w * (3.0 * c[0] * w + 2.0 * c[1]) + c[2];
    let (c, target) = if slope(&eqs[0].0, w0).abs() >= slope(&eqs[1].0, w0).abs() {
        eqs[0]
    } else {
        eqs[1]
    };
    let mut w = w0;
    for _ in 0..6 {
        let f = w * (w * (w * c[0] + c[1]) + c[2]) + c[3] - target;
        let s = slope(&c, w);
        if s == 0.0 {
            break;
        }
        let step = f / s;
        w -= step;
        if step.abs() <= 1e-17 {
            break;
        }
    }
    if w.is_finite() && (w - w0).abs() <= 4.0 * quantum {
        w
    } else {
        w0
    }
}

/// The spacing of parameters packed with `seg_bits` segment bits.
pub(super) fn quantum(seg_bits: u32) -> f64 {
    1.0 / ((1u32 << (30 - seg_bits)) - 1) as f64
}

/// The box around a surface of revolution's overall cylinder of `radius` from height
/// `h1` to `h2`, as its lower corner and the corner its lengths reach (POV-Ray's
/// `Sor::Compute_BBox` and `Lathe::Compute_BBox`, before the transform).
pub fn cylinder_box(radius: f64, h1: f64, h2: f64) -> (DVec3, DVec3) {
    let lo = DVec3::new(-radius, h1, -radius);
    let size = DVec3::new(2.0 * radius, h2 - h1, 2.0 * radius);
    (lo, lo + size)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn packing_round_trips() {
        let bits = segment_bits(5);
        assert_eq!(bits, 3);
        let sub = pack(3, 4, 0.3, bits);
        let (k, s, w) = unpack(sub, bits);
        assert_eq!((k, s), (3, 4));
        assert!((w - 0.3).abs() <= quantum(bits));
        // w³ = 0.027 at w = 0.3.
        let r = refine(
            w,
            quantum(bits),
            [([1.0, 0.0, 0.0, 0.0], 0.027), ([0.0; 4], 0.0)],
        );
        assert!((r - 0.3).abs() < 1e-15, "{r}");
    }

    #[test]
    fn rings_are_visited_nearest_first() {
        // Two stacked rings, radius 1..2, heights 0..1 and 1..2.
        let b = BCyl::new(&[1.0, 1.0], &[2.0, 2.0], &[0.0, 1.0], &[1.0, 2.0]);
        assert_eq!(b.radius, vec![1.0, 4.0]);
        assert_eq!(b.height, vec![0.0, 1.0, 2.0]);
        let dir = DVec3::new(0.0, -1.0, 0.0);
        let order = b.with_intervals(DVec3::new(1.5, 5.0, 0.0), dir, |iv| {
            iv.iter().map(|i| i.n).collect::<Vec<_>>()
        });
        assert_eq!(order, vec![1, 0]);
        // Through the hole: no ring.
        let none = b.with_intervals(DVec3::new(0.0, 5.0, 0.0), dir, |iv| iv.len());
        assert_eq!(none, 0);
    }
}
