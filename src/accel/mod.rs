//! The acceleration stage: an obvhs BVH over every object's bounding box.
//!
//! obvhs traverses in single precision; the exact tests run in double precision in the
//! callbacks, which keep the true nearest distance themselves and give obvhs a slightly
//! enlarged distance, so that rounding in the f32 box tests can never cull a closer hit.

use std::time::Duration;

use glam::{DVec3, Vec3A};
use obvhs::{
    Boundable, BvhBuildParams,
    aabb::Aabb,
    bvh2::{Bvh2, builder::build_bvh2},
    ray::{Ray as BvhRay, RayHit},
};

use crate::scene::Object;
use crate::scene::geometry::Ray;

/// One primitive's bounds, as obvhs wants them.
struct PrimitiveBounds(Aabb);

impl Boundable for PrimitiveBounds {
    fn aabb(&self) -> Aabb {
        self.0
    }
}

/// Widens a double-precision box to the enclosing single-precision box.
fn f32_bounds(min: DVec3, max: DVec3) -> Aabb {
    let down = |x: f64| {
        let f = x as f32;
        if f as f64 > x { f.next_down() } else { f }.max(-f32::MAX)
    };
    let up = |x: f64| {
        let f = x as f32;
        if (f as f64) < x { f.next_up() } else { f }.min(f32::MAX)
    };
    Aabb::new(
        Vec3A::new(down(min.x), down(min.y), down(min.z)),
        Vec3A::new(up(max.x), up(max.y), up(max.z)),
    )
}

/// A distance obvhs may prune beyond without losing the hit at `t`.
fn prune_distance(t: f64) -> f32 {
    (t * (1.0 + 1e-4) + 1e-4) as f32
}

/// A BVH over the scene's objects.
pub struct Aggregate {
    bvh: Option<Bvh2>,
}

impl Aggregate {
    /// Builds the BVH over `objects` (nothing to build for an empty scene).
    pub fn build(objects: &[Object]) -> Aggregate {
        if objects.is_empty() {
            return Aggregate { bvh: None };
        }
        let prims: Vec<PrimitiveBounds> = objects
            .iter()
            .map(|o| {
                let (min, max) = o.shape.bounds();
                PrimitiveBounds(f32_bounds(min, max))
            })
            .collect();
        let bvh = build_bvh2(
            &prims,
            BvhBuildParams::medium_build(),
            &mut Duration::default(),
        );
        Aggregate { bvh: Some(bvh) }
    }

    fn bvh_ray(ray: &Ray) -> BvhRay {
        BvhRay::new_inf(ray.origin.as_vec3a(), ray.direction.as_vec3a())
    }

    /// Nearest hit with distance in `(t_min, t_max)` among objects accepted by `filter`:
    /// `(object index, distance)`.
    pub fn closest(
        &self,
        objects: &[Object],
        ray: &Ray,
        t_min: f64,
        t_max: f64,
        filter: impl Fn(usize) -> bool,
    ) -> Option<(usize, f64)> {
        let bvh = self.bvh.as_ref()?;
        let mut best: Option<(usize, f64)> = None;
        let mut hit = RayHit::none();
        bvh.ray_traverse(Self::bvh_ray(ray), &mut hit, |_, id| {
            let index = bvh.primitive_indices[id] as usize;
            if !filter(index) {
                return f32::INFINITY;
            }
            match objects[index].shape.intersect(ray, t_min) {
                Some(t) if t < t_max && best.is_none_or(|(_, b)| t < b) => {
                    best = Some((index, t));
                    prune_distance(t)
                }
                _ => f32::INFINITY,
            }
        });
        best
    }

    /// True when any object accepted by `filter` is hit with distance in `(t_min, t_max)`;
    /// stops at the first one found.
    pub fn any(
        &self,
        objects: &[Object],
        ray: &Ray,
        t_min: f64,
        t_max: f64,
        filter: impl Fn(usize) -> bool,
    ) -> bool {
        let Some(bvh) = self.bvh.as_ref() else {
            return false;
        };
        !bvh.ray_traverse_miss(Self::bvh_ray(ray), |_, id| {
            let index = bvh.primitive_indices[id] as usize;
            if !filter(index) {
                return f32::INFINITY;
            }
            match objects[index].shape.intersect(ray, t_min) {
                Some(t) if t < t_max => 0.0,
                _ => f32::INFINITY,
            }
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scene::shape::{Shape, Sphere};
    use crate::scene::texture::Texture;

    fn ball(x: f64, r: f64) -> Object {
        Object {
            shape: Shape::Sphere(Sphere::new(DVec3::new(x, 0.0, 0.0), r)),
            texture: Texture::default(),
            no_shadow: false,
        }
    }

    #[test]
    fn closest_matches_brute_force() {
        let objects: Vec<Object> = (0..50).map(|i| ball(i as f64 * 0.7, 0.5)).collect();
        let agg = Aggregate::build(&objects);
        for k in 0..40 {
            let origin = DVec3::new(-3.0 + k as f64, 0.2, -10.0);
            let dir = (DVec3::new(k as f64 * 0.3, 0.0, 0.0) - origin).normalize();
            let ray = Ray::new(origin, dir);
            let brute = objects
                .iter()
                .enumerate()
                .filter_map(|(i, o)| o.shape.intersect(&ray, 1e-4).map(|t| (i, t)))
                .min_by(|a, b| a.1.total_cmp(&b.1));
            let got = agg.closest(&objects, &ray, 1e-4, f64::INFINITY, |_| true);
            assert_eq!(got, brute, "ray {k}");
        }
    }

    #[test]
    fn any_respects_range_and_filter() {
        let objects = vec![ball(0.0, 1.0)];
        let agg = Aggregate::build(&objects);
        let ray = Ray::new(DVec3::new(0.0, 0.0, -5.0), DVec3::Z);
        assert!(agg.any(&objects, &ray, 1e-3, 10.0, |_| true));
        assert!(!agg.any(&objects, &ray, 1e-3, 3.0, |_| true));
        assert!(!agg.any(&objects, &ray, 1e-3, 10.0, |_| false));
        let empty = Aggregate::build(&[]);
        assert!(!empty.any(&[], &ray, 1e-3, 10.0, |_| true));
    }
}
