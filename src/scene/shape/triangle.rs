//! Triangles as POV-Ray intersects them: a plane test with the unit face normal, then
//! 2-D edge tests after dropping the normal's dominant axis, with the first two corners
//! swapped at set-up so that the edge tests have a fixed sign. Shared by the standalone
//! `triangle`/`smooth_triangle` and by meshes.

use glam::DVec3;

use super::{Bounds, Geometry};
use crate::scene::geometry::{DEPTH_TOLERANCE, EPSILON, MAX_DISTANCE, Ray};
use crate::scene::transform::Transform;
use crate::sdl::ast::TransformOp;

/// Index (0 = x, 1 = y, 2 = z) of the largest of three magnitudes, ties resolved as
/// POV-Ray: `x > y ? (x > z ? X : Z) : (y > z ? Y : Z)`.
pub fn dominant_axis(v: DVec3) -> usize {
    let (x, y, z) = (v.x.abs(), v.y.abs(), v.z.abs());
    if x > y {
        if x > z { 0 } else { 2 }
    } else if y > z {
        1
    } else {
        2
    }
}

/// The two axes kept by the edge test when `axis` is dropped.
fn plane_axes(axis: usize) -> (usize, usize) {
    match axis {
        0 => (1, 2),
        1 => (0, 2),
        _ => (0, 1),
    }
}

/// Unit face normal `normalize((P1 − P2) × (P3 − P2))`; `None` for a zero-area triangle.
pub fn face_normal(p1: DVec3, p2: DVec3, p3: DVec3) -> Option<DVec3> {
    let n = (p1 - p2).cross(p3 - p2);
    let len = n.length();
    (len != 0.0).then(|| n / len)
}

/// Whether POV-Ray swaps the first two corners so that the edge tests below hold for
/// points inside: `(P2a − P3a)(P2b − P1b) < (P2b − P3b)(P2a − P1a)` on the kept axes.
pub fn needs_swap(p1: DVec3, p2: DVec3, p3: DVec3, axis: usize) -> bool {
    let (a, b) = plane_axes(axis);
    (p2[a] - p3[a]) * (p2[b] - p1[b]) < (p2[b] - p3[b]) * (p2[a] - p1[a])
}

/// Distance along `ray` to the plane `n·P + distance = 0`, if within POV-Ray's limits
/// (`|n·D| ≥ ε`, `DEPTH_TOLERANCE ≤ t ≤ MAX_DISTANCE`).
#[inline]
pub fn plane_depth(normal: DVec3, distance: f64, ray: &Ray) -> Option<f64> {
    let ndd = normal.dot(ray.direction);
    if ndd.abs() < EPSILON {
        return None;
    }
    let t = -(distance + normal.dot(ray.origin)) / ndd;
    (DEPTH_TOLERANCE..=MAX_DISTANCE).contains(&t).then_some(t)
}

/// The edge tests at plane point `(s, t)` (coordinates on the kept axes); edges count as
/// inside.
#[inline]
pub fn inside(p1: DVec3, p2: DVec3, p3: DVec3, axis: usize, s: f64, t: f64) -> bool {
    let (a, b) = plane_axes(axis);
    !((p2[a] - s) * (p2[b] - p1[b]) < (p2[b] - t) * (p2[a] - p1[a])
        || (p3[a] - s) * (p3[b] - p2[b]) < (p3[b] - t) * (p3[a] - p2[a])
        || (p1[a] - s) * (p1[b] - p3[b]) < (p1[b] - t) * (p1[a] - p3[a]))
}

/// Full triangle test: plane depth then edge tests at the hit.
#[inline]
pub fn intersect(
    p: [DVec3; 3],
    normal: DVec3,
    distance: f64,
    axis: usize,
    ray: &Ray,
) -> Option<f64> {
    let depth = plane_depth(normal, distance, ray)?;
    let (a, b) = plane_axes(axis);
    let s = ray.origin[a] + depth * ray.direction[a];
    let t = ray.origin[b] + depth * ray.direction[b];
    inside(p[0], p[1], p[2], axis, s, t).then_some(depth)
}

/// Constants of the normal interpolation: `perp` (scaled so that `(P − P1)·perp` is the
/// fraction `u` of the way from P1 to the opposite edge) and the axis used to locate the
/// point along P2→P3.
pub fn smooth_setup(p1: DVec3, p2: DVec3, p3: DVec3) -> (DVec3, usize) {
    let (perp, to_p1, v_axis) = perp_direction(p1, p2, p3);
    let denominator = to_p1.dot(perp);
    (perp / -denominator, v_axis)
}

