//! Triangle meshes (`mesh`, `mesh2`) stored as POV-Ray stores them: single-precision
//! vertices and normals shared between triangles, per-triangle plane constants, and an
//! optional transform applied by moving the ray into mesh space.

use std::collections::HashMap;

use glam::{DVec2, DVec3, Vec2, Vec3};
use rayon::prelude::*;

use super::triangle::{dominant_axis, face_normal, interpolate_normal, needs_swap};
use super::{Bounds, Geometry};
use crate::accel::{PartTree, bvh_ray, prune_distance, traverse_any, traverse_closest};
use crate::scene::geometry::{EPSILON, Ray};
use crate::scene::transform::Transform;
use crate::sdl::ast::TransformOp;

/// One triangle of a mesh (48 bytes), with everything its intersection test reads but the
/// corners, so that the test makes one indirection fewer.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MeshTriangle {
    /// Plane constant: `normal·P + distance = 0`; single precision as POV-Ray stores it.
    pub distance: f32,
    /// Vertex indices (after POV-Ray's swap of the first two).
    pub vertices: [u32; 3],
    /// Normal indices of a smooth triangle (same order as `vertices`).
    pub normals: [u32; 3],
    /// Unit face normal (single precision, as POV-Ray stores it).
    pub normal: Vec3,
    /// Index into the mesh's texture list, or −1 for the object's texture.
    pub texture: i32,
    /// Axis dropped by the edge test.
    pub axis: u8,
    /// Whether the normal is interpolated.
    pub smooth: bool,
}

/// A mesh in its own coordinate system.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Mesh {
    /// Vertex positions (single precision, as POV-Ray).
    pub vertices: Vec<Vec3>,
    /// Vertex normals of smooth triangles (face normals are in the triangles).
    pub normals: Vec<Vec3>,
    /// uv vectors (at least one, `<0,0>`, when the file gives none).
    pub uvs: Vec<Vec2>,
    /// uv indices per triangle (empty when every triangle uses uv 0).
    pub uv_indices: Vec<[u32; 3]>,
    /// Triangles.
    pub triangles: Vec<MeshTriangle>,
    /// Normal interpolation constants per triangle (see [`super::triangle::smooth_setup`])
    /// of a `mesh { }`, made from the corners as parsed, in double precision. Empty for a
    /// `mesh2`, whose constants come from the stored vertices and are computed when a
    /// smooth triangle is shaded (12 bytes per triangle fewer to keep).
    pub smooth_setup: Vec<(Vec3, u8)>,
    /// Mesh space → world; `None` when the mesh was not transformed.
    pub transform: Option<Transform>,
    /// Normalised `inside_vector`, when the mesh is solid.
    pub inside_vector: Option<DVec3>,
    /// The BVH over the triangles in mesh space, built by [`Geometry::prepare`].
    pub tree: PartTree,
}

/// What was dropped while building a mesh, for warnings.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct MeshReport {
    /// Zero-area triangles skipped.
    pub degenerate: usize,
}

/// Builds up a mesh's shared vertex list, merging equal vertices as POV-Ray does.
#[derive(Default)]
struct VertexPool {
    index: HashMap<[u32; 3], u32>,
}

fn key(v: Vec3) -> [u32; 3] {
    // +0.0 and −0.0 are the same vertex.
    [v.x + 0.0, v.y + 0.0, v.z + 0.0].map(f32::to_bits)
}

impl VertexPool {
    fn add(&mut self, list: &mut Vec<Vec3>, v: Vec3) -> u32 {
        *self.index.entry(key(v)).or_insert_with(|| {
            list.push(v);
            (list.len() - 1) as u32
        })
    }
}

