//! The order in which POV-Ray's bounding hierarchy lists the scene's objects.
//!
//! povrs traces through its own BVH, but a few answers depend on the order POV-Ray's
//! bounding-slab tree keeps the objects in: the list of interiors a camera ray starts in
//! is filled by walking that tree (`TracePixel::InitRayContainerStateTree` in
//! tracepixel.cpp), and its last entry is the medium a ray refracts from. This module
//! builds the same tree as `Build_Bounding_Slabs` / `Build_BBox_Tree` in bbox.cpp (only
//! its shape, from the objects' single-precision boxes) and returns its leaves in walk
//! order.

use crate::scene::Object;

/// Entries of one node at most (POV-Ray's `BUNCHING_FACTOR`).
const BUNCHING_FACTOR: usize = 4;
/// POV-Ray's `BOUND_HUGE`, the start of its min/max searches.
const BOUND_HUGE: f64 = 2.0e10;
/// Top-level objects (light sources counted) below which POV-Ray builds no tree and walks
/// its object list in order (`BoundingTask`: the default `Bounding_Threshold` of 3).
const BOUNDING_THRESHOLD: usize = 3;

/// A POV-Ray `BBOX`: single-precision lower corner and lengths.
#[derive(Clone, Copy)]
struct SlabBox {
    lower: [f32; 3],
    lengths: [f32; 3],
}

impl SlabBox {
    /// The box of an object's double-precision bounds, as `Make_BBox_from_min_max`.
    fn from_bounds(min: glam::DVec3, max: glam::DVec3) -> SlabBox {
        let (min, max) = (min.to_array(), max.to_array());
        SlabBox {
            lower: [0, 1, 2].map(|a| min[a] as f32),
            lengths: [0, 1, 2].map(|a| (max[a] - min[a]) as f32),
        }
    }
}

/// A node of the tree being built: an object, or a group of earlier nodes.
enum SlabNode {
    Object(usize),
    Group(Vec<usize>),
}

/// The tree under construction: every node made so far with its box, and POV-Ray's
/// `Finite` array of node indices (grown as groups are made).
struct SlabTree {
    nodes: Vec<(SlabNode, SlabBox)>,
    finite: Vec<usize>,
    root: Option<usize>,
}

impl SlabTree {
    fn bbox(&self, k: usize) -> &SlabBox {
        &self.nodes[self.finite[k]].1
    }

    /// The axis to sort a run along (POV-Ray `find_axis`, which keeps the lower corner
    /// as the maximum: its spread is that of the boxes' lower corners above the least).
    fn find_axis(&self, first: usize, last: usize) -> usize {
        let mut mins = [BOUND_HUGE; 3];
        let mut maxs = [-BOUND_HUGE; 3];
        for k in first..last {
            let b = self.bbox(k);
            for a in 0..3 {
                if (b.lower[a] as f64) < mins[a] {
                    mins[a] = b.lower[a] as f64;
                }
                if ((b.lower[a] + b.lengths[a]) as f64) > maxs[a] {
                    maxs[a] = b.lower[a] as f64;
                }
            }
        }
        let mut which = 0;
        let mut d = -BOUND_HUGE;
        for (a, (lo, hi)) in mins.iter().zip(&maxs).enumerate() {
            let e = hi - lo;
            if e > d {
                d = e;
                which = a;
            }
        }
        which
    }

    /// The box around a run of entries (POV-Ray `calc_bbox`).
    fn calc_bbox(&self, entries: &[usize]) -> SlabBox {
        let (mut bmin, mut bmax) = ([BOUND_HUGE; 3], [-BOUND_HUGE; 3]);
        for &n in entries {
            let b = &self.nodes[n].1;
            for a in 0..3 {
                let lo = b.lower[a] as f64;
                let hi = lo + b.lengths[a] as f64;
                bmin[a] = bmin[a].min(lo);
                bmax[a] = bmax[a].max(hi);
            }
        }
        SlabBox {
            lower: bmin.map(|v| v as f32),
            lengths: [0, 1, 2].map(|a| (bmax[a] - bmin[a]) as f32),
        }
    }

    /// Surface measures of the boxes around entries `a` to `b` taken from `a` (POV-Ray
    /// `build_area_table`), indexed from the lower of the two.
    fn area_table(&self, a: usize, b: usize) -> Vec<f64> {
        let lowest = a.min(b);
        let mut areas = vec![0.0; a.abs_diff(b) + 1];
        let (mut bmin, mut bmax) = ([BOUND_HUGE; 3], [-BOUND_HUGE; 3]);
        let run: Box<dyn Iterator<Item = usize>> = if a <= b {
            Box::new(a..=b)
        } else {
            Box::new((b..=a).rev())
        };
        for k in run {
            let bx = self.bbox(k);
            for ax in 0..3 {
                let lo = bx.lower[ax] as f64;
                let hi = lo + bx.lengths[ax] as f64;
                bmin[ax] = bmin[ax].min(lo);
                bmax[ax] = bmax[ax].max(hi);
            }
            let len = [0, 1, 2].map(|ax| bmax[ax] - bmin[ax]);
            areas[k - lowest] = len[0] * (len[1] + len[2]) + len[1] * len[2];
        }
        areas
    }

