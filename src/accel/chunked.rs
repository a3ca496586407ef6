//! The BVH of a large mesh, built in spatially coherent chunks.
//!
//! obvhs's builder keeps several arrays per primitive while it works (about 250 bytes per
//! triangle in all), which for a million-triangle mesh is more than the mesh itself. Here
//! the triangles are put in Morton order of their box centres and cut into runs of
//! [`CHUNK`]; obvhs builds one BVH over the runs' boxes and one per run, a few runs at a
//! time (one per thread, each run on its own thread), and the run trees are hung under the
//! leaves of the top tree in a single obvhs [`Bvh2`]. The builder's arrays then only ever
//! exist for a few runs at once, and the runs build in parallel without sharing work.

use std::time::Duration;

use glam::{UVec3, Vec3};
use obvhs::{
    BvhBuildParams,
    aabb::Aabb,
    bvh2::{Bvh2, builder::build_bvh2, node::Bvh2Node},
};
use rayon::prelude::*;

use super::PrimitiveBounds;
use crate::scene::shape::Mesh;

/// Triangles per run.
pub(super) const CHUNK: usize = 1 << 16;

/// Bits per axis of the Morton code.
const MORTON_BITS: u32 = 21;

/// Spreads the low 21 bits of `x` three bits apart.
fn spread(x: u64) -> u64 {
    let mut x = x & 0x1f_ffff;
    x = (x | x << 32) & 0x001f_0000_0000_ffff;
    x = (x | x << 16) & 0x001f_0000_ff00_00ff;
    x = (x | x << 8) & 0x100f_00f0_0f00_f00f;
    x = (x | x << 4) & 0x10c3_0c30_c30c_30c3;
    x = (x | x << 2) & 0x1249_2492_4924_9249;
    x
}

/// The 63-bit Morton code of a point quantised to 21 bits per axis.
fn morton(q: UVec3) -> u64 {
    spread(q.x as u64) | spread(q.y as u64) << 1 | spread(q.z as u64) << 2
}

/// The box of triangle `i` of `m`, as obvhs wants it.
pub(super) fn triangle_box(m: &Mesh, i: usize) -> Aabb {
    let (lo, hi) = m.triangle_bounds(i);
    Aabb::new(lo.into(), hi.into())
}

