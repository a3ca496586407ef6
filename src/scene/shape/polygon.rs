//! `polygon { n, <p1>, … }` (POV-Ray `polygon.cpp`): flat polygons, several sub-polygons
//! each closed by repeating its first point, projected into a plane of their own and hit
//! by the even-odd rule (a crossing-number test along `+u`).

use glam::{DMat4, DVec2, DVec3, DVec4};

use super::{Bounds, Geometry};
use crate::scene::geometry::{DEPTH_TOLERANCE, EPSILON, MAX_DISTANCE, Ray};
use crate::scene::transform::Transform;
use crate::sdl::ast::TransformOp;

/// POV-Ray's `ZERO_TOLERANCE` of `polygon.cpp`: a ray this parallel to the plane misses,
/// and a point this far off the plane makes the polygon degenerate.
const ZERO_TOLERANCE: f64 = 1e-10;
/// POV-Ray's `SMALL_TOLERANCE`: the least thickness of the bounding box per axis.
const SMALL_TOLERANCE: f64 = 1e-3;

/// A polygon in the `z = 0` plane of its own space.
#[derive(Debug, Clone, PartialEq)]
pub struct Polygon {
    /// The points in polygon space (`u`, `v`), sub-polygons closed by repeating their
    /// first point exactly.
    pub points: Vec<DVec2>,
    /// Polygon space → world.
    pub transform: Transform,
    /// World-space unit normal.
    pub normal: DVec3,
    /// Co-linear or not co-planar points: never hit (POV-Ray's `DEGENERATE_FLAG`).
    pub degenerate: bool,
    /// World bounds of the points as written, for a degenerate polygon (whose own
    /// frame is not defined).
    raw_bounds: Bounds,
}

impl Polygon {
    /// The polygon through `points`, already closed as the parser leaves them (POV-Ray
    /// `Polygon::Compute_Polygon`): origin at the first point, `u` towards the first point
    /// apart from it, `w` normal to `u` and the first point after that not in line, then
    /// every point projected onto `u`, `v`; flagged degenerate (silently, as POV-Ray 3.7)
    /// when no such points exist or a point lies off the plane.
    pub fn new(points: &[DVec3]) -> Polygon {
        let n = points.len();
        let o = points[0];
        let mut degenerate = false;
        let mut u = DVec3::ZERO;
        let mut v = DVec3::ZERO;
        let mut w = DVec3::ZERO;
        let mut i = 1;
        while i < n {
            u = points[i] - o;
            if u.length_squared() > EPSILON {
                break;
            }
            i += 1;
        }
        if i >= n {
            degenerate = true;
        }
        i += 1;
        while i < n {
            v = points[i] - o;
            w = u.cross(v);
            if v.length_squared() > EPSILON && w.length_squared() > EPSILON {
                break;
            }
            i += 1;
        }
        if i >= n {
            degenerate = true;
        }
        let uu = v.cross(w);
        let vv = w.cross(uu);
        let (u, v, w) = (uu.normalize(), vv.normalize(), w.normalize());
        let tu = -o.x * u.x + -o.y * u.y + -o.z * u.z;
        let tv = -o.x * v.x + -o.y * v.y + -o.z * v.z;
        let tw = -o.x * w.x + -o.y * w.y + -o.z * w.z;
        let inverse = DMat4::from_cols(
            DVec4::new(u.x, v.x, w.x, 0.0),
            DVec4::new(u.y, v.y, w.y, 0.0),
            DVec4::new(u.z, v.z, w.z, 0.0),
            DVec4::new(tu, tv, tw, 1.0),
        );
        let transform = Transform {
            matrix: inverse.inverse(),
            inverse,
        };
        let mut projected = Vec::with_capacity(n);
        for p in points {
            let (x, y, z) = (p.x - o.x, p.y - o.y, p.z - o.z);
            let d = x * w.x + y * w.y + z * w.z;
            if d.abs() > ZERO_TOLERANCE {
                degenerate = true;
            }
            projected.push(DVec2::new(
                x * u.x + y * u.y + z * u.z,
                x * v.x + y * v.y + z * v.z,
            ));
        }
        let degenerate = degenerate || !(u.is_finite() && v.is_finite() && w.is_finite());
        let raw_bounds = points.iter().fold(
            (DVec3::splat(f64::INFINITY), DVec3::splat(f64::NEG_INFINITY)),
            |(lo, hi), p| (lo.min(*p), hi.max(*p)),
        );
        let mut polygon = Polygon {
            points: projected,
            transform,
            normal: DVec3::Z,
            degenerate,
            raw_bounds,
        };
        polygon.normal = polygon.transform.normal(DVec3::Z).normalize();
        polygon
    }
}

/// Whether `(tx, ty)` is inside the closed 2-D polygons `points` by the even-odd rule
/// (POV-Ray `Polygon::in_polygon`): each edge straddling `y = ty` whose crossing lies at
/// or right of `tx` flips the answer; a vertex equal to the current sub-polygon's first
/// point ends it and the next two points start the next one.
pub fn in_polygon(points: &[DVec2], tx: f64, ty: f64) -> bool {
    let number = points.len();
    if number < 2 {
        return false;
    }
    let mut v0 = points[0];
    let mut v1 = points[1];
    let mut first = v0;
    let mut yflag0 = v0.y >= ty;
    let mut inside = false;
    let mut i = 1;
    while i < number {
        let yflag1 = v1.y >= ty;
        if yflag0 != yflag1
            && (((v1.y - ty) * (v0.x - v1.x) >= (v1.x - tx) * (v0.y - v1.y)) == yflag1)
        {
            inside = !inside;
        }
        if i + 2 < number && v1.x == first.x && v1.y == first.y {
            i += 1;
            v0 = points[i];
            i += 1;
            v1 = points[i];
            yflag0 = v0.y >= ty;
            first = v0;
        } else {
            v0 = v1;
            i += 1;
            if i < number {
                v1 = points[i];
            }
            yflag0 = yflag1;
        }
    }
    inside
}