/// The unit vector from edge P2–P3 towards P1, perpendicular to that edge, with `P1 − P3`
/// and the axis along which P2→P3 varies most: the parts of [`smooth_setup`] shared with
/// meshes (which store the unit vector in single precision before dividing).
pub fn perp_direction(p1: DVec3, p2: DVec3, p3: DVec3) -> (DVec3, DVec3, usize) {
    let v_axis = dominant_axis(p3 - p2);
    let along = (p2 - p3).normalize();
    let to_p1 = p1 - p3;
    let proj = to_p1.dot(along);
    ((along * proj - to_p1).normalize(), to_p1, v_axis)
}

/// POV-Ray's interpolated normal at point `pi`: `u = (PI − P1)·perp`; if `u < ε` the normal
/// is N1; else `v = ((PI − P1)[axis]/u + P1[axis] − P2[axis]) / (P3[axis] − P2[axis])` and
/// `N = N1 + u·(N2 − N1 + v·(N3 − N2))` (not normalised here). This is the barycentric
/// interpolation of the three normals.
#[inline]
pub fn interpolate_normal(
    p: [DVec3; 3],
    n: [DVec3; 3],
    perp: DVec3,
    v_axis: usize,
    pi: DVec3,
) -> DVec3 {
    let d = pi - p[0];
    let u = d.dot(perp);
    if u < EPSILON {
        return n[0];
    }
    let v = (d[v_axis] / u + p[0][v_axis] - p[1][v_axis]) / (p[2][v_axis] - p[1][v_axis]);
    n[0] + u * (n[1] - n[0] + v * (n[2] - n[1]))
}

/// A standalone `triangle` or `smooth_triangle`, in world space.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Triangle {
    /// Corners (after POV-Ray's swap of the first two).
    pub points: [DVec3; 3],
    /// Unit face normal.
    pub normal: DVec3,
    /// Plane constant (`normal·P + distance = 0`).
    pub distance: f64,
    /// Axis dropped by the edge test.
    pub axis: usize,
    /// For a `smooth_triangle`: vertex normals, `perp` and the interpolation axis.
    pub smooth: Option<SmoothData>,
    /// The corners and vertex normals in the order written (transformed), from which the
    /// rest is made again after each transform.
    pub given: ([DVec3; 3], Option<[DVec3; 3]>),
}

/// The per-vertex part of a `smooth_triangle`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SmoothData {
    /// Vertex normals (in the same order as the corners).
    pub normals: [DVec3; 3],
    /// See [`smooth_setup`].
    pub perp: DVec3,
    /// See [`smooth_setup`].
    pub v_axis: usize,
}

/// Why a triangle cannot be rendered.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Degenerate {
    /// The corners are collinear.
    ZeroArea,
    /// A `smooth_triangle` whose vertex normals do not all lie on one side of the face.
    NormalsDisagree,
}

impl Triangle {
    /// Builds a triangle from its corners and, for a smooth one, its vertex normals (as
    /// transformed, not necessarily unit).
    pub fn new(points: [DVec3; 3], normals: Option<[DVec3; 3]>) -> Result<Triangle, Degenerate> {
        let given = (points, normals);
        let [mut p1, mut p2, p3] = points;
        let normal = face_normal(p1, p2, p3).ok_or(Degenerate::ZeroArea)?;
        let distance = -normal.dot(p1);
        let axis = dominant_axis(normal);
        let mut ns = normals;
        if needs_swap(p1, p2, p3, axis) {
            std::mem::swap(&mut p1, &mut p2);
            if let Some(n) = ns.as_mut() {
                n.swap(0, 1);
            }
        }
        let smooth = match ns {
            None => None,
            Some(n) => {
                let (perp, v_axis) = smooth_setup(p1, p2, p3);
                // A smooth triangle whose normals are not all on one side of the face is
                // never hit, as in POV-Ray.
                let d = n.map(|v| normal.dot(v));
                let same_side = d.iter().all(|&x| x > 0.0) || d.iter().all(|&x| x < 0.0);
                if !same_side {
                    return Err(Degenerate::NormalsDisagree);
                }
                Some(SmoothData {
                    normals: n,
                    perp,
                    v_axis,
                })
            }
        };
        Ok(Triangle {
            points: [p1, p2, p3],
            normal,
            distance,
            axis,
            smooth,
            given,
        })
    }

    /// Applies a transform to the corners (and normals, by the inverse transpose) as
    /// POV-Ray does for standalone triangles, which keep world-space corners.
    pub fn transform_vertices(
        points: &mut [DVec3; 3],
        normals: &mut Option<[DVec3; 3]>,
        t: &Transform,
        scale: Option<DVec3>,
    ) {
        for p in points.iter_mut() {
            *p = t.point(*p);
        }
        if let Some(ns) = normals.as_mut() {
            for n in ns.iter_mut() {
                *n = match scale {
                    // A scale divides the normals and renormalises them.
                    Some(s) => (*n / s).normalize(),
                    None => t.normal(*n),
                };
            }
        }
    }

