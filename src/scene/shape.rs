//! Geometric primitives and their ray intersection tests, after POV-Ray's.

use glam::DVec3;

use super::geometry::{DEPTH_TOLERANCE, EPSILON, MAX_DISTANCE, Ray};
use super::mesh::Mesh;
use super::transform::Transform;
use super::triangle::Triangle;

/// A sphere; once transformed by a non-uniform scale it becomes an ellipsoid, kept as the
/// original sphere plus a transform.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Sphere {
    /// Centre (in object space when `transform` is set).
    pub center: DVec3,
    /// Radius (in object space when `transform` is set).
    pub radius: f64,
    /// Object → world transform of an ellipsoid; `None` for a plain sphere.
    pub transform: Option<Transform>,
}

/// The primitives povrs can render.
#[derive(Debug, Clone, PartialEq)]
pub enum Shape {
    /// `sphere { }`
    Sphere(Sphere),
    /// `triangle { }` or `smooth_triangle { }`
    Triangle(Triangle),
    /// `mesh { }` or `mesh2 { }`
    Mesh(Box<Mesh>),
}

impl Sphere {
    /// A plain sphere.
    pub fn new(center: DVec3, radius: f64) -> Self {
        Sphere {
            center,
            radius,
            transform: None,
        }
    }

    /// Applies a transform as POV-Ray does: translation, rotation and uniform scale move
    /// the centre and radius directly; anything else turns the sphere into an ellipsoid.
    pub fn transform(&mut self, t: &Transform, kind: TransformKind) {
        match (self.transform.as_mut(), kind) {
            (None, TransformKind::Translate | TransformKind::Rotate) => {
                self.center = t.point(self.center);
            }
            (None, TransformKind::UniformScale(s)) => {
                self.center = t.point(self.center);
                self.radius *= s.abs();
            }
            (None, TransformKind::Other) => self.transform = Some(*t),
            (Some(existing), _) => *existing = existing.then(t),
        }
    }

    /// Nearest intersection distance in `(t_min, ∞)` along `ray`, if any.
    ///
    /// Sphere test (POV-Ray `Sphere::Intersect`): `oc = C − O`, `tca = oc·D`; no hit if the
    /// origin is outside (`|oc|² ≥ r²`) and `tca < ε`; `h² = r² − |oc|² + tca²` must exceed
    /// ε; both roots `tca ∓ √h²` count when `DEPTH_TOLERANCE < t < MAX_DISTANCE`.
    pub fn intersect(&self, ray: &Ray, t_min: f64) -> Option<f64> {
        match &self.transform {
            None => nearest_root(self.center, self.radius, ray.origin, ray.direction, t_min),
            Some(tr) => {
                // Ellipsoid: intersect in object space with a renormalised direction and
                // convert the distance back (t_world = t_object / |D_object|).
                let o = tr.inverse_point(ray.origin);
                let d = tr.inverse_vector(ray.direction);
                let len = d.length();
                let d = d / len;
                let t = nearest_root_any(self.center, self.radius, o, d, |t| t / len > t_min)?;
                Some(t / len)
            }
        }
    }

    /// Unit surface normal at world point `p` (pointing outwards).
    pub fn normal(&self, p: DVec3) -> DVec3 {
        match &self.transform {
            None => (p - self.center) / self.radius,
            Some(tr) => {
                let po = tr.inverse_point(p);
                tr.normal((po - self.center) / self.radius).normalize()
            }
        }
    }

    /// Axis-aligned world bounds.
    pub fn bounds(&self) -> (DVec3, DVec3) {
        let r = DVec3::splat(self.radius);
        match &self.transform {
            None => (self.center - r, self.center + r),
            Some(tr) => tr.bounds(self.center - r, self.center + r),
        }
    }
}

/// How a transform acts, so that a sphere can stay a sphere when POV-Ray keeps it one.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum TransformKind {
    /// `translate`
    Translate,
    /// `rotate`
    Rotate,
    /// `scale` by the same factor on every axis.
    UniformScale(f64),
    /// Any other transform.
    Other,
}

fn nearest_root(c: DVec3, r: f64, o: DVec3, d: DVec3, t_min: f64) -> Option<f64> {
    nearest_root_any(c, r, o, d, |t| t > t_min)
}

