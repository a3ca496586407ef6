//! `parametric { function { x(u,v) } function { y(u,v) } function { z(u,v) } <u1,v1>, <u2,v2>
//! … }` (POV-Ray `fpmetric.cpp`): the surface swept by the three functions over a
//! rectangle of `(u, v)`, inside a container box or sphere. A ray is intersected by
//! halving the rectangle, the longer side first, while the bounds of the functions over a
//! part (from its corners and `max_gradient`) still meet the ray, down to `accuracy`; the
//! nearest part's low corner is the hit. The shape has no inside.

use std::sync::Arc;

use glam::{DVec2, DVec3};

use super::isosurface::Container;
use super::{Bounds, Geometry};
use crate::scene::geometry::{EPSILON, Ray};
use crate::scene::transform::Transform;
use crate::sdl::ast::TransformOp;
use crate::vm::Function;

/// The sector number past which parts are no longer numbered (`fpmetric.cpp`'s
/// `Max_intNumber`).
const MAX_INT_NUMBER: i64 = 10_000_000;

/// Room of the search's stack of parts (POV-Ray's arrays hold 32).
const STACK: usize = 64;

/// Bounds of the three functions over a tree of parts of the rectangle, the root part
/// numbered 1 and part `n` halved into `2n` (the lower half) and `2n + 1`
/// (`PRECOMP_PAR_DATA`): `precompute depth, x, y, z`.
#[derive(Debug, Clone, PartialEq)]
pub struct Precomputed {
    /// Which functions are precomputed (x, y, z).
    pub which: [bool; 3],
    /// Number of levels (1 to 20).
    pub depth: u32,
    /// Lower bounds per function, indexed by part number.
    low: [Vec<f64>; 3],
    /// Upper bounds, likewise.
    hi: [Vec<f64>; 3],
}

/// A parametric surface.
#[derive(Debug, Clone, PartialEq)]
pub struct Parametric {
    /// The x, y and z functions of `(u, v)`.
    pub functions: [Arc<Function>; 3],
    /// Lower corner of the parameter rectangle.
    pub uv_min: DVec2,
    /// Upper corner of the parameter rectangle.
    pub uv_max: DVec2,
    /// The container.
    pub container: Container,
    /// `accuracy` (0.001 unless given).
    pub accuracy: f64,
    /// `max_gradient` (1 unless given).
    pub max_gradient: f64,
    /// `precompute`, if given.
    pub precomputed: Option<Precomputed>,
    /// Own space → world (POV-Ray always keeps one).
    pub transform: Transform,
}

/// POV-Ray `Parametric::Interval`: the bounds of a function along an edge of length `dx`
/// whose end values are `a` and `b`, widened by what `max_gradient` allows.
fn interval(dx: f64, a: f64, b: f64, max_gradient: f64) -> (f64, f64) {
    let dy = (a - b).abs();
    let mut ofs = max_gradient * (dx - dy / max_gradient) / 2.0;
    if ofs < 0.0 {
        ofs = 0.0;
    }
    let max = if a < b { b } else { a };
    let min = if b < a { b } else { a };
    (min - ofs, max + ofs)
}

impl Parametric {
    /// Function `j` at `(u, v)` (the first two parameters; a third is 0).
    #[inline]
    fn eval(&self, j: usize, u: f64, v: f64) -> f64 {
        self.functions[j].eval(&[u, v, 0.0]).unwrap_or(0.0)
    }

    /// Bounds of function `j` over the part `low`–`hi`, each corner value lowered by
    /// `accuracy` as POV-Ray passes it for the threshold (POV-Ray
    /// `Parametric::Evaluate_Function_Interval_UV`).
    fn bounds_over(&self, j: usize, low: DVec2, hi: DVec2) -> (f64, f64) {
        let th = self.accuracy;
        let f00 = self.eval(j, low.x, low.y) - th;
        let f01 = self.eval(j, low.x, hi.y) - th;
        let f10 = self.eval(j, hi.x, low.y) - th;
        let f11 = self.eval(j, hi.x, hi.y) - th;
        let g = self.max_gradient;
        let (f0_min, f0_max) = interval(hi.y - low.y, f00, f01, g);
        let (f1_min, f1_max) = interval(hi.y - low.y, f10, f11, g);
        let (_, max) = interval(hi.x - low.x, f0_max, f1_max, g);
        let (min, _) = interval(hi.x - low.x, f0_min, f1_min, g);
        (min, max)
    }