impl Mesh {
    /// Appends a triangle given by vertex indices; `p` are the corner positions used for the
    /// plane (double input for `mesh`, the stored floats for `mesh2`). Returns false for a
    /// zero-area triangle, which is skipped.
    fn push_triangle(
        &mut self,
        vertices: [u32; 3],
        normals: Option<[u32; 3]>,
        uv: Option<[u32; 3]>,
        texture: i32,
        p: [DVec3; 3],
    ) -> bool {
        let Some(Prepared {
            triangle,
            uv,
            corners: [p1, p2, p3],
        }) = prepare_triangle(vertices, normals, uv, texture, p)
        else {
            return false;
        };
        let (perp, v_axis) = stored_perp(p1, p2, p3);
        self.smooth_setup.push((perp, v_axis as u8));
        if let Some(u) = uv {
            if self.uv_indices.is_empty() {
                self.uv_indices = vec![[0; 3]; self.triangles.len()];
            }
            self.uv_indices.push(u);
        } else if !self.uv_indices.is_empty() {
            self.uv_indices.push([0; 3]);
        }
        self.triangles.push(triangle);
        true
    }

    /// Builds a `mesh { }` from its triangles (double-precision corners as parsed).
    pub fn from_triangles(
        triangles: &[crate::sdl::ast::MeshTriangleNode],
        inside_vector: Option<DVec3>,
    ) -> (Mesh, MeshReport) {
        let mut mesh = Mesh::default();
        let mut pool = VertexPool::default();
        let mut report = MeshReport::default();
        let mut uv_pool: HashMap<[u32; 2], u32> = HashMap::new();
        mesh.uvs.push(Vec2::ZERO);
        uv_pool.insert([0, 0], 0);
        for t in triangles {
            let p = t.points;
            if face_normal(p[0], p[1], p[2]).is_none() {
                report.degenerate += 1;
                continue;
            }
            let v = p.map(|q| pool.add(&mut mesh.vertices, q.as_vec3()));
            let normals = t.normals.and_then(|ns| {
                // Zero normals become <1,0,0>; almost equal normals make a flat triangle.
                let ns = ns.map(|n| {
                    if n.abs().max_element() < 1e-10 {
                        DVec3::X
                    } else {
                        n.normalize()
                    }
                });
                let d1 = (ns[0] - ns[1]).length_squared();
                let d2 = (ns[0] - ns[2]).length_squared();
                (d1 > 1e-10 || d2 > 1e-10).then(|| {
                    ns.map(|n| {
                        mesh.normals.push(n.as_vec3());
                        (mesh.normals.len() - 1) as u32
                    })
                })
            });
            let uv = t.uvs.map(|uvs| {
                uvs.map(|u: DVec2| {
                    let f = u.as_vec2();
                    let k = [f.x + 0.0, f.y + 0.0].map(f32::to_bits);
                    *uv_pool.entry(k).or_insert_with(|| {
                        mesh.uvs.push(f);
                        (mesh.uvs.len() - 1) as u32
                    })
                })
            });
            mesh.push_triangle(v, normals, uv, -1, p);
        }
        mesh.inside_vector = inside_vector
            .filter(|v| v.abs().max_element() >= 1e-10)
            .map(|v| v.normalize());
        (mesh, report)
    }

