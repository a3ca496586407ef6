//! `bicubic_patch { type T [flatness F] [u_steps U] [v_steps V] [uv_vectors …] <16 points> }`
//! (POV-Ray `bezier.cpp`): a Bézier patch of 4×4 control points, cut by de Casteljau
//! halving into sub-patches until one is flat enough or the step limits are reached;
//! each sub-patch is two triangles between its corners, hit as flat triangles and shaded
//! with the patch's exact normals at their corners blended across them.
//!
//! POV-Ray's type 0 does the subdivision for every ray while type 1 keeps it as a tree;
//! both make the same sub-patches, tested in the same order, so here both keep the tree.
//! The patch has no transform: its control points are moved and the tree rebuilt.

use glam::{DVec2, DVec3};

use super::{Bounds, Geometry};
use crate::scene::geometry::{EPSILON, Ray};
use crate::scene::transform::Transform;
use crate::sdl::ast::TransformOp;

/// `BEZIER_EPSILON`: the degeneracy threshold of the patch's cross products.
const BEZIER_EPSILON: f64 = 1e-10;
/// `BEZIER_TOLERANCE`: the smallest distance a triangle hit may have.
const BEZIER_TOLERANCE: f64 = 1e-5;
/// The deepest subdivision kept (POV-Ray has no limit; 4⁸ sub-patches at most here).
pub const MAX_STEPS: i32 = 8;

/// Control points, `[i][j]` with `i` along u and `j` along v.
type Patch = [[DVec3; 4]; 4];

/// A node of the subdivision tree with its bounding sphere (POV-Ray `BEZIER_NODE`).
#[derive(Debug, Clone, PartialEq)]
struct Node {
    /// Centre of the sphere (the control points' average).
    center: DVec3,
    /// Squared radius (the farthest control point's).
    radius2: f64,
    /// Children `first .. first + count` in `nodes`, or a leaf when `count` is 0 (then
    /// `first` is its index in `leaves`).
    first: u32,
    count: u32,
}

/// A flat sub-patch: its four corners `[0][0]`, `[0][3]`, `[3][3]`, `[3][0]` and its
/// parameter range `u0, u1, v0, v1` (POV-Ray `BEZIER_VERTICES`).
#[derive(Debug, Clone, Copy, PartialEq)]
struct Leaf {
    corners: [DVec3; 4],
    range: [f64; 4],
}

/// A bicubic patch: its control points, subdivision settings and the tree they give.
#[derive(Debug, Clone, PartialEq)]
pub struct BicubicPatch {
    /// Control points `[i][j]`, `i` along u, `j` along v, in world space.
    pub points: Patch,
    /// Subdivisions along u before the patch is cut along v only (`u_steps`).
    pub u_steps: i32,
    /// Subdivisions along v (`v_steps`).
    pub v_steps: i32,
    /// Largest distance of a control point from a sub-patch's corner plane that still
    /// makes it flat (`flatness`).
    pub flatness: f64,
    /// The texture coordinates of the corners `(0,0)`, `(1,0)`, `(1,1)`, `(0,1)`
    /// (`uv_vectors`).
    pub uv: [DVec2; 4],
    nodes: Vec<Node>,
    leaves: Vec<Leaf>,
}

impl BicubicPatch {
    /// The patch of control points `points` (rows of `points[i]` along v).
    pub fn new(points: Patch, u_steps: i32, v_steps: i32, flatness: f64, uv: [DVec2; 4]) -> Self {
        let mut p = BicubicPatch {
            points,
            u_steps: u_steps.min(MAX_STEPS),
            v_steps: v_steps.min(MAX_STEPS),
            flatness,
            uv,
            nodes: Vec::new(),
            leaves: Vec::new(),
        };
        p.build();
        p
    }