/// The BVH over `m`'s triangles (more than [`CHUNK`] of them), built in runs with
/// `params`; leaves index `primitive_indices`, which holds triangle indices as a BVH built
/// in one piece does.
pub(super) fn build_mesh(m: &Mesh, params: BvhBuildParams) -> Bvh2 {
    let n = m.triangles.len();
    let (lo, hi) = (0..n).into_par_iter().map(|i| m.triangle_bounds(i)).reduce(
        || (Vec3::INFINITY, Vec3::NEG_INFINITY),
        |a, b| (a.0.min(b.0), a.1.max(b.1)),
    );
    let cells = ((1u32 << MORTON_BITS) - 1) as f32;
    let scale = (hi - lo).max(Vec3::splat(f32::MIN_POSITIVE)).recip() * cells;
    // Ties in the code are broken by the triangle index, so the order is unique.
    let mut keys: Vec<(u64, u32)> = (0..n)
        .into_par_iter()
        .map(|i| {
            let (a, b) = m.triangle_bounds(i);
            let centre = (a + b) * 0.5;
            let q = ((centre - lo) * scale).clamp(Vec3::ZERO, Vec3::splat(cells));
            (morton(q.as_uvec3()), i as u32)
        })
        .collect();
    keys.par_sort_unstable();
    let order: Vec<u32> = keys.par_iter().map(|k| k.1).collect();
    drop(keys);
    let runs: Vec<&[u32]> = order.chunks(CHUNK).collect();

    let run_boxes: Vec<PrimitiveBounds> = runs
        .par_iter()
        .map(|run| {
            PrimitiveBounds(run.iter().fold(Aabb::empty(), |acc, &t| {
                acc.union(&triangle_box(m, t as usize))
            }))
        })
        .collect();
    let top = build_bvh2(
        &run_boxes,
        BvhBuildParams {
            max_prims_per_leaf: 1,
            ..BvhBuildParams::medium_build()
        },
        &mut Duration::default(),
    );
    let mut leaf_of_run = vec![0usize; runs.len()];
    for (index, node) in top.nodes.iter().enumerate() {
        if node.is_leaf() {
            leaf_of_run[top.primitive_indices[node.first_index as usize] as usize] = index;
        }
    }

    let mut nodes = top.nodes;
    let mut primitive_indices = Vec::with_capacity(n);
    let at_once = rayon::current_num_threads().max(1);
    let run_ids: Vec<usize> = (0..runs.len()).collect();
    for batch in run_ids.chunks(at_once) {
        let built: Vec<Bvh2> = batch
            .par_iter()
            .map(|&r| {
                let prims: Vec<PrimitiveBounds> = runs[r]
                    .iter()
                    .map(|&t| PrimitiveBounds(triangle_box(m, t as usize)))
                    .collect();
                build_bvh2(&prims, params, &mut Duration::default())
            })
            .collect();
        for (&r, run_bvh) in batch.iter().zip(built) {
            // The run's root takes the place of its leaf in the top tree; its other nodes
            // follow the nodes so far, and its primitives those so far.
            let node_base = nodes.len() as u32;
            let prim_base = primitive_indices.len() as u32;
            let relocate = |mut node: Bvh2Node| {
                if node.is_leaf() {
                    node.first_index += prim_base;
                } else {
                    node.first_index = node.first_index - 1 + node_base;
                }
                node
            };
            nodes[leaf_of_run[r]] = relocate(run_bvh.nodes[0]);
            nodes.extend(run_bvh.nodes[1..].iter().map(|&node| relocate(node)));
            primitive_indices.extend(
                run_bvh
                    .primitive_indices
                    .iter()
                    .map(|&p| runs[r][p as usize]),
            );
        }
    }
    Bvh2 {
        nodes,
        primitive_indices,
        ..Bvh2::default()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::accel::Aggregate;
    use crate::scene::geometry::Ray;
    use crate::scene::{Object, Shape};
    use glam::DVec3;

    /// A mesh built in runs is a well-formed tree holding every triangle once, and finds
    /// the same nearest triangles as testing all of them.
    #[test]
    fn a_mesh_built_in_runs_finds_what_brute_force_finds() {
        let (mesh, _) = Mesh::from_mesh2(crate::procedural::displaced_sphere(300_000).mesh2_node());
        let n = mesh.triangles.len();
        assert!(n > 4 * CHUNK, "more triangles than the size built in runs");
        let bvh = build_mesh(&mesh, BvhBuildParams::fast_build());
        let mut seen = vec![0u8; n];
        for &p in &bvh.primitive_indices {
            seen[p as usize] += 1;
        }
        assert!(seen.iter().all(|&c| c == 1), "every triangle exactly once");
        let contains = |outer: &Aabb, inner: &Aabb| {
            outer.min.cmple(inner.min).all() && outer.max.cmpge(inner.max).all()
        };
        let mut stack = vec![0usize];
        let mut leaves = 0;
        while let Some(i) = stack.pop() {
            let node = &bvh.nodes[i];
            let first = node.first_index as usize;
            if node.is_leaf() {
                for &p in &bvh.primitive_indices[first..first + node.prim_count as usize] {
                    assert!(contains(node.aabb(), &triangle_box(&mesh, p as usize)));
                    leaves += 1;
                }
            } else {
                for child in [first, first + 1] {
                    assert!(contains(node.aabb(), bvh.nodes[child].aabb()));
                    stack.push(child);
                }
            }
        }
        assert_eq!(leaves, n, "every triangle reachable from the root");

        let objects = vec![Object::from_shape(Shape::Mesh(Box::new(mesh)))];
        let Some(Shape::Mesh(m)) = objects[0].shape() else {
            unreachable!()
        };
        let agg = Aggregate::build(&objects);
        for k in 0..60 {
            let a = k as f64 * 0.37;
            let origin = DVec3::new(3.0 * a.cos(), 0.3 * (k as f64 - 30.0) / 10.0, -3.0);
            let ray = Ray::new(origin, (DVec3::new(0.1, 0.05, 0.0) - origin).normalize());
            let brute = (0..n)
                .filter_map(|i| m.intersect_triangle(i, &ray).map(|t| (t, i as u32)))
                .filter(|(t, _)| *t > 1e-4)
                .min_by(|a, b| a.0.total_cmp(&b.0));
            let got = agg
                .closest(&objects, &ray, 1e-4, f64::INFINITY, |_| true)
                .map(|h| (h.t, h.sub));
            assert_eq!(got.map(|g| g.0), brute.map(|b| b.0), "ray {k}");
        }
    }

    #[test]
    fn morton_interleaves_axes() {
        assert_eq!(morton(UVec3::new(1, 0, 0)), 1);
        assert_eq!(morton(UVec3::new(0, 1, 0)), 2);
        assert_eq!(morton(UVec3::new(0, 0, 1)), 4);
        assert_eq!(morton(UVec3::new(3, 0, 0)), 0b1001);
        let top = (1 << MORTON_BITS) - 1;
        assert_eq!(morton(UVec3::splat(top)), (1u64 << 63) - 1);
    }
}