    /// Builds a `mesh2 { }`; indices were range-checked by the parser.
    pub fn from_mesh2(node: crate::sdl::ast::Mesh2Node) -> (Mesh, MeshReport) {
        let crate::sdl::ast::Mesh2Node {
            vertices,
            normals,
            uvs,
            faces,
            face_textures,
            normal_indices,
            uv_indices,
            inside_vector,
            ..
        } = node;
        let mut report = MeshReport::default();
        let n_smooth_normals = normals.len();
        let mut mesh = Mesh {
            vertices,
            normals,
            uvs: if uvs.is_empty() {
                vec![Vec2::ZERO]
            } else {
                uvs
            },
            ..Mesh::default()
        };
        // Normal indices: as given, else the face indices when there is one normal per
        // vertex; uv indices likewise.
        let normals_follow_faces = n_smooth_normals > 0 && n_smooth_normals == mesh.vertices.len();
        let uvs_follow_faces = mesh.uvs.len() == mesh.vertices.len() && mesh.uvs.len() > 1;
        let has_uv = uv_indices.is_some() || uvs_follow_faces;
        // Every face is set up independently, in parallel and in order; zero-area faces
        // are marked and removed afterwards, so the result is the serial one.
        let prepared = faces.par_iter().enumerate().map(|(i, f)| {
            let p = f.map(|k| mesh.vertices[k as usize].as_dvec3());
            let given = match &normal_indices {
                Some(list) => list.get(i).copied(),
                None if normals_follow_faces => Some(*f),
                None => None,
            };
            let normals = given.filter(|ns| {
                let n = ns.map(|k| mesh.normals[k as usize]);
                let d1 = (n[0] - n[1]).as_dvec3().length_squared();
                let d2 = (n[0] - n[2]).as_dvec3().length_squared();
                d1.abs() > 1e-10 || d2.abs() > 1e-10
            });
            let texture = face_textures.get(i).copied().unwrap_or(-1);
            prepare_triangle(*f, normals, None, texture, p).map_or(DEGENERATE, |t| t.triangle)
        });
        let mut triangles = Vec::new();
        prepared.collect_into_vec(&mut triangles);
        // uv indices follow the corner swap: a kept triangle was swapped when its first
        // vertex is not the face's (the first two indices differ, or it has no area).
        let mut uv_list: Vec<[u32; 3]> = Vec::new();
        if has_uv {
            faces
                .par_iter()
                .zip(&triangles)
                .enumerate()
                .map(|(i, (f, t))| {
                    let mut u = uv_indices.as_ref().map_or(*f, |list| list[i]);
                    if t.vertices[0] != f[0] {
                        u.swap(0, 1);
                    }
                    u
                })
                .collect_into_vec(&mut uv_list);
        }
        drop(faces);
        report.degenerate = triangles
            .iter()
            .filter(|t| t.axis == DEGENERATE.axis)
            .count();
        if report.degenerate > 0 {
            let mut kept = 0;
            for i in 0..triangles.len() {
                if triangles[i].axis != DEGENERATE.axis {
                    triangles[kept] = triangles[i];
                    if has_uv {
                        uv_list[kept] = uv_list[i];
                    }
                    kept += 1;
                }
            }
            triangles.truncate(kept);
            uv_list.truncate(kept);
        }
        mesh.triangles = triangles;
        if has_uv {
            mesh.uv_indices = uv_list;
        }
        mesh.inside_vector = inside_vector
            .filter(|v| v.abs().max_element() >= 1e-10)
            .map(|v| v.normalize());
        (mesh, report)
    }

    /// `ray` in mesh space with a unit direction, and the factor `len` such that a
    /// mesh-space distance `d` is `d / len` in world units.
    #[inline]
    pub fn local_ray(&self, ray: &Ray) -> (Ray, f64) {
        match &self.transform {
            None => (*ray, 1.0),
            Some(t) => {
                let d = t.inverse_vector(ray.direction);
                let len = d.length();
                (Ray::new(t.inverse_point(ray.origin), d * (1.0 / len)), len)
            }
        }
    }

    /// Corners of triangle `i` in mesh space.
    #[inline]
    pub fn corners(&self, i: usize) -> [DVec3; 3] {
        self.triangles[i]
            .vertices
            .map(|k| self.vertices[k as usize].as_dvec3())
    }

    /// Distance along a mesh-space `ray` to triangle `i`, if hit
    /// (POV-Ray `intersect_mesh_triangle`, with the stored single-precision face normal).
    #[inline]
    pub fn intersect_triangle(&self, i: usize, ray: &Ray) -> Option<f64> {
        let tri = &self.triangles[i];
        let n = tri.normal.as_dvec3();
        super::triangle::intersect(
            self.corners(i),
            n,
            tri.distance as f64,
            tri.axis as usize,
            ray,
        )
    }