    /// Rebuilds the subdivision tree from the control points (POV-Ray
    /// `Precompute_Patch_Values`).
    fn build(&mut self) {
        self.nodes.clear();
        self.leaves.clear();
        self.nodes.push(Node {
            center: DVec3::ZERO,
            radius2: 0.0,
            first: 0,
            count: 0,
        });
        let points = self.points;
        self.build_node(0, &points, [0.0, 1.0, 0.0, 1.0], 0);
    }

    /// Fills node `at` for sub-patch `patch` of range `range` at `depth` (POV-Ray
    /// `bezier_tree_builder`): a leaf when flat enough or at both step limits, else two
    /// children halved along the direction whose limit is not reached, or four.
    fn build_node(&mut self, at: usize, patch: &Patch, range: [f64; 4], depth: i32) {
        let (center, radius2) = bounding_sphere(patch);
        self.nodes[at].center = center;
        self.nodes[at].radius2 = radius2;
        let [u0, u1, v0, v1] = range;
        let split_u = depth < self.u_steps;
        let split_v = depth < self.v_steps;
        if flat_enough(patch, self.flatness) || (!split_u && !split_v) {
            self.nodes[at].first = self.leaves.len() as u32;
            self.leaves.push(Leaf {
                corners: [patch[0][0], patch[0][3], patch[3][3], patch[3][0]],
                range,
            });
            return;
        }
        let mut children: [(Patch, [f64; 4]); 4] = [(*patch, range); 4];
        let count = if !split_u {
            let vt = (v0 + v1) / 2.0;
            let (lower, upper) = split_v_halves(patch);
            children[0] = (lower, [u0, u1, v0, vt]);
            children[1] = (upper, [u0, u1, vt, v1]);
            2
        } else if !split_v {
            let ut = (u0 + u1) / 2.0;
            let (left, right) = split_u_halves(patch);
            children[0] = (left, [u0, ut, v0, v1]);
            children[1] = (right, [ut, u1, v0, v1]);
            2
        } else {
            let ut = (u0 + u1) / 2.0;
            let vt = (v0 + v1) / 2.0;
            let (left, right) = split_u_halves(patch);
            let (ll, ul) = split_v_halves(&left);
            let (lr, ur) = split_v_halves(&right);
            children[0] = (ll, [u0, ut, v0, vt]);
            children[1] = (ul, [u0, ut, vt, v1]);
            children[2] = (lr, [ut, u1, v0, vt]);
            children[3] = (ur, [ut, u1, vt, v1]);
            4
        };
        let first = self.nodes.len();
        self.nodes[at].first = first as u32;
        self.nodes[at].count = count as u32;
        for _ in 0..count {
            self.nodes.push(Node {
                center: DVec3::ZERO,
                radius2: 0.0,
                first: 0,
                count: 0,
            });
        }
        for (k, (child, r)) in children[..count].iter().enumerate() {
            self.build_node(first + k, child, *r, depth + 1);
        }
    }

    /// Every hit below node `at` in tree order (POV-Ray `bezier_tree_walker`); the part
    /// number is twice the leaf's index plus its triangle.
    fn walk(&self, at: usize, ray: &Ray, hit: &mut dyn FnMut(f64, u32)) {
        let node = &self.nodes[at];
        if !sphere_check(ray, node.center, node.radius2) {
            return;
        }
        let first = node.first as usize;
        if node.count == 0 {
            for tri in 0..2 {
                let v = self.triangle(first, tri);
                if let Some(t) = triangle_hit(ray, &v) {
                    hit(t, (2 * first + tri) as u32);
                }
            }
            return;
        }
        for k in 0..node.count as usize {
            self.walk(first + k, ray, hit);
        }
    }