    /// Fills in the bounds of the precomputed functions (POV-Ray
    /// `Parametric::Precompute_Parametric_Values`); `which` are the x, y, z flags and
    /// `depth` is 1 to 20 (the parser checks it).
    pub fn precompute(&mut self, which: [bool; 3], depth: u32) {
        let n = 1usize << depth;
        let mk = |on: bool| if on { vec![0.0; n] } else { Vec::new() };
        let mut p = Precomputed {
            which,
            depth,
            low: [mk(which[0]), mk(which[1]), mk(which[2])],
            hi: [mk(which[0]), mk(which[1]), mk(which[2])],
        };
        let last = 1usize << (depth - 1);
        self.precompute_part(&mut p, last, 1, self.uv_min, self.uv_max);
        self.precomputed = Some(p);
    }

    /// One part of the precomputation tree: a leaf's bounds from its corners, an inner
    /// part's as the union of its halves' (POV-Ray `Parametric::Precomp_Par_Int`).
    fn precompute_part(&self, p: &mut Precomputed, last: usize, n: usize, lo: DVec2, hi: DVec2) {
        if n >= last {
            for j in 0..3 {
                if p.which[j] {
                    let (a, b) = self.bounds_over(j, lo, hi);
                    p.low[j][n] = a;
                    p.hi[j][n] = b;
                }
            }
            return;
        }
        if hi.x - lo.x < hi.y - lo.y {
            let mid = (lo.y + hi.y) / 2.0;
            self.precompute_part(p, last, 2 * n, lo, DVec2::new(hi.x, mid));
            self.precompute_part(p, last, 2 * n + 1, DVec2::new(lo.x, mid), hi);
        } else {
            let mid = (lo.x + hi.x) / 2.0;
            self.precompute_part(p, last, 2 * n, lo, DVec2::new(mid, hi.y));
            self.precompute_part(p, last, 2 * n + 1, DVec2::new(mid, lo.y), hi);
        }
        for j in 0..3 {
            if p.which[j] {
                let (a, b) = (2 * n, 2 * n + 1);
                p.hi[j][n] = if p.hi[j][a] > p.hi[j][b] {
                    p.hi[j][a]
                } else {
                    p.hi[j][b]
                };
                p.low[j][n] = if p.low[j][a] < p.low[j][b] {
                    p.low[j][a]
                } else {
                    p.low[j][b]
                };
            }
        }
    }

    /// The `(u, v)` of a hit from its part number: the parts the search halved down to,
    /// one bit a level below a leading 1, replayed from the whole rectangle; the low
    /// corner of the last one.
    fn uv_of(&self, sub: u32) -> DVec2 {
        let (mut lo, mut hi) = (self.uv_min, self.uv_max);
        let levels = 31 - sub.leading_zeros();
        for k in (0..levels).rev() {
            let upper = (sub >> k) & 1 == 1;
            let split_v = hi.y - lo.y > hi.x - lo.x;
            if split_v {
                let mid = (hi.y + lo.y) / 2.0;
                if upper {
                    lo.y = mid;
                } else {
                    hi.y = mid;
                }
            } else {
                let mid = (hi.x + lo.x) / 2.0;
                if upper {
                    lo.x = mid;
                } else {
                    hi.x = mid;
                }
            }
        }
        lo
    }

    /// Bounds of function `j` over a part: precomputed for a part number the tree holds
    /// (for z only past the root, as POV-Ray tests it), else from its corners.
    #[inline]
    fn part_bounds(&self, j: usize, sector: i64, lo: DVec2, hi: DVec2) -> (f64, f64) {
        if let Some(p) = &self.precomputed
            && p.which[j]
            && sector < (1i64 << p.depth)
            && (j < 2 || sector > 0)
        {
            return (p.low[j][sector as usize], p.hi[j][sector as usize]);
        }
        self.bounds_over(j, lo, hi)
    }
}