    /// The interpolated (not normalised) normal of smooth triangle `i` at mesh-space point
    /// `q` (POV-Ray `Mesh::Smooth_Mesh_Normal`); the face normal of a flat triangle.
    pub fn local_normal(&self, i: usize, q: DVec3) -> DVec3 {
        let tri = &self.triangles[i];
        if !tri.smooth {
            return tri.normal.as_dvec3();
        }
        let ns = tri.normals.map(|k| self.normals[k as usize].as_dvec3());
        let corners = self.corners(i);
        let (perp, v_axis) = match self.smooth_setup.get(i) {
            Some(&(perp, v_axis)) => (perp, v_axis as usize),
            None => stored_perp(corners[0], corners[1], corners[2]),
        };
        interpolate_normal(corners, ns, perp.as_dvec3(), v_axis, q)
    }

    /// Unit world-space normal of triangle `i` at world point `p`.
    pub fn normal_at(&self, i: usize, p: DVec3) -> DVec3 {
        let tri = &self.triangles[i];
        if tri.smooth {
            let q = match &self.transform {
                Some(t) => t.inverse_point(p),
                None => p,
            };
            let ns = tri.normals.map(|k| self.normals[k as usize].as_dvec3());
            let corners = self.corners(i);
            let (perp, v_axis) = match self.smooth_setup.get(i) {
                Some(&(perp, v_axis)) => (perp, v_axis as usize),
                None => stored_perp(corners[0], corners[1], corners[2]),
            };
            let n = interpolate_normal(corners, ns, perp.as_dvec3(), v_axis, q);
            match &self.transform {
                Some(t) => t.normal(n).normalize(),
                None => n.normalize(),
            }
        } else {
            let n = tri.normal.as_dvec3();
            match &self.transform {
                Some(t) => t.normal(n).normalize(),
                None => n,
            }
        }
    }

    /// Barycentric weights of mesh-space point `q` in triangle `i` (corner order).
    pub fn barycentric(&self, i: usize, q: DVec3) -> [f64; 3] {
        let [a, b, c] = self.corners(i);
        let n = (b - a).cross(c - a);
        let area = n.length_squared();
        if area == 0.0 {
            return [1.0, 0.0, 0.0];
        }
        let wa = (b - q).cross(c - q).dot(n) / area;
        let wb = (c - q).cross(a - q).dot(n) / area;
        [wa, wb, 1.0 - wa - wb]
    }

    /// The surface coordinates `(u, v)` at world point `p` of triangle `i`: the
    /// barycentric blend of its three uv vectors (`<0,0>` when the mesh has none).
    pub fn uv_at(&self, i: usize, p: DVec3) -> glam::DVec2 {
        let Some(idx) = self.uv_indices.get(i) else {
            return self.uvs[0].as_dvec2();
        };
        let q = self.transform.as_ref().map_or(p, |t| t.inverse_point(p));
        let w = self.barycentric(i, q);
        (0..3).fold(glam::DVec2::ZERO, |acc, k| {
            acc + self.uvs[idx[k] as usize].as_dvec2() * w[k]
        })
    }

    /// Mesh-space bounds of triangle `i`.
    pub fn triangle_bounds(&self, i: usize) -> (Vec3, Vec3) {
        let [a, b, c] = self.triangles[i]
            .vertices
            .map(|k| self.vertices[k as usize]);
        (a.min(b).min(c), a.max(b).max(c))
    }

    /// Where a mesh-space `ray` enters the bounding box POV-Ray keeps for triangle `i`, the
    /// key of its bounding-box priority queue (POV-Ray `Check_And_Enqueue`); `None` when
    /// the box is missed or lies behind (`exit < ε`). The box is single precision: the
    /// lower corner, and the lengths `float(max − min)`. Per axis with a non-zero
    /// direction, `near = (low − O)/D` and `far = near + len/D` (swapped for a negative
    /// direction, `far` from `low`), an axis with a zero direction only checks that the
    /// origin is within the slab; the entry is the largest `near`, which is negative
    /// when the origin is inside the box.
    pub fn pov_box_entry(&self, i: usize, ray: &Ray) -> Option<f64> {
        let (lo, hi) = self.triangle_bounds(i);
        let mut entry = f64::NEG_INFINITY;
        let mut exit = f64::INFINITY;
        for k in 0..3 {
            let low = f64::from(lo[k]);
            let len = f64::from((f64::from(hi[k]) - low) as f32);
            let (o, d) = (ray.origin[k], ray.direction[k]);
            if d == 0.0 {
                if o < low || o > len + low {
                    return None;
                }
                continue;
            }
            let inv = 1.0 / d;
            let from_low = (low - o) * inv;
            let (near, far) = if d > 0.0 {
                (from_low, from_low + len * inv)
            } else {
                (from_low + len * inv, from_low)
            };
            if far < EPSILON {
                return None;
            }
            entry = entry.max(near);
            exit = exit.min(far);
            if entry > exit {
                return None;
            }
        }
        Some(entry)
    }