    /// Triangle `tri` of leaf `leaf`: its corners and their `(u, v)` (POV-Ray's two
    /// triangles `[0][0] [0][3] [3][3]` and `[0][0] [3][3] [3][0]`).
    fn triangle(&self, leaf: usize, tri: usize) -> ([DVec3; 3], [DVec2; 3]) {
        let Leaf { corners: c, range } = self.leaves[leaf];
        let [u0, u1, v0, v1] = range;
        if tri == 0 {
            (
                [c[0], c[1], c[2]],
                [DVec2::new(u0, v0), DVec2::new(u0, v1), DVec2::new(u1, v1)],
            )
        } else {
            (
                [c[0], c[2], c[3]],
                [DVec2::new(u0, v0), DVec2::new(u1, v1), DVec2::new(u1, v0)],
            )
        }
    }

    /// The barycentric weights `(r, a, b)` of point `p` in the triangle of part `sub`,
    /// with the triangle's corner parameters.
    fn weights(&self, p: DVec3, sub: u32) -> Option<([f64; 3], [DVec2; 3])> {
        let leaf = (sub / 2) as usize;
        if leaf >= self.leaves.len() {
            return None;
        }
        let (v, uv) = self.triangle(leaf, (sub % 2) as usize);
        let ib = triangle_basis(&v)?;
        let q = p - v[0];
        let a = q.dot(ib[0]);
        let b = q.dot(ib[1]);
        Some(([1.0 - a - b, a, b], uv))
    }

    /// The texture coordinates at world point `p` of part `sub`: the point's `(u, v)` on
    /// the patch mapped through the `uv_vectors` quadrilateral (POV-Ray
    /// `Compute_Texture_UV`, fed `v` first).
    pub fn uv_at(&self, sub: u32, p: DVec3) -> DVec2 {
        let Some(([r, a, b], uv)) = self.weights(p, sub) else {
            return self.uv[0];
        };
        let u = r * uv[0].x + a * uv[1].x + b * uv[2].x;
        let v = r * uv[0].y + a * uv[1].y + b * uv[2].y;
        let st = &self.uv;
        let lo = st[0] + v * (st[1] - st[0]);
        let hi = st[3] + v * (st[2] - st[3]);
        lo + u * (hi - lo)
    }
}

/// The average of the control points and the largest squared distance from it (POV-Ray
/// `bezier_bounding_sphere`).
fn bounding_sphere(patch: &Patch) -> (DVec3, f64) {
    let (mut xc, mut yc, mut zc) = (0.0, 0.0, 0.0);
    for row in patch {
        for p in row {
            xc += p.x;
            yc += p.y;
            zc += p.z;
        }
    }
    let c = DVec3::new(xc / 16.0, yc / 16.0, zc / 16.0);
    let mut r = 0.0;
    for row in patch {
        for p in row {
            let d = *p - c;
            let r1 = d.x * d.x + d.y * d.y + d.z * d.z;
            if r1 > r {
                r = r1;
            }
        }
    }
    (c, r)
}

/// Whether the ray passes within the sphere, its origin inside or its line close enough
/// — behind the origin too (POV-Ray `spherical_bounds_check`).
fn sphere_check(ray: &Ray, center: DVec3, radius2: f64) -> bool {
    let d = center - ray.origin;
    let dist1 = d.x * d.x + d.y * d.y + d.z * d.z;
    if dist1 < radius2 {
        return true;
    }
    let along = d.x * ray.direction.x + d.y * ray.direction.y + d.z * ray.direction.z;
    let dist2 = along * along;
    dist2 > 0.0 && dist1 - dist2 <= radius2 + BEZIER_EPSILON
}

/// One de Casteljau halving of the curve `a b c d` at its middle: the left and right
/// halves' control points.
fn halve(a: DVec3, b: DVec3, c: DVec3, d: DVec3) -> ([DVec3; 4], [DVec3; 4]) {
    let mid = |p: DVec3, q: DVec3| 0.5 * (p + q);
    let l1 = mid(a, b);
    let half = mid(b, c);
    let l2 = mid(l1, half);
    let r2 = mid(c, d);
    let r1 = mid(half, r2);
    let l3 = mid(l2, r1);
    ([a, l1, l2, l3], [l3, r1, r2, d])
}