    /// Nearest hit beyond `t_min`.
    #[inline]
    pub fn intersect(&self, ray: &Ray, t_min: f64) -> Option<f64> {
        intersect(self.points, self.normal, self.distance, self.axis, ray).filter(|&t| t > t_min)
    }

    /// Unit normal at world point `p`: the face normal, or the interpolated one.
    pub fn normal_at(&self, p: DVec3) -> DVec3 {
        match &self.smooth {
            None => self.normal,
            Some(s) => interpolate_normal(self.points, s.normals, s.perp, s.v_axis, p).normalize(),
        }
    }
}

impl Geometry for Triangle {
    #[inline]
    fn intersections(&self, ray: &Ray, hit: &mut dyn FnMut(f64, u32)) {
        if let Some(t) = intersect(self.points, self.normal, self.distance, self.axis, ray) {
            hit(t, 0);
        }
    }

    /// A triangle has no inside (POV-Ray `Triangle::Inside` is always false).
    fn inside(&self, _: DVec3) -> bool {
        false
    }

    fn normal(&self, p: DVec3, _: u32) -> DVec3 {
        self.normal_at(p)
    }

    fn bounds(&self) -> Option<Bounds> {
        let [a, b, c] = self.points;
        Some((a.min(b).min(c), a.max(b).max(c)))
    }

    /// POV-Ray keeps a standalone triangle's corners in world space: every transform
    /// moves them (and the vertex normals), and the plane and edge data are made again.
    fn transform(&mut self, t: &Transform, op: &TransformOp) {
        let (mut points, mut normals) = self.given;
        let scale = match op {
            TransformOp::Scale(s) => Some(*s),
            _ => None,
        };
        Triangle::transform_vertices(&mut points, &mut normals, t, scale);
        if let Ok(moved) = Triangle::new(points, normals) {
            *self = moved;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn hit_inside_and_miss_outside() {
        let t = Triangle::new([DVec3::ZERO, DVec3::X, DVec3::Y], None).unwrap();
        let down = |x: f64, y: f64| Ray::new(DVec3::new(x, y, -1.0), DVec3::Z);
        assert_eq!(t.intersect(&down(0.2, 0.2), 1e-4), Some(1.0));
        assert_eq!(t.intersect(&down(0.6, 0.6), 1e-4), None);
        assert_eq!(t.intersect(&down(-0.1, 0.2), 1e-4), None);
        // Edges count as inside.
        assert_eq!(t.intersect(&down(0.5, 0.0), 1e-4), Some(1.0));
        // Parallel rays miss.
        let r = Ray::new(DVec3::new(0.2, 0.2, -1.0), DVec3::X);
        assert_eq!(t.intersect(&r, 1e-4), None);
    }

    #[test]
    fn winding_does_not_matter() {
        let t = Triangle::new([DVec3::ZERO, DVec3::Y, DVec3::X], None).unwrap();
        let r = Ray::new(DVec3::new(0.2, 0.2, 1.0), DVec3::NEG_Z);
        assert_eq!(t.intersect(&r, 1e-4), Some(1.0));
    }

    #[test]
    fn smooth_normal_is_barycentric() {
        let n = [
            DVec3::Z,
            DVec3::new(1.0, 0.0, 1.0).normalize(),
            DVec3::new(0.0, 1.0, 1.0).normalize(),
        ];
        let p = [DVec3::ZERO, DVec3::X, DVec3::Y];
        let t = Triangle::new(p, Some(n)).unwrap();
        // At each corner: that corner's normal.
        for i in 0..3 {
            let got = t.normal_at(p[i]);
            assert!((got - n[i]).length() < 1e-12, "corner {i}: {got}");
        }
        // At the centroid: the normalised mean.
        let c = (p[0] + p[1] + p[2]) / 3.0;
        let want = ((n[0] + n[1] + n[2]) / 3.0).normalize();
        assert!((t.normal_at(c) - want).length() < 1e-12);
    }

    #[test]
    fn degenerate_cases() {
        assert_eq!(
            Triangle::new([DVec3::ZERO, DVec3::X, DVec3::X * 2.0], None),
            Err(Degenerate::ZeroArea)
        );
        let n = [DVec3::Z, DVec3::Z, DVec3::NEG_Z];
        assert_eq!(
            Triangle::new([DVec3::ZERO, DVec3::X, DVec3::Y], Some(n)),
            Err(Degenerate::NormalsDisagree)
        );
    }
}