    /// World bounds of the whole mesh.
    pub fn world_bounds(&self) -> (DVec3, DVec3) {
        let mut min = Vec3::splat(f32::INFINITY);
        let mut max = Vec3::splat(f32::NEG_INFINITY);
        for t in &self.triangles {
            for &k in &t.vertices {
                let v = self.vertices[k as usize];
                min = min.min(v);
                max = max.max(v);
            }
        }
        let (min, max) = (min.as_dvec3(), max.as_dvec3());
        match &self.transform {
            None => (min, max),
            Some(tr) => tr.bounds(min, max),
        }
    }

    /// Per-vertex normals as the lecture defines them for Gouraud shading: the normalised
    /// sum of the unit normals of the faces around each vertex (mesh space).
    pub fn vertex_normals_from_faces(&self) -> Vec<DVec3> {
        let mut sums = vec![DVec3::ZERO; self.vertices.len()];
        for t in &self.triangles {
            let n = t.normal.as_dvec3();
            for &k in &t.vertices {
                sums[k as usize] += n;
            }
        }
        sums.into_iter().map(|s| s.normalize_or_zero()).collect()
    }

    /// Approximate heap size in bytes.
    pub fn heap_bytes(&self) -> usize {
        self.vertices.capacity() * 12
            + self.normals.capacity() * 12
            + self.uvs.capacity() * 8
            + self.uv_indices.capacity() * 12
            + self.triangles.capacity() * std::mem::size_of::<MeshTriangle>()
            + self.smooth_setup.capacity() * std::mem::size_of::<(Vec3, u8)>()
            + self.tree.heap_bytes()
    }

    /// The obvhs ray of the mesh-space `local` ray, whose world ray is `world`.
    #[inline]
    fn tree_ray(&self, local: &Ray, world: &Ray) -> obvhs::ray::Ray {
        bvh_ray(if self.transform.is_none() {
            world
        } else {
            local
        })
    }

    /// The triangle hits POV-Ray reports for the mesh-space `ray`, as (mesh-space
    /// distance, triangle) pairs, in the order it reports them.
    ///
    /// POV-Ray (`Mesh::intersect_bbox_tree`, for meshes without `inside_vector`) visits the
    /// triangles' bounding boxes through a priority queue keyed by the distance at which
    /// the ray enters each box ([`Mesh::pov_box_entry`]), records every triangle hit, sets
    /// `Best` to the distance of the hit just found, and stops at the first box entered
    /// beyond `Best`. Parents are entered no later than their children, so the triangles
    /// are tested in the order of their own box entries whatever the tree. The caller then
    /// picks the nearest recorded hit it accepts: a hit nearer than the caller's minimum
    /// distance (the ray re-entering the mesh next to where it starts) can end the search
    /// before a farther triangle that would be accepted. Every hit along the ray is
    /// gathered here and the search replayed in that order. With an `inside_vector` every
    /// hit is reported.
    fn pov_hits(&self, tree: &obvhs::bvh2::Bvh2, local: &Ray) -> Vec<(f64, u32)> {
        let mut hits: Vec<(f64, f64, u32)> = Vec::new();
        traverse_closest(tree, bvh_ray(local), |id| {
            let tri = tree.primitive_indices[id] as usize;
            if let Some(d) = self.intersect_triangle(tri, local)
                && let Some(entry) = self.pov_box_entry(tri, local)
            {
                hits.push((entry, d, tri as u32));
            }
            f32::INFINITY
        });
        hits.sort_by(|a, b| a.0.total_cmp(&b.0));
        let mut best = f64::INFINITY;
        let mut reported = Vec::new();
        for (entry, d, tri) in hits {
            if self.inside_vector.is_none() && entry > best {
                break;
            }
            reported.push((d, tri));
            best = d;
        }
        reported
    }