/// The patch halved along u (the first index), as POV-Ray `bezier_split_left_right`.
fn split_u_halves(patch: &Patch) -> (Patch, Patch) {
    let mut left = *patch;
    let mut right = *patch;
    for i in 0..4 {
        let (l, r) = halve(patch[0][i], patch[1][i], patch[2][i], patch[3][i]);
        for j in 0..4 {
            left[j][i] = l[j];
            right[j][i] = r[j];
        }
    }
    (left, right)
}

/// The patch halved along v (the second index), as POV-Ray `bezier_split_up_down`.
fn split_v_halves(patch: &Patch) -> (Patch, Patch) {
    let mut lower = *patch;
    let mut upper = *patch;
    for i in 0..4 {
        let (l, r) = halve(patch[i][0], patch[i][1], patch[i][2], patch[i][3]);
        lower[i] = l;
        upper[i] = r;
    }
    (lower, upper)
}

/// `|p − q|` below POV-Ray's `EPSILON`: the two corners coincide.
fn same(p: DVec3, q: DVec3) -> bool {
    (p - q).length() < EPSILON
}

/// The largest distance of a control point from the plane of three of the corners, or
/// `None` when the corners are degenerate (POV-Ray `determine_subpatch_flatness`, which
/// takes `[0][3]` or, when it coincides with `[0][0]`, `[3][3]` as the second corner).
fn flatness(patch: &Patch) -> Option<f64> {
    let v0 = patch[0][0];
    let (v1, v2);
    if same(v0, patch[0][3]) {
        v1 = patch[3][3];
        v2 = patch[3][0];
        if same(v0, v1) || same(v1, v2) {
            return None;
        }
    } else {
        v1 = patch[0][3];
        v2 = patch[3][0];
        if same(v1, v2) {
            return None;
        }
    }
    // The corner plane's unit normal and offset (POV-Ray `subpatch_normal`).
    let e1 = v0 - v1;
    let e2 = v2 - v1;
    let n = e1.cross(e2);
    let len2 = n.dot(n);
    if len2 <= BEZIER_EPSILON * e1.dot(e1) * e2.dot(e2) {
        return None;
    }
    let n = n * (1.0 / len2.sqrt());
    let d = 0.0 - n.dot(v0);
    let n_len = n.length();
    let mut dist: f64 = 0.0;
    for row in patch {
        for p in row {
            // POV-Ray `point_plane_distance`.
            let t = if n_len.abs() < EPSILON {
                0.0
            } else {
                ((p.dot(n) + d) / n_len).abs()
            };
            if t > dist {
                dist = t;
            }
        }
    }
    Some(dist)
}

/// Flat enough to be two triangles (POV-Ray `flat_enough`).
fn flat_enough(patch: &Patch, limit: f64) -> bool {
    flatness(patch).is_some_and(|d| d < limit)
}

/// The inverse of the basis `(v1 − v0, v2 − v0, unit normal)` as POV-Ray's `MInvers3`
/// leaves it: row `k` gives the `k`-th coordinate of a vector in that basis; `None` for
/// a degenerate triangle.
fn triangle_basis(v: &[DVec3; 3]) -> Option<[DVec3; 3]> {
    let b0 = v[1] - v[0];
    let b1 = v[2] - v[0];
    let mut b2 = b0.cross(b1);
    let d = b2.dot(b2);
    if d <= BEZIER_EPSILON * b1.dot(b1) * b0.dot(b0) {
        return None;
    }
    b2 *= 1.0 / d.sqrt();
    let m = [b0, b1, b2];
    let mut out = [
        DVec3::new(
            m[1].y * m[2].z - m[1].z * m[2].y,
            -(m[1].x * m[2].z - m[1].z * m[2].x),
            m[1].x * m[2].y - m[1].y * m[2].x,
        ),
        DVec3::new(
            -(m[0].y * m[2].z - m[0].z * m[2].y),
            m[0].x * m[2].z - m[0].z * m[2].x,
            -(m[0].x * m[2].y - m[0].y * m[2].x),
        ),
        DVec3::new(
            m[0].y * m[1].z - m[0].z * m[1].y,
            -(m[0].x * m[1].z - m[0].z * m[1].x),
            m[0].x * m[1].y - m[0].y * m[1].x,
        ),
    ];
    let det = m[0].x * m[1].y * m[2].z + m[0].y * m[1].z * m[2].x + m[0].z * m[1].x * m[2].y
        - m[0].z * m[1].y * m[2].x
        - m[0].x * m[1].z * m[2].y
        - m[0].y * m[1].x * m[2].z;
    if det.abs() < 1e-10 {
        return None;
    }
    let inv = 1.0 / det;
    for row in &mut out {
        *row *= inv;
    }
    Some(out)
}

