//! `sphere { <centre>, radius }` (POV-Ray `spheres.cpp`).

use glam::DVec3;

use super::{Bounds, Geometry};
use crate::scene::geometry::{DEPTH_TOLERANCE, EPSILON, MAX_DISTANCE, Pyramid, Ray};
use crate::scene::transform::Transform;
use crate::sdl::ast::TransformOp;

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

impl Sphere {
    /// A plain sphere.
    pub fn new(center: DVec3, radius: f64) -> Self {
        Sphere {
            center,
            radius,
            transform: None,
        }
    }

    /// Both roots of the ray with the sphere in its own space (POV-Ray
    /// `Sphere::Intersect`): `oc = C − O`, `tca = oc·D`; none if the origin is outside
    /// (`|oc|² ≥ r²`) and `tca < ε`; `h² = r² − |oc|² + tca²` must exceed ε; the roots are
    /// `tca ∓ √h²`.
    #[inline]
    fn roots(&self, o: DVec3, d: DVec3) -> Option<[f64; 2]> {
        sphere_roots(self.center, self.radius, o, d)
    }

    /// `ray` in the sphere's own space: origin, unit direction, and the length `len` of
    /// the moved direction before it was made unit (a distance there is `len` times the
    /// world distance); the ray itself for a plain sphere.
    #[inline]
    fn local_ray(&self, ray: &Ray) -> (DVec3, DVec3, f64) {
        match &self.transform {
            None => (ray.origin, ray.direction, 1.0),
            Some(tr) => {
                let d = tr.inverse_vector(ray.direction);
                let len = d.length();
                (tr.inverse_point(ray.origin), d * (1.0 / len), len)
            }
        }
    }

    /// Nearest intersection distance in `(t_min, ∞)` along `ray`, if any.
    pub fn intersect(&self, ray: &Ray, t_min: f64) -> Option<f64> {
        self.nearest(ray, t_min, f64::INFINITY).map(|(t, _)| t)
    }
}

/// Both roots of the ray `o + t·d` with the sphere of `center` and `radius` (POV-Ray
/// `Sphere::Intersect`, described at [`Sphere`]'s own use of it); shared with the
/// isosurface's container.
#[inline]
pub(crate) fn sphere_roots(center: DVec3, radius: f64, o: DVec3, d: DVec3) -> Option<[f64; 2]> {
    let oc = center - o;
    let oc2 = oc.dot(oc);
    let tca = oc.dot(d);
    let r2 = radius * radius;
    if oc2 >= r2 && tca < EPSILON {
        return None;
    }
    let h2 = r2 - oc2 + tca * tca;
    if h2 <= EPSILON {
        return None;
    }
    let h = h2.sqrt();
    Some([tca - h, tca + h])
}

impl Geometry for Sphere {
    /// Each root counts when `DEPTH_TOLERANCE < t < MAX_DISTANCE` in the sphere's own space;
    /// an ellipsoid is intersected with the renormalised object-space direction and its
    /// distances divided by that direction's length (POV-Ray `All_Intersections`).
    #[inline]
    fn intersections(&self, ray: &Ray, hit: &mut dyn FnMut(f64, u32)) {
        let (o, d, len) = self.local_ray(ray);
        if let Some(roots) = self.roots(o, d) {
            for t in roots {
                if t > DEPTH_TOLERANCE && t < MAX_DISTANCE {
                    hit(t / len, 0);
                }
            }
        }
    }

    #[inline]
    fn nearest(&self, ray: &Ray, t_min: f64, limit: f64) -> Option<(f64, u32)> {
        let (o, d, len) = self.local_ray(ray);
        self.roots(o, d)?
            .into_iter()
            .filter(|&t| t > DEPTH_TOLERANCE && t < MAX_DISTANCE)
            .map(|t| t / len)
            .find(|&t| t > t_min && t < limit)
            .map(|t| (t, 0))
    }