/// One part waiting on the search's stack.
#[derive(Clone, Copy)]
struct Part {
    lo: DVec2,
    hi: DVec2,
    sector: i64,
    /// The halvings that led to it (1 for an upper half), below a leading 1.
    path: u64,
}

impl Geometry for Parametric {
    /// POV-Ray `Parametric::All_Intersections`: the container's entry (moved `4·accuracy`
    /// in) and exit bound the search; a part is dropped when the ray's slab of distances
    /// for some function's bounds misses that span, the other functions' slabs, or starts
    /// beyond the best hit so far; a part narrower than `accuracy` (in parameter or in
    /// distance) gives its slab start as a hit; the others are halved, the lower half
    /// searched first. The nearest such start before the exit is the one hit.
    fn intersections(&self, ray: &Ray, hit: &mut dyn FnMut(f64, u32)) {
        let tr = &self.transform;
        let found = match self.container {
            Container::Sphere { center, radius } => {
                let o = tr.inverse_point(ray.origin);
                let d = tr.inverse_vector(ray.direction);
                let len = d.length();
                let d = d * (1.0 / len);
                super::sphere::sphere_roots(center, radius, o, d).map(|[a, b]| (a / len, b / len))
            }
            Container::Box { min, max } => {
                let (p, d) = super::local_ray(tr, ray);
                super::boxes::slab_intersect(min, max, p, d).map(|(a, _, b, _)| (a, b))
            }
        };
        let Some((mut depth1, depth2)) = found else {
            return;
        };
        let (p, d) = super::local_ray(tr, ray);
        if depth1 == depth2 {
            depth1 = 0.0;
        }
        depth1 += 4.0 * self.accuracy;
        if depth1 > depth2 {
            return;
        }
        let (pa, da) = (p.to_array(), d.to_array());
        let mut result = f64::INFINITY;
        let mut result_path = 0u64;
        let mut stack = [Part {
            lo: self.uv_min,
            hi: self.uv_max,
            sector: 1,
            path: 1,
        }; STACK];
        let mut i: isize = 0;
        'parts: while i >= 0 {
            let part = stack[i as usize];
            let (lo, hi) = (part.lo, part.hi);
            let mut len = hi.x - lo.x;
            let mut split_v = false;
            let temp = hi.y - lo.y;
            if temp > len {
                len = temp;
                split_v = true;
            }
            let mut t_len = 0.0;
            let mut pot = 0.0;
            // The slabs of the functions done so far: (min, max), or None along a ray
            // parallel to that axis.
            let mut slabs: [Option<(f64, f64)>; 3] = [None; 3];
            for j in 0..3 {
                let (low, high) = self.part_bounds(j, part.sector, lo, hi);
                if (da[j] - 0.0).abs() < EPSILON {
                    if high < pa[j] || low > pa[j] {
                        i -= 1;
                        continue 'parts;
                    }
                } else {
                    let mut t_min = (high - pa[j]) / da[j];
                    let mut t_max = (low - pa[j]) / da[j];
                    if t_min > t_max {
                        std::mem::swap(&mut t_min, &mut t_max);
                    }
                    if t_min > depth2 || t_max < depth1 {
                        i -= 1;
                        continue 'parts;
                    }
                    pot = t_min;
                    if pot > result {
                        i -= 1;
                        continue 'parts;
                    }
                    for (a, b) in slabs[..j].iter().flatten() {
                        if t_min > *b || t_max < *a {
                            i -= 1;
                            continue 'parts;
                        }
                    }
                    if t_max - t_min > t_len {
                        t_len = t_max - t_min;
                    }
                    slabs[j] = Some((t_min, t_max));
                }
            }
            if len > t_len {
                len = t_len;
            }
            if len < self.accuracy || i as usize + 1 >= STACK {
                if result > pot && pot > depth1 {
                    result = pot;
                    result_path = part.path;
                }
                i -= 1;
            } else {
                let mut sector = part.sector * 2;
                if sector >= MAX_INT_NUMBER {
                    sector = MAX_INT_NUMBER;
                }
                // Past 31 levels the path stops growing: the hit keeps the low corner
                // of its ancestor at that level.
                let full = part.path >> 31 != 0;
                let path = if full { part.path } else { part.path << 1 };
                let upper = i as usize;
                let lower = upper + 1;
                stack[lower] = Part {
                    lo,
                    hi,
                    sector,
                    path,
                };
                stack[upper].sector = sector + 1;
                stack[upper].path = if full { path } else { path | 1 };
                if split_v {
                    let mid = (hi.y + lo.y) / 2.0;
                    stack[lower].hi.y = mid;
                    stack[upper].lo.y = mid;
                } else {
                    let mid = (hi.x + lo.x) / 2.0;
                    stack[lower].hi.x = mid;
                    stack[upper].lo.x = mid;
                }
                i += 1;
            }
        }
        if result < depth2 {
            hit(result, result_path as u32);
        }
    }

    /// Never inside (POV-Ray `Parametric::Inside`).
    fn inside(&self, _: DVec3) -> bool {
        false
    }

    /// The cross product of the forward differences of step `accuracy` along `u` and `v`
    /// at the hit's `(u, v)`, carried to world space (POV-Ray `Parametric::Normal`).
    fn normal(&self, _: DVec3, sub: u32) -> DVec3 {
        let uv = self.uv_of(sub);
        let f =
            |u: f64, v: f64| DVec3::new(self.eval(0, u, v), self.eval(1, u, v), self.eval(2, u, v));
        let base = f(uv.x, uv.y);
        let ru = -base + f(uv.x + self.accuracy, uv.y);
        let rv = -base + f(uv.x, uv.y + self.accuracy);
        self.transform.normal(ru.cross(rv)).normalize()
    }

    /// The container's box, transformed (POV-Ray `Parametric::Compute_BBox`).
    fn bounds(&self) -> Option<Bounds> {
        let (min, max) = self.container.corners();
        Some(self.transform.bounds(min, max))
    }

    /// Every transform is composed into the matrix (POV-Ray `Parametric::Transform`).
    fn transform(&mut self, t: &Transform, _: &TransformOp) {
        self.transform = self.transform.then(t);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::vm::{Body, Op};

    fn f(code: Vec<Op>) -> Arc<Function> {
        Arc::new(Function {
            params: vec!["x".into(), "y".into(), "z".into()],
            body: Body::Code(code),
            calls: Vec::new(),
            max_stack: 1,
        })
    }

    /// The square `y = 0.2`, `-1 ≤ x, z ≤ 1`, as `(u, 0.2, v)`.
    fn square() -> Parametric {
        Parametric {
            functions: [
                f(vec![Op::Param(0)]),
                f(vec![Op::Const(0.2)]),
                f(vec![Op::Param(1)]),
            ],
            uv_min: DVec2::splat(-1.0),
            uv_max: DVec2::splat(1.0),
            container: Container::Box {
                min: DVec3::splat(-1.0),
                max: DVec3::splat(1.0),
            },
            accuracy: 0.001,
            max_gradient: 1.0,
            precomputed: None,
            transform: Transform::IDENTITY,
        }
    }

    fn hits(s: &Parametric, r: &Ray) -> Vec<(f64, u32)> {
        let mut v = Vec::new();
        s.intersections(r, &mut |t, sub| v.push((t, sub)));
        v
    }

    #[test]
    fn finds_a_square_from_above_with_its_normal() {
        for precompute in [false, true] {
            let mut s = square();
            if precompute {
                s.precompute([true, true, true], 6);
            }
            let r = Ray::new(DVec3::new(0.3, 5.0, -0.4), DVec3::NEG_Y);
            let h = hits(&s, &r);
            assert_eq!(h.len(), 1, "{h:?}");
            // The bounds are lowered by `accuracy`, as POV-Ray's are.
            assert!((h[0].0 - 4.8).abs() < 0.01, "{h:?}");
            let uv = s.uv_of(h[0].1);
            assert!((uv - DVec2::new(0.3, -0.4)).length() < 0.01, "{uv}");
            let n = s.normal(r.at(h[0].0), h[0].1);
            assert!((n.abs() - DVec3::Y).length() < 1e-9, "{n}");
            // Beside the square: no hit.
            let r = Ray::new(DVec3::new(1.5, 5.0, 0.0), DVec3::NEG_Y);
            assert!(hits(&s, &r).is_empty());
        }
    }
}
