//! Direction grids: the scene's bounded objects listed by the directions in which they
//! are seen from one fixed point, as POV-Ray 3.5's vista buffer (for the eye) and light
//! buffers (for point lights) did before 3.7 dropped them.
//!
//! The directions from the point are cut into the cells of a cube around it: six faces,
//! each a square of `res × res` cells over the face's two ratios (a direction `d` whose
//! largest component is along axis `a` falls on face `±a`, at `d_b / |d_a|` and
//! `d_c / |d_a|`). Each cell lists the objects whose boxes its directions may reach,
//! nearest box first. A ray through the point tests only the objects of its cell, and
//! stops at the first whose box lies beyond its best hit (or beyond the point it comes
//! from, for a shadow ray), instead of walking the tree.
//!
//! The answers are the ones a walk of the tree gives: each object is tested with the same
//! single-precision box test as the tree's leaves before its exact test, and the cells
//! are conservative: a box's range of ratios is widened by [`SLACK`], far more than the
//! rounding of a ray's direction, before it is cut into cells.

use glam::DVec3;
use obvhs::aabb::Aabb;

/// Widening of each box's ratio ranges: covers the rounding of the ratios and of the
/// rays' directions (see [`DirectionGrid::reach`]). A cell is 2/`res` wide, so the lists
/// hardly grow.
const SLACK: f64 = 1e-7;
/// Machine epsilon of f64, the relative rounding of a ray's direction.
const ROUNDING: f64 = f64::EPSILON;
/// Fewest cells per face side. A grid has about four cells a side for each square root
/// of the object count, within [`MIN_RES`] and [`MAX_RES`].
const MIN_RES: usize = 8;
/// Most cells per face side (a grid then takes 6 · 64² · 5 bytes besides its entries).
const MAX_RES: usize = 64;
/// Objects a cell lists at most: past that, a ray would test more boxes in the list than
/// a walk of the tree does, and the cell's rays walk the tree.
const CROWDED: usize = 64;
/// Entries a grid may hold (8 bytes each); a finer grid that would hold more is made
/// coarser, and a grid that would hold more even at [`MIN_RES`] is not built.
const MAX_ENTRIES: usize = 1 << 21;

/// One object of a cell: the distance from the grid's point to its box, and its leaf
/// (index into the tree's `primitive_indices`): 8 bytes.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Entry {
    /// The distance, rounded down to single precision.
    pub near: f32,
    /// The object's leaf in the tree.
    pub leaf: u32,
}

/// The objects seen from one point, per direction cell (see the module's notes).
pub(crate) struct DirectionGrid {
    /// The point every ray of the grid goes through.
    pub origin: DVec3,
    /// Cells per face side.
    res: usize,
    /// Half the cells per side, and the last cell's number, as the look-up scales by them.
    half: f64,
    top: f64,
    /// Where each cell's entries start in `entries`, and the end (6 · res² + 1 values).
    starts: Vec<u32>,
    /// Every cell's objects, cell after cell, each cell's nearest first.
    entries: Vec<Entry>,
    /// Per cell: whether more than [`CROWDED`] objects share it.
    crowded: Vec<bool>,
    /// Leaves whose boxes hold the point or come within rounding of it: every ray tests
    /// them first.
    pub around: Vec<u32>,
    /// The longest shadow ray (from a surface point to the point) whose direction is
    /// accurate enough for the cells: past it, the rounding of the ray's direction could
    /// reach beyond [`SLACK`] at the nearest box.
    pub reach: f64,
}

/// The face of direction `d` (axis · 2, plus one for the negative side) and its two
/// ratios, or `None` for a zero or not-a-number direction.
#[inline(always)]
fn face_of(d: DVec3) -> Option<(usize, f64, f64)> {
    let a = d.abs();
    let (axis, major) = if a.x >= a.y && a.x >= a.z {
        (0, a.x)
    } else if a.y >= a.z {
        (1, a.y)
    } else {
        (2, a.z)
    };
    if !(major > 0.0 && major.is_finite()) || d.is_nan() {
        return None;
    }
    let (b, c) = other_axes(axis);
    let side = usize::from(d[axis] < 0.0);
    Some((axis * 2 + side, d[b] / major, d[c] / major))
}

/// The two axes of a face of axis `axis`, in order.
#[inline(always)]
fn other_axes(axis: usize) -> (usize, usize) {
    match axis {
        0 => (1, 2),
        1 => (0, 2),
        _ => (0, 1),
    }
}

impl DirectionGrid {
    /// The grid of the leaf boxes `boxes` (indexed by leaf) seen from `origin`; `None`
    /// when it would hold more than [`MAX_ENTRIES`] entries even at its coarsest.
    pub fn build(origin: DVec3, boxes: &[Aabb]) -> Option<DirectionGrid> {
        let wanted = (4.0 * (boxes.len() as f64).sqrt()).ceil() as usize;
        let mut res = wanted.clamp(MIN_RES, MAX_RES);
        loop {
            if let Some(grid) = Self::build_at(origin, boxes, res) {
                return Some(grid);
            }
            if res == MIN_RES {
                return None;
            }
            res = (res / 2).max(MIN_RES);
        }
    }