fn nearest_root_any(
    c: DVec3,
    r: f64,
    o: DVec3,
    d: DVec3,
    accept: impl Fn(f64) -> bool,
) -> Option<f64> {
    let oc = c - o;
    let oc2 = oc.dot(oc);
    let tca = oc.dot(d);
    let r2 = r * r;
    if oc2 >= r2 && tca < EPSILON {
        return None;
    }
    let h2 = r2 - oc2 + tca * tca;
    if h2 <= EPSILON {
        return None;
    }
    let h = h2.sqrt();
    [tca - h, tca + h]
        .into_iter()
        .find(|&t| t > DEPTH_TOLERANCE && t < MAX_DISTANCE && accept(t))
}

impl Shape {
    /// Nearest intersection beyond `t_min`: distance and, for a mesh, the triangle index.
    /// Meshes are tested triangle by triangle here; rendering goes through the BVH in
    /// [`crate::accel`] instead.
    pub fn intersect(&self, ray: &Ray, t_min: f64) -> Option<(f64, u32)> {
        match self {
            Shape::Sphere(s) => s.intersect(ray, t_min).map(|t| (t, 0)),
            Shape::Triangle(t) => t.intersect(ray, t_min).map(|d| (d, 0)),
            Shape::Mesh(m) => {
                let (local, len) = m.local_ray(ray);
                (0..m.triangles.len())
                    .filter_map(|i| {
                        m.intersect_triangle(i, &local)
                            .map(|t| (t / len, i as u32))
                            .filter(|(t, _)| *t > t_min)
                    })
                    .min_by(|a, b| a.0.total_cmp(&b.0))
            }
        }
    }

    /// Unit normal at surface point `p` of part `sub` (the triangle of a mesh), before it
    /// is turned to face the ray.
    pub fn normal(&self, p: DVec3, sub: u32) -> DVec3 {
        match self {
            Shape::Sphere(s) => s.normal(p),
            Shape::Triangle(t) => t.normal_at(p),
            Shape::Mesh(m) => m.normal_at(sub as usize, p),
        }
    }

    /// World-space bounding box (min, max).
    pub fn bounds(&self) -> (DVec3, DVec3) {
        match self {
            Shape::Sphere(s) => s.bounds(),
            Shape::Triangle(t) => t.bounds(),
            Shape::Mesh(m) => m.bounds(),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sdl::ast::TransformOp;

    #[test]
    fn unit_sphere_from_outside_and_inside() {
        let s = Sphere::new(DVec3::ZERO, 1.0);
        let r = Ray::new(DVec3::new(0.0, 0.0, -3.0), DVec3::Z);
        assert_eq!(s.intersect(&r, 1e-4), Some(2.0));
        assert_eq!(Shape::Sphere(s).intersect(&r, 1e-4), Some((2.0, 0)));
        let r = Ray::new(DVec3::ZERO, DVec3::Z);
        assert_eq!(s.intersect(&r, 1e-4), Some(1.0));
        let r = Ray::new(DVec3::new(0.0, 2.0, -3.0), DVec3::Z);
        assert_eq!(s.intersect(&r, 1e-4), None);
        // Behind the ray.
        let r = Ray::new(DVec3::new(0.0, 0.0, 3.0), DVec3::Z);
        assert_eq!(s.intersect(&r, 1e-4), None);
    }

    #[test]
    fn ellipsoid_distance_is_in_world_units() {
        let mut s = Sphere::new(DVec3::ZERO, 1.0);
        let t = Transform::from_op(&TransformOp::Scale(DVec3::new(2.0, 1.0, 1.0)));
        s.transform(&t, TransformKind::Other);
        let r = Ray::new(DVec3::new(-5.0, 0.0, 0.0), DVec3::X);
        let hit = s.intersect(&r, 1e-4).unwrap();
        assert!((hit - 3.0).abs() < 1e-12);
        let n = s.normal(r.at(hit));
        assert!((n - DVec3::NEG_X).length() < 1e-12);
        // Along y the ellipsoid keeps radius 1.
        let r = Ray::new(DVec3::new(0.0, -5.0, 0.0), DVec3::Y);
        assert!((s.intersect(&r, 1e-4).unwrap() - 4.0).abs() < 1e-12);
    }

    #[test]
    fn uniform_scale_and_translate_keep_a_sphere() {
        let mut s = Sphere::new(DVec3::X, 1.0);
        let t = Transform::from_op(&TransformOp::Scale(DVec3::splat(2.0)));
        s.transform(&t, TransformKind::UniformScale(2.0));
        let t = Transform::from_op(&TransformOp::Translate(DVec3::Y));
        s.transform(&t, TransformKind::Translate);
        assert_eq!(s.transform, None);
        assert_eq!(s.center, DVec3::new(2.0, 1.0, 0.0));
        assert_eq!(s.radius, 2.0);
    }
}