    /// Whether a mesh-space `local` ray (world distance = mesh distance / `len`) hits a
    /// triangle at a world distance of `t_min` or less: such a hit, refused by the
    /// caller, can hide farther triangles from POV-Ray (see [`Mesh::pov_hits`]). Meshes
    /// with an `inside_vector` report every hit.
    fn hit_below(&self, tree: &obvhs::bvh2::Bvh2, local: &Ray, len: f64, t_min: f64) -> bool {
        if self.inside_vector.is_some() {
            return false;
        }
        let reach = prune_distance(t_min * len);
        let short = obvhs::ray::Ray::new(
            local.origin.as_vec3a(),
            local.direction.as_vec3a(),
            0.0,
            reach,
        );
        traverse_any(tree, short, |id| {
            let tri = tree.primitive_indices[id] as usize;
            matches!(self.intersect_triangle(tri, local), Some(d) if d / len <= t_min)
        })
    }

    /// Every triangle along the mesh-space ray `local`, in triangle order (a mesh whose
    /// tree is not built yet).
    fn all_triangle_hits<'s>(&'s self, local: &'s Ray) -> impl Iterator<Item = (f64, u32)> + 's {
        (0..self.triangles.len())
            .filter_map(move |i| self.intersect_triangle(i, local).map(|d| (d, i as u32)))
    }
}

impl Geometry for Mesh {
    fn intersections(&self, ray: &Ray, hit: &mut dyn FnMut(f64, u32)) {
        let (local, len) = self.local_ray(ray);
        match self.tree.get() {
            Some(tree) => {
                for (d, tri) in self.pov_hits(tree, &local) {
                    hit(d / len, tri);
                }
            }
            None => {
                for (d, tri) in self.all_triangle_hits(&local) {
                    hit(d / len, tri);
                }
            }
        }
    }

    /// The nearest triangle through the BVH, pruning as it goes; POV-Ray's ordered search
    /// (see [`Mesh::pov_hits`]) is replayed only when a triangle lies at or below `t_min`.
    fn nearest(&self, ray: &Ray, t_min: f64, limit: f64) -> Option<(f64, u32)> {
        let Some(tree) = self.tree.get() else {
            let (local, len) = self.local_ray(ray);
            return self
                .all_triangle_hits(&local)
                .map(|(d, tri)| (d / len, tri))
                .filter(|&(w, _)| w > t_min && w < limit)
                .min_by(|a, b| a.0.total_cmp(&b.0));
        };
        let (local, len) = self.local_ray(ray);
        let mut best: Option<(f64, u32)> = None;
        traverse_closest(tree, self.tree_ray(&local, ray), |id| {
            let tri = tree.primitive_indices[id] as usize;
            if let Some(d) = self.intersect_triangle(tri, &local) {
                let w = d / len;
                if w > t_min && w < limit && best.is_none_or(|(b, _)| w < b) {
                    best = Some((w, tri as u32));
                    return prune_distance(d);
                }
            }
            f32::INFINITY
        });
        if best.is_some() && self.hit_below(tree, &local, len, t_min) {
            return self
                .pov_hits(tree, &local)
                .into_iter()
                .map(|(d, tri)| (d / len, tri))
                .filter(|&(w, _)| w > t_min && w < limit)
                .min_by(|a, b| a.0.total_cmp(&b.0));
        }
        best
    }