    /// The grid at `res` cells a side, or `None` past [`MAX_ENTRIES`].
    fn build_at(origin: DVec3, boxes: &[Aabb], res: usize) -> Option<DirectionGrid> {
        // Boxes nearer the point than this are tested by every ray: their ratios are
        // not accurate enough.
        let close = 1e-6 * (1.0 + origin.abs().max_element());
        let mut around = Vec::new();
        let mut pairs: Vec<(u32, Entry)> = Vec::new();
        let mut nearest = f64::INFINITY;
        let half = res as f64 * 0.5;
        let cell = |r: f64| ((r + 1.0) * half).floor().clamp(0.0, (res - 1) as f64) as usize;
        for (leaf, b) in boxes.iter().enumerate() {
            let lo = b.min.as_dvec3() - origin;
            let hi = b.max.as_dvec3() - origin;
            let near = (lo.max(DVec3::ZERO) + (-hi).max(DVec3::ZERO)).length();
            if near <= close || !near.is_finite() {
                around.push(leaf as u32);
                continue;
            }
            nearest = nearest.min(near);
            let down = near as f32;
            let entry = Entry {
                near: if f64::from(down) > near {
                    down.next_down()
                } else {
                    down
                },
                leaf: leaf as u32,
            };
            for face in 0..6 {
                let (axis, negative) = (face / 2, face % 2 == 1);
                // The box's extent along the face's axis, measured away from the point.
                let (dmin, dmax) = if negative {
                    (-hi[axis], -lo[axis])
                } else {
                    (lo[axis], hi[axis])
                };
                if dmax <= 0.0 {
                    continue;
                }
                let dmin = dmin.max(0.0);
                let (b, c) = other_axes(axis);
                // The range of n / d over the box: its corners, as n and d vary
                // independently (`d` > 0; at `d` = 0 the ratios run off to ±∞, and
                // `min`/`max` drop the 0/0).
                let ratios = |k: usize| {
                    let (nmin, nmax) = (lo[k], hi[k]);
                    let low = (nmin / dmin).min(nmin / dmax);
                    let high = (nmax / dmin).max(nmax / dmax);
                    (low - SLACK, high + SLACK)
                };
                let (ulo, uhi) = ratios(b);
                let (vlo, vhi) = ratios(c);
                if ulo > 1.0 || uhi < -1.0 || vlo > 1.0 || vhi < -1.0 {
                    continue;
                }
                let (u0, u1) = (cell(ulo.max(-1.0)), cell(uhi.min(1.0)));
                let (v0, v1) = (cell(vlo.max(-1.0)), cell(vhi.min(1.0)));
                if pairs.len() + (u1 - u0 + 1) * (v1 - v0 + 1) > MAX_ENTRIES {
                    return None;
                }
                for u in u0..=u1 {
                    for v in v0..=v1 {
                        pairs.push((((face * res + u) * res + v) as u32, entry));
                    }
                }
            }
        }
        // Per cell (counted, then placed), nearest box first (ties by leaf, so that the
        // order is fixed).
        let cells = 6 * res * res;
        let mut starts = vec![0u32; cells + 1];
        for (c, _) in &pairs {
            starts[*c as usize + 1] += 1;
        }
        // A crowded cell keeps no list: its rays walk the tree.
        let crowded: Vec<bool> = starts[1..].iter().map(|&n| n as usize > CROWDED).collect();
        pairs.retain(|(c, _)| !crowded[*c as usize]);
        for (c, &full) in crowded.iter().enumerate() {
            if full {
                starts[c + 1] = 0;
            }
        }
        for c in 0..cells {
            starts[c + 1] += starts[c];
        }
        let mut fill = starts.clone();
        let mut entries = vec![Entry { near: 0.0, leaf: 0 }; pairs.len()];
        for (c, e) in pairs {
            entries[fill[c as usize] as usize] = e;
            fill[c as usize] += 1;
        }
        for c in 0..cells {
            entries[starts[c] as usize..starts[c + 1] as usize]
                .sort_unstable_by(|a, b| a.near.total_cmp(&b.near).then(a.leaf.cmp(&b.leaf)));
        }
        // A shadow ray of length `dist` passes within about `dist · ε` of the point; at
        // the nearest box (distance `nearest`) that moves its ratios by `√3·dist·ε /
        // nearest` at most, which must stay below the slack.
        let reach = SLACK * nearest / (4.0 * ROUNDING);
        Some(DirectionGrid {
            origin,
            res,
            half: res as f64 * 0.5,
            top: (res - 1) as f64,
            starts,
            entries,
            crowded,
            around,
            reach,
        })
    }