    /// For a plain sphere, the roots of `|C − O − t·D|² = r²` with `r²` grown by
    /// [`super::SPAN_MARGIN`] of the magnitudes the inside test sums, and then grown again
    /// along the ray; an ellipsoid does not say.
    #[inline]
    fn span(&self, ray: &Ray) -> Option<(f64, f64)> {
        if self.transform.is_some() {
            return None;
        }
        let oc = self.center - ray.origin;
        let oc2 = oc.dot(oc);
        let tca = oc.dot(ray.direction);
        let r2 = self.radius * self.radius;
        let h2 = r2 - oc2 + tca * tca + super::SPAN_MARGIN * (1.0 + r2 + oc2);
        if h2 < 0.0 {
            return Some((f64::INFINITY, f64::NEG_INFINITY));
        }
        let h = h2.sqrt() + super::SPAN_MARGIN * (1.0 + tca.abs());
        Some((tca - h, tca + h))
    }

    /// The ball lies wholly outside one of the pyramid's faces. Only a plain sphere
    /// says.
    fn misses_pyramid(&self, pyramid: &Pyramid) -> bool {
        self.transform.is_none()
            && pyramid.faces.iter().any(|&(n, reach)| {
                n.dot(self.center - pyramid.apex) > reach + self.radius + pyramid.margin
            })
    }

    /// `|C − P|² < r²` (in the sphere's own space for an ellipsoid).
    fn inside(&self, p: DVec3) -> bool {
        let q = self.transform.as_ref().map_or(p, |t| t.inverse_point(p));
        let oc = self.center - q;
        oc.dot(oc) < self.radius * self.radius
    }

    /// Unit surface normal at world point `p` (pointing outwards).
    fn normal(&self, p: DVec3, _: u32) -> DVec3 {
        match &self.transform {
            None => (p - self.center) / self.radius,
            Some(tr) => {
                let po = tr.inverse_point(p);
                tr.normal((po - self.center) / self.radius).normalize()
            }
        }
    }

    fn bounds(&self) -> Option<Bounds> {
        let r = DVec3::splat(self.radius);
        Some(match &self.transform {
            None => (self.center - r, self.center + r),
            Some(tr) => tr.bounds(self.center - r, self.center + r),
        })
    }

    /// Translation, rotation and uniform scale move the centre and radius directly
    /// (POV-Ray `Sphere::Translate`, `Rotate`, `Scale`); anything else turns the sphere
    /// into an ellipsoid that keeps the matrix.
    fn transform(&mut self, t: &Transform, op: &TransformOp) {
        if let Some(existing) = self.transform.as_mut() {
            *existing = existing.then(t);
            return;
        }
        match *op {
            TransformOp::Translate(_) | TransformOp::Rotate(_) => {
                self.center = t.point(self.center);
            }
            TransformOp::Scale(s) if s.x == s.y && s.y == s.z => {
                self.center = t.point(self.center);
                self.radius *= s.x.abs();
            }
            _ => self.transform = Some(*t),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn unit_sphere_from_outside_and_inside() {
        let s = Sphere::new(DVec3::ZERO, 1.0);
        let r = Ray::new(DVec3::new(0.0, 0.0, -3.0), DVec3::Z);
        assert_eq!(s.intersect(&r, 1e-4), Some(2.0));
        assert_eq!(
            super::super::Shape::Sphere(s).nearest(&r, 1e-4, f64::INFINITY),
            Some((2.0, 0))
        );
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
        let op = TransformOp::Scale(DVec3::new(2.0, 1.0, 1.0));
        s.transform(&Transform::from_op(&op), &op);
        let r = Ray::new(DVec3::new(-5.0, 0.0, 0.0), DVec3::X);
        let hit = s.intersect(&r, 1e-4).unwrap();
        assert!((hit - 3.0).abs() < 1e-12);
        let n = s.normal(r.at(hit), 0);
        assert!((n - DVec3::NEG_X).length() < 1e-12);
        // Along y the ellipsoid keeps radius 1.
        let r = Ray::new(DVec3::new(0.0, -5.0, 0.0), DVec3::Y);
        assert!((s.intersect(&r, 1e-4).unwrap() - 4.0).abs() < 1e-12);
    }

    #[test]
    fn uniform_scale_and_translate_keep_a_sphere() {
        let mut s = Sphere::new(DVec3::X, 1.0);
        let op = TransformOp::Scale(DVec3::splat(2.0));
        s.transform(&Transform::from_op(&op), &op);
        let op = TransformOp::Translate(DVec3::Y);
        s.transform(&Transform::from_op(&op), &op);
        assert_eq!(s.transform, None);
        assert_eq!(s.center, DVec3::new(2.0, 1.0, 0.0));
        assert_eq!(s.radius, 2.0);
    }
}