    fn any(&self, ray: &Ray, t_min: f64, t_max: f64) -> bool {
        let Some(tree) = self.tree.get() else {
            return self.nearest(ray, t_min, t_max).is_some();
        };
        let (local, len) = self.local_ray(ray);
        let within = |d: f64| d / len > t_min && d / len < t_max;
        let hit = traverse_any(tree, self.tree_ray(&local, ray), |id| {
            let tri = tree.primitive_indices[id] as usize;
            matches!(self.intersect_triangle(tri, &local), Some(d) if within(d))
        });
        if hit && self.hit_below(tree, &local, len, t_min) {
            return self
                .pov_hits(tree, &local)
                .into_iter()
                .any(|(d, _)| within(d));
        }
        hit
    }

    /// With an `inside_vector`, a point is inside when a ray from it along that vector
    /// crosses the mesh an odd number of times (POV-Ray `Mesh::Inside`); without one, a
    /// mesh has no inside.
    fn inside(&self, p: DVec3) -> bool {
        let Some(v) = self.inside_vector else {
            return false;
        };
        // The vector is a world direction, moved into mesh space with the point.
        let ray = match &self.transform {
            None => Ray::new(p, v),
            Some(t) => Ray::new(t.inverse_point(p), t.inverse_vector(v).normalize()),
        };
        let crossings = match self.tree.get() {
            Some(tree) => {
                let mut n = 0usize;
                traverse_closest(tree, bvh_ray(&ray), |id| {
                    let tri = tree.primitive_indices[id] as usize;
                    if self.intersect_triangle(tri, &ray).is_some() {
                        n += 1;
                    }
                    f32::INFINITY
                });
                n
            }
            None => self.all_triangle_hits(&ray).count(),
        };
        crossings % 2 == 1
    }

    fn normal(&self, p: DVec3, sub: u32) -> DVec3 {
        self.normal_at(sub as usize, p)
    }

    fn bounds(&self) -> Option<Bounds> {
        Some(self.world_bounds())
    }

    /// A mesh keeps its vertices and moves the ray instead (POV-Ray `Mesh::Transform`).
    fn transform(&mut self, t: &Transform, _: &TransformOp) {
        super::compose(&mut self.transform, t);
    }

    fn prepare(&mut self) {
        self.tree = PartTree::over_mesh(self);
    }
}

/// One triangle set up for a mesh, before it is appended.
struct Prepared {
    /// The triangle.
    triangle: MeshTriangle,
    /// Its uv indices, in the triangle's corner order.
    uv: Option<[u32; 3]>,
    /// Its corners as given, in the triangle's corner order.
    corners: [DVec3; 3],
}

/// Marker of a zero-area face while a `mesh2` is built in parallel (no real triangle has
/// this edge-test axis).
const DEGENERATE: MeshTriangle = MeshTriangle {
    distance: 0.0,
    vertices: [0; 3],
    normals: [0; 3],
    normal: Vec3::ZERO,
    texture: -1,
    axis: u8::MAX,
    smooth: false,
};

/// Sets up the triangle with vertex indices `vertices` and corner positions `p`: face
/// normal and plane constant, POV-Ray's swap of the first two corners when the edge test
/// needs it (applied to the normal and uv indices too), and the normal interpolation
/// constants. `None` for a zero-area triangle.
fn prepare_triangle(
    mut vertices: [u32; 3],
    mut normals: Option<[u32; 3]>,
    mut uv: Option<[u32; 3]>,
    texture: i32,
    p: [DVec3; 3],
) -> Option<Prepared> {
    let [mut p1, mut p2, p3] = p;
    // POV-Ray's mesh normal: (P3 − P1) × (P2 − P1), the same as (P1 − P2) × (P3 − P2).
    let n = face_normal(p1, p2, p3)?;
    let distance = -(n.dot(p1) as f32);
    let axis = dominant_axis(n);
    if needs_swap(p1, p2, p3, axis) {
        vertices.swap(0, 1);
        if let Some(ns) = normals.as_mut() {
            ns.swap(0, 1);
        }
        if let Some(u) = uv.as_mut() {
            u.swap(0, 1);
        }
        std::mem::swap(&mut p1, &mut p2);
    }
    Some(Prepared {
        triangle: MeshTriangle {
            distance,
            vertices,
            normals: normals.unwrap_or([0; 3]),
            normal: n.as_vec3(),
            texture,
            axis: axis as u8,
            smooth: normals.is_some(),
        },
        uv,
        corners: [p1, p2, p3],
    })
}