    /// The entries of the cell of direction `d` (from the grid's point), nearest first;
    /// `None` for a zero or not-a-number direction, or a crowded cell (whose rays walk
    /// the tree).
    #[inline(always)]
    pub fn cell(&self, d: DVec3) -> Option<&[Entry]> {
        let (face, u, v) = face_of(d)?;
        let (half, top) = (self.half, self.top);
        // Whole numbers from 0 to `top` (below 2³¹): through `i32`, whose conversion
        // is one instruction, where `usize`'s is several.
        let iu = ((u + 1.0) * half).floor().clamp(0.0, top) as i32 as usize;
        let iv = ((v + 1.0) * half).floor().clamp(0.0, top) as i32 as usize;
        let c = (face * self.res + iu) * self.res + iv;
        if self.crowded[c] {
            return None;
        }
        let (s, e) = (self.starts[c] as usize, self.starts[c + 1] as usize);
        Some(&self.entries[s..e])
    }

    /// Approximate heap size in bytes.
    pub fn heap_bytes(&self) -> usize {
        self.starts.capacity() * 4
            + self.crowded.capacity()
            + self.entries.capacity() * std::mem::size_of::<Entry>()
            + self.around.capacity() * 4
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use glam::Vec3A;

    fn cube(c: DVec3, r: f64) -> Aabb {
        Aabb::new(
            Vec3A::from((c - r).as_vec3()),
            Vec3A::from((c + r).as_vec3()),
        )
    }

    /// Whether the ray from `o` along `d` meets box `b` (exact, in double precision).
    fn meets(o: DVec3, d: DVec3, b: &Aabb) -> bool {
        let (lo, hi) = (b.min.as_dvec3(), b.max.as_dvec3());
        let mut t0 = 0.0f64;
        let mut t1 = f64::INFINITY;
        for k in 0..3 {
            let inv = 1.0 / d[k];
            let (a, c) = ((lo[k] - o[k]) * inv, (hi[k] - o[k]) * inv);
            t0 = t0.max(a.min(c));
            t1 = t1.min(a.max(c));
        }
        t0 <= t1
    }

    #[test]
    fn every_box_a_ray_meets_is_in_its_cell() {
        // Boxes all round the point, some straddling the faces' planes and edges.
        let mut boxes = Vec::new();
        let mut next = crate::test_rng::uniform(7);
        for _ in 0..300 {
            let c = DVec3::new(next() - 0.5, next() - 0.5, next() - 0.5) * 20.0;
            boxes.push(cube(c, 0.1 + next() * 2.0));
        }
        let o = DVec3::new(0.3, -0.2, 0.1);
        let grid = DirectionGrid::build(o, &boxes).expect("a small grid");
        for _ in 0..20_000 {
            let d = DVec3::new(next() - 0.5, next() - 0.5, next() - 0.5).normalize();
            let cell = grid.cell(d).unwrap();
            for (leaf, b) in boxes.iter().enumerate() {
                if meets(o, d, b) {
                    let listed = grid.around.contains(&(leaf as u32))
                        || cell.iter().any(|e| e.leaf == leaf as u32);
                    assert!(listed, "box {leaf} missing from the cell of {d}");
                }
            }
            assert!(cell.windows(2).all(|w| w[0].near <= w[1].near));
        }
    }

    #[test]
    fn a_box_holding_the_point_is_tested_by_every_ray() {
        let boxes = [cube(DVec3::ZERO, 1.0), cube(DVec3::X * 5.0, 1.0)];
        let grid = DirectionGrid::build(DVec3::ZERO, &boxes).unwrap();
        assert_eq!(grid.around, vec![0]);
        let cell = grid.cell(DVec3::X).unwrap();
        assert_eq!(cell.len(), 1);
        assert!((cell[0].near - 4.0).abs() < 1e-6);
        assert!(grid.cell(-DVec3::X).unwrap().is_empty());
        assert!(grid.cell(DVec3::ZERO).is_none());
        assert!(grid.cell(DVec3::new(f64::NAN, 0.0, 1.0)).is_none());
    }

    #[test]
    fn a_crowded_cell_sends_its_rays_to_the_tree() {
        // A row of boxes straight ahead along x, more than a cell lists.
        let boxes: Vec<Aabb> = (0..=CROWDED)
            .map(|k| cube(DVec3::X * (2.0 + k as f64), 0.1))
            .collect();
        let grid = DirectionGrid::build(DVec3::ZERO, &boxes).unwrap();
        assert!(grid.cell(DVec3::X).is_none());
        assert!(grid.cell(-DVec3::X).is_some_and(|c| c.is_empty()));
    }

    #[test]
    fn directions_along_the_faces_edges_find_their_boxes() {
        // Boxes centred on the directions between faces and at the cube's corners.
        let dirs = [
            DVec3::new(1.0, 1.0, 0.0),
            DVec3::new(-1.0, 0.0, 1.0),
            DVec3::new(1.0, -1.0, -1.0),
            DVec3::new(0.0, 0.0, -1.0),
        ];
        let boxes: Vec<Aabb> = dirs.iter().map(|d| cube(*d * 10.0, 0.01)).collect();
        let grid = DirectionGrid::build(DVec3::ZERO, &boxes).unwrap();
        for (leaf, d) in dirs.iter().enumerate() {
            let cell = grid.cell(*d).unwrap();
            assert!(cell.iter().any(|e| e.leaf == leaf as u32), "{d}");
        }
    }
}