    /// Sorts entries `first..last` along their widest axis and groups them, or splits
    /// them where the surface-area cost is least and groups each side (POV-Ray
    /// `sort_and_split`); whether they became one group.
    fn sort_and_split(&mut self, first: usize, last: usize) -> bool {
        let axis = self.find_axis(first, last);
        let size = last - first;
        if size == 0 {
            return true;
        }
        // `compboxes`: by twice the lower corner plus the length, in single precision.
        // glibc's `qsort` merges, keeping equal keys in order, as a stable sort does.
        let key = |b: &SlabBox| (2.0 * b.lower[axis] as f64 + b.lengths[axis] as f64) as f32;
        let mut run = self.finite[first..last].to_vec();
        run.sort_by(|&x, &y| key(&self.nodes[x].1).total_cmp(&key(&self.nodes[y].1)));
        self.finite[first..last].copy_from_slice(&run);
        let left = self.area_table(first, last - 1);
        let right = self.area_table(last - 1, first);
        let mut best = right[0] * (size as f64 - 3.0);
        let mut best_loc = None;
        for i in 0..size - 1 {
            let cost = (i + 1) as f64 * left[i] + (size - 1 - i) as f64 * right[i + 1];
            if cost < best {
                best = cost;
                best_loc = Some(i + first);
            }
        }
        match best_loc {
            Some(loc) if size > BUNCHING_FACTOR => {
                self.sort_and_split(first, loc + 1);
                self.sort_and_split(loc + 1, last);
                false
            }
            _ => {
                let bbox = self.calc_bbox(&run);
                self.nodes.push((SlabNode::Group(run), bbox));
                let group = self.nodes.len() - 1;
                self.root = Some(group);
                self.finite.push(group);
                true
            }
        }
    }

    /// Appends the objects under node `n` in walk order.
    fn walk(&self, n: usize, out: &mut Vec<usize>) {
        match &self.nodes[n].0 {
            SlabNode::Object(i) => out.push(*i),
            SlabNode::Group(children) => {
                for &c in children {
                    self.walk(c, out);
                }
            }
        }
    }
}

/// The indices of `objects` in the order POV-Ray walks its bounding hierarchy
/// (`Build_Bounding_Slabs`, then `InitRayContainerStateTree`): the unbounded objects
/// first, in scene order (`Build_BBox_Tree` puts them in the root's first entry), then
/// the bounded ones as the tree's leaves come. `top_level` counts the scene's top-level
/// objects and light sources: below POV-Ray's bounding threshold there is no tree, and
/// the order is the scene's.
pub fn bounding_slab_order(objects: &[Object], top_level: usize) -> Vec<usize> {
    if top_level < BOUNDING_THRESHOLD {
        return (0..objects.len()).collect();
    }
    let mut order: Vec<usize> = (0..objects.len())
        .filter(|&i| objects[i].bbox.is_none())
        .collect();
    let mut tree = SlabTree {
        nodes: Vec::new(),
        finite: Vec::new(),
        root: None,
    };
    for (i, o) in objects.iter().enumerate() {
        if let Some((min, max)) = o.bbox {
            tree.nodes
                .push((SlabNode::Object(i), SlabBox::from_bounds(min, max)));
            tree.finite.push(tree.nodes.len() - 1);
        }
    }
    if tree.finite.is_empty() {
        return order;
    }
    // `Build_BBox_Tree`: each round groups the groups the round before made.
    let (mut low, mut high) = (0, tree.finite.len());
    while !tree.sort_and_split(low, high) {
        (low, high) = (high, tree.finite.len());
    }
    if let Some(root) = tree.root {
        tree.walk(root, &mut order);
    }
    order
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scene::shape::{Plane, Shape, Sphere};
    use glam::DVec3;

    fn ball(x: f64, y: f64, r: f64) -> Object {
        Object::from_shape(Shape::Sphere(Sphere::new(DVec3::new(x, y, 0.0), r)))
    }

    #[test]
    fn below_the_threshold_the_order_is_the_scenes() {
        let objects = vec![ball(2.0, 0.0, 1.0), ball(0.0, 0.0, 1.0)];
        assert_eq!(bounding_slab_order(&objects, 2), vec![0, 1]);
    }

    #[test]
    fn a_small_scene_is_one_group_sorted_along_its_widest_axis() {
        // Spread most along y (lower corners -1, 1 and 4 - 1): sorted by centre in y.
        let objects = vec![
            ball(0.0, 4.0, 1.0),
            Object::from_shape(Shape::Plane(Plane::new(DVec3::Y, -3.0))),
            ball(0.5, 0.0, 1.0),
            ball(0.2, 2.0, 1.0),
        ];
        assert_eq!(bounding_slab_order(&objects, 5), vec![1, 2, 3, 0]);
    }

    #[test]
    fn every_object_comes_once() {
        let objects: Vec<Object> = (0..37)
            .map(|i| ball((i * 7 % 11) as f64, (i * 5 % 13) as f64, 0.3))
            .collect();
        let mut order = bounding_slab_order(&objects, 40);
        order.sort_unstable();
        assert_eq!(order, (0..37).collect::<Vec<_>>());
    }
}