impl Geometry for Polygon {
    /// In polygon space with a unit direction: none when `|D_z| < 10⁻¹⁰`, `t = −P_z / D_z`
    /// within `[DEPTH_TOLERANCE, MAX_DISTANCE]`, inside by [`in_polygon`]; the world
    /// distance is `t / |D|` (POV-Ray `Polygon::Intersect`).
    fn intersections(&self, ray: &Ray, hit: &mut dyn FnMut(f64, u32)) {
        if self.degenerate {
            return;
        }
        let (p, d) = super::local_ray(&self.transform, ray);
        let len = d.length();
        let d = d * (1.0 / len);
        if d.z.abs() < ZERO_TOLERANCE {
            return;
        }
        let depth = -p.z / d.z;
        if !(DEPTH_TOLERANCE..=MAX_DISTANCE).contains(&depth) {
            return;
        }
        let x = p.x + depth * d.x;
        let y = p.y + depth * d.y;
        if in_polygon(&self.points, x, y) {
            hit(depth / len, 0);
        }
    }

    /// A polygon has no inside (POV-Ray `Polygon::Inside`).
    fn inside(&self, _: DVec3) -> bool {
        false
    }

    fn normal(&self, _: DVec3, _: u32) -> DVec3 {
        self.normal
    }

    /// The box of the transformed points, at least `2 · SMALL_TOLERANCE` thick per axis
    /// (POV-Ray `Polygon::Compute_BBox`).
    fn bounds(&self) -> Option<Bounds> {
        let (mut lo, mut hi) = if self.degenerate {
            self.raw_bounds
        } else {
            self.points.iter().fold(
                (DVec3::splat(f64::INFINITY), DVec3::splat(f64::NEG_INFINITY)),
                |(lo, hi), q| {
                    let p = self.transform.point(DVec3::new(q.x, q.y, 0.0));
                    (lo.min(p), hi.max(p))
                },
            )
        };
        for a in 0..3 {
            if (hi[a] - lo[a]).abs() < SMALL_TOLERANCE {
                lo[a] -= SMALL_TOLERANCE;
                hi[a] += SMALL_TOLERANCE;
            }
        }
        Some((lo, hi))
    }

    /// Every transform composes; the normal is recomputed from the polygon-space `z`
    /// axis (POV-Ray `Polygon::Transform`).
    fn transform(&mut self, t: &Transform, _: &TransformOp) {
        self.transform = self.transform.then(t);
        self.normal = self.transform.normal(DVec3::Z).normalize();
        if self.degenerate {
            self.raw_bounds = t.bounds(self.raw_bounds.0, self.raw_bounds.1);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn square(z: f64) -> Vec<DVec3> {
        [(0.0, 0.0), (1.0, 0.0), (1.0, 1.0), (0.0, 1.0), (0.0, 0.0)]
            .iter()
            .map(|&(x, y)| DVec3::new(x, y, z))
            .collect()
    }

    #[test]
    fn hits_inside_and_misses_outside() {
        let p = Polygon::new(&square(2.0));
        assert!(!p.degenerate);
        let r = Ray::new(DVec3::new(0.5, 0.5, -3.0), DVec3::Z);
        let mut hits = Vec::new();
        p.intersections(&r, &mut |t, s| hits.push((t, s)));
        assert_eq!(hits.len(), 1);
        assert!((hits[0].0 - 5.0).abs() < 1e-12);
        assert!(p.normal.abs().abs_diff_eq(DVec3::Z, 1e-12));
        let r = Ray::new(DVec3::new(1.5, 0.5, -3.0), DVec3::Z);
        assert_eq!(p.nearest(&r, 1e-4, f64::INFINITY), None);
    }

    #[test]
    fn a_hole_by_the_even_odd_rule() {
        let mut pts = square(0.0);
        for (x, y) in [
            (0.25, 0.25),
            (0.75, 0.25),
            (0.75, 0.75),
            (0.25, 0.75),
            (0.25, 0.25),
        ] {
            pts.push(DVec3::new(x, y, 0.0));
        }
        let p = Polygon::new(&pts);
        let hit = |x: f64, y: f64| {
            let r = Ray::new(DVec3::new(x, y, -1.0), DVec3::Z);
            p.nearest(&r, 1e-4, f64::INFINITY).is_some()
        };
        assert!(hit(0.1, 0.1) && !hit(0.5, 0.5) && hit(0.9, 0.5));
    }

    #[test]
    fn co_linear_or_skew_points_are_degenerate() {
        let line: Vec<DVec3> = (0..4).map(|i| DVec3::splat(i as f64)).collect();
        assert!(Polygon::new(&line).degenerate);
        let mut skew = square(0.0);
        skew[2].z = 0.5;
        let p = Polygon::new(&skew);
        assert!(p.degenerate);
        assert!(p.bounds().is_some());
    }
}