/// The distance along the ray to triangle `v`, when it is hit beyond
/// `BEZIER_TOLERANCE` inside the triangle (POV-Ray `intersect_subpatch`).
fn triangle_hit(ray: &Ray, (v, _): &([DVec3; 3], [DVec2; 3])) -> Option<f64> {
    let ib = triangle_basis(v)?;
    let d = ray.direction.dot(ib[2]);
    if d.abs() < BEZIER_EPSILON {
        return None;
    }
    let n = (v[0] - ray.origin).dot(ib[2]);
    let depth = n / d;
    if depth < BEZIER_TOLERANCE {
        return None;
    }
    let p = ray.origin + ray.direction * depth;
    let q = p - v[0];
    let a = q.dot(ib[0]);
    let b = q.dot(ib[1]);
    if a < 0.0 || b < 0.0 || a + b > 1.0 {
        return None;
    }
    Some(depth)
}

/// The unit normal of the patch `cp` at `(u, v)`, `+x` where it is degenerate (POV-Ray
/// `bezier_value`).
fn patch_normal(cp: &Patch, u0: f64, v0: f64) -> DVec3 {
    const C: [f64; 4] = [1.0, 3.0, 3.0, 1.0];
    let mut u = [1.0; 4];
    let mut uu = [1.0; 4];
    let mut v = [1.0; 4];
    let mut vv = [1.0; 4];
    let mut du = [0.0; 4];
    let mut duu = [0.0; 4];
    let mut dv = [0.0; 4];
    let mut dvv = [0.0; 4];
    for i in 1..4 {
        let k = i as f64;
        u[i] = u[i - 1] * u0;
        uu[i] = uu[i - 1] * (1.0 - u0);
        v[i] = v[i - 1] * v0;
        vv[i] = vv[i - 1] * (1.0 - v0);
        du[i] = k * u[i - 1];
        duu[i] = -k * uu[i - 1];
        dv[i] = k * v[i - 1];
        dvv[i] = -k * vv[i - 1];
    }
    let mut du_sum = DVec3::ZERO;
    let mut dv_sum = DVec3::ZERO;
    for i in 0..4 {
        for j in 0..4 {
            let c = C[i] * C[j];
            let ut = u[i] * uu[3 - i];
            let vt = v[j] * vv[3 - j];
            let t = c * vt * (du[i] * uu[3 - i] + u[i] * duu[3 - i]);
            du_sum += t * cp[i][j];
            let t = c * ut * (dv[j] * vv[3 - j] + v[j] * dvv[3 - j]);
            dv_sum += t * cp[i][j];
        }
    }
    let n = du_sum.cross(dv_sum);
    let t = n.dot(n);
    if t > BEZIER_EPSILON * du_sum.dot(du_sum) * dv_sum.dot(dv_sum) {
        n * (1.0 / t.sqrt())
    } else {
        DVec3::X
    }
}

impl Geometry for BicubicPatch {
    /// The tree's triangle hits in tree order (POV-Ray `All_Intersections`).
    fn intersections(&self, ray: &Ray, hit: &mut dyn FnMut(f64, u32)) {
        if !self.nodes.is_empty() {
            self.walk(0, ray, hit);
        }
    }