/// `perp` as POV-Ray stores it for meshes: the unit vector in single precision, divided
/// by the double-precision denominator.
fn stored_perp(p1: DVec3, p2: DVec3, p3: DVec3) -> (Vec3, usize) {
    let (unit, to_p1, v_axis) = super::triangle::perp_direction(p1, p2, p3);
    let unit = unit.as_vec3();
    let denominator = -to_p1.dot(unit.as_dvec3());
    ((unit.as_dvec3() / denominator).as_vec3(), v_axis)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sdl::ast::MeshTriangleNode;

    fn tri(points: [DVec3; 3], normals: Option<[DVec3; 3]>) -> MeshTriangleNode {
        MeshTriangleNode {
            points,
            normals,
            uvs: None,
            span: Default::default(),
        }
    }

    #[test]
    fn shared_vertices_are_merged_and_degenerates_dropped() {
        let (a, b, c, d) = (DVec3::ZERO, DVec3::X, DVec3::Y, DVec3::new(1.0, 1.0, 0.0));
        let (m, r) = Mesh::from_triangles(
            &[
                tri([a, b, c], None),
                tri([b, d, c], None),
                tri([a, b, b * 2.0], None),
            ],
            None,
        );
        assert_eq!(m.vertices.len(), 4);
        assert_eq!(m.triangles.len(), 2);
        assert_eq!(r.degenerate, 1);
    }

    #[test]
    fn mesh_hits_match_a_standalone_triangle() {
        let p = [
            DVec3::new(0.0, 0.0, 1.0),
            DVec3::new(2.0, 0.0, 1.5),
            DVec3::new(0.0, 2.0, 1.0),
        ];
        let (m, _) = Mesh::from_triangles(&[tri(p, None)], None);
        let single = crate::scene::shape::Triangle::new(p, None).unwrap();
        for k in 0..20 {
            let o = DVec3::new(k as f64 * 0.1 - 0.3, 0.5, -2.0);
            let r = Ray::new(o, DVec3::Z);
            let a = m.intersect_triangle(0, &r);
            let b = single.intersect(&r, 0.0);
            assert_eq!(a.is_some(), b.is_some(), "ray {k}");
            if let (Some(a), Some(b)) = (a, b) {
                assert!((a - b).abs() < 1e-6);
            }
        }
    }

    #[test]
    fn equal_normals_make_a_flat_triangle() {
        let p = [DVec3::ZERO, DVec3::X, DVec3::Y];
        let (m, _) = Mesh::from_triangles(&[tri(p, Some([DVec3::Z; 3]))], None);
        assert!(!m.triangles[0].smooth);
        let ns = [DVec3::Z, DVec3::new(1.0, 0.0, 1.0), DVec3::Z];
        let (m, _) = Mesh::from_triangles(&[tri(p, Some(ns))], None);
        assert!(m.triangles[0].smooth);
    }

    #[test]
    fn barycentric_weights() {
        let p = [DVec3::ZERO, DVec3::X, DVec3::Y];
        let (m, _) = Mesh::from_triangles(&[tri(p, None)], None);
        let corners = m.corners(0);
        for (i, c) in corners.iter().enumerate() {
            let w = m.barycentric(0, *c);
            assert!((w[i] - 1.0).abs() < 1e-12);
        }
        let w = m.barycentric(0, DVec3::new(0.25, 0.25, 0.0));
        assert!((w.iter().sum::<f64>() - 1.0).abs() < 1e-12);
        assert!(w.iter().all(|&x| (0.0..=1.0).contains(&x)));
    }
}

#[cfg(test)]
mod size {
    #[test]
    fn mesh_triangle_is_48_bytes() {
        assert_eq!(std::mem::size_of::<super::MeshTriangle>(), 48);
    }
}