    /// A patch has no inside (POV-Ray `PATCH_OBJECT`).
    fn inside(&self, _: DVec3) -> bool {
        false
    }

    /// The patch's exact normals at the triangle's corners blended by `p`'s barycentric
    /// weights (POV-Ray `intersect_subpatch`).
    fn normal(&self, p: DVec3, sub: u32) -> DVec3 {
        let Some((w, uv)) = self.weights(p, sub) else {
            return DVec3::X;
        };
        let mut n = DVec3::ZERO;
        for k in 0..3 {
            n += patch_normal(&self.points, uv[k].x, uv[k].y) * w[k];
        }
        let d = n.dot(n);
        if d > BEZIER_EPSILON {
            n * (1.0 / d.sqrt())
        } else {
            DVec3::X
        }
    }

    /// The control points' box (POV-Ray `Compute_BBox`).
    fn bounds(&self) -> Option<Bounds> {
        let mut lo = DVec3::splat(f64::INFINITY);
        let mut hi = DVec3::splat(f64::NEG_INFINITY);
        for row in &self.points {
            for p in row {
                lo = lo.min(*p);
                hi = hi.max(*p);
            }
        }
        Some((lo, hi))
    }

    /// Every control point is moved (POV-Ray `Transform`, `Translate` and `Scale`).
    fn transform(&mut self, t: &Transform, _: &TransformOp) {
        for row in &mut self.points {
            for p in row {
                *p = t.point(*p);
            }
        }
    }

    /// The tree for the final control points.
    fn prepare(&mut self) {
        self.build();
    }

    /// `inverse` changes nothing on a patch (POV-Ray's `Invert` does nothing).
    fn invert(&mut self) -> bool {
        true
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn flat(steps: i32) -> BicubicPatch {
        let mut points = [[DVec3::ZERO; 4]; 4];
        for (i, row) in points.iter_mut().enumerate() {
            for (j, p) in row.iter_mut().enumerate() {
                *p = DVec3::new(i as f64, 0.0, j as f64);
            }
        }
        let uv = [
            DVec2::new(0.0, 0.0),
            DVec2::new(1.0, 0.0),
            DVec2::new(1.0, 1.0),
            DVec2::new(0.0, 1.0),
        ];
        BicubicPatch::new(points, steps, steps, 0.0, uv)
    }

    #[test]
    fn a_flat_patch_is_hit_once_with_its_normal() {
        for steps in [0, 1, 3] {
            let p = flat(steps);
            assert_eq!(p.leaves.len(), 1 << (2 * steps));
            let r = Ray::new(DVec3::new(1.2, 5.0, 0.7), -DVec3::Y);
            let mut hits = Vec::new();
            p.intersections(&r, &mut |t, s| hits.push((t, s)));
            assert_eq!(hits.len(), 1, "{hits:?}");
            assert!((hits[0].0 - 5.0).abs() < 1e-12);
            let n = p.normal(r.at(hits[0].0), hits[0].1);
            assert!((n.y.abs() - 1.0).abs() < 1e-12, "{n}");
            // u runs along x (0..3), v along z.
            let uv = p.uv_at(hits[0].1, r.at(hits[0].0));
            assert!((uv - DVec2::new(0.7 / 3.0, 0.4)).length() < 1e-9, "{uv}");
        }
    }

    #[test]
    fn halving_keeps_the_curve() {
        let (a, b, c, d) = (
            DVec3::ZERO,
            DVec3::X,
            DVec3::new(2.0, 1.0, 0.0),
            DVec3::Y * 3.0,
        );
        let (l, r) = halve(a, b, c, d);
        let mid = 0.125 * (a + 3.0 * b + 3.0 * c + d);
        assert!((l[3] - mid).length() < 1e-12 && r[0] == l[3]);
    }
}
