//! `cone { <base>, r1, <cap>, r2 [open] }` and `cylinder { <base>, <cap>, r [open] }`
//! (POV-Ray `cones.cpp`): both in a canonical space where the surface runs along z, the
//! cylinder `x² + y² = 1` for `0 ≤ z ≤ 1`, the cone `x² + y² = z²` for `dist ≤ z ≤ 1`.

use glam::DVec3;

use super::{Bounds, Geometry};
use crate::scene::geometry::{EPSILON, MAX_DISTANCE, Ray};
use crate::scene::transform::{Transform, coordinate_transform};
use crate::sdl::ast::TransformOp;

/// Smallest canonical distance a cone or cylinder hit is accepted at (`Cone_Tolerance`).
const CONE_TOLERANCE: f64 = 1e-9;

/// The part of a cone hit.
const BASE_HIT: u32 = 1;
const CAP_HIT: u32 = 2;
const SIDE_HIT: u32 = 3;

/// A cone or cylinder.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Cone {
    /// Canonical space → world.
    pub transform: Transform,
    /// Canonical `z` of the small end (0 for a cylinder).
    pub dist: f64,
    /// Whether this is a cylinder (equal radii).
    pub cylinder: bool,
    /// Whether the ends are capped (not `open`).
    pub closed: bool,
}

/// Why a cone or cylinder cannot be made.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct DegenerateCone;

impl Cone {
    /// A cylinder from `base` to `cap` (POV-Ray `Compute_Cylinder_Data`).
    pub fn cylinder(
        base: DVec3,
        cap: DVec3,
        radius: f64,
        open: bool,
    ) -> Result<Cone, DegenerateCone> {
        let axis = cap - base;
        let len = axis.length();
        if len < EPSILON {
            return Err(DegenerateCone);
        }
        Ok(Cone {
            transform: coordinate_transform(base, axis * (1.0 / len), radius, len),
            dist: 0.0,
            cylinder: true,
            closed: !open,
        })
    }

    /// A cone from `base` (radius `base_radius`) to `cap` (radius `cap_radius`); equal
    /// radii, or radii so close that the cone is one, make a cylinder (POV-Ray
    /// `Compute_Cone_Data`, where `apex` is the second point).
    pub fn new(
        base: DVec3,
        base_radius: f64,
        cap: DVec3,
        cap_radius: f64,
        open: bool,
    ) -> Result<Cone, DegenerateCone> {
        let (mut base, mut base_r, mut apex, mut apex_r) = (base, base_radius, cap, cap_radius);
        let axis = apex - base;
        let len = axis.length();
        if len < EPSILON {
            return Err(DegenerateCone);
        }
        let mut axis = axis * (1.0 / len);
        if (apex_r - base_r).abs() < EPSILON {
            return Cone::cylinder(base, apex, apex_r, open);
        }
        if apex_r < base_r {
            // The bigger end goes on top.
            std::mem::swap(&mut base, &mut apex);
            std::mem::swap(&mut base_r, &mut apex_r);
            axis = -axis;
        }
        let tmpf = base_r * len / (apex_r - base_r);
        let origin = base - axis * tmpf;
        let tlen = tmpf + len;
        if (apex_r - base_r) * len / tlen < EPSILON {
            return Cone::cylinder(base, apex, apex_r, open);
        }
        Ok(Cone {
            transform: coordinate_transform(origin, axis, apex_r, tlen),
            dist: tmpf / tlen,
            cylinder: false,
            closed: !open,
        })
    }
}

impl Geometry for Cone {
    /// Side roots of the quadratic in canonical space (direction normalised, distances
    /// divided by its length), kept when `CONE_TOLERANCE < t < MAX_DISTANCE` and
    /// `dist ≤ z ≤ 1`; then the caps of a closed one, in the order cap (`z = 1`), base
    /// (POV-Ray `Cone::Intersect`).
    fn intersections(&self, ray: &Ray, hit: &mut dyn FnMut(f64, u32)) {
        let (p, d) = super::local_ray(&self.transform, ray);
        let len = d.length();
        let d = d * (1.0 / len);
        let dist = self.dist;
        let side = |t: f64, hit: &mut dyn FnMut(f64, u32)| {
            let z = p.z + t * d.z;
            if t > CONE_TOLERANCE && t < MAX_DISTANCE && z >= dist && z <= 1.0 {
                hit(t / len, SIDE_HIT);
            }
        };
        if self.cylinder {
            let a = d.x * d.x + d.y * d.y;
            if a > EPSILON {
                let b = p.x * d.x + p.y * d.y;
                let c = p.x * p.x + p.y * p.y - 1.0;
                let disc = b * b - a * c;
                if disc >= 0.0 {
                    let disc = disc.sqrt();
                    side((-b + disc) / a, hit);
                    side((-b - disc) / a, hit);
                }
            }
        } else {
            let a = d.x * d.x + d.y * d.y - d.z * d.z;
            let b = d.x * p.x + d.y * p.y - d.z * p.z;
            let c = p.x * p.x + p.y * p.y - p.z * p.z;
            if a.abs() < EPSILON {
                if b.abs() > EPSILON {
                    side(-0.5 * c / b, hit);
                }
            } else {
                let disc = b * b - a * c;
                if disc >= 0.0 {
                    let disc = disc.sqrt();
                    side((-b - disc) / a, hit);
                    side((-b + disc) / a, hit);
                }
            }
        }
        if self.closed && d.z.abs() > EPSILON {
            let t = (1.0 - p.z) / d.z;
            let (u, v) = (p.x + t * d.x, p.y + t * d.y);
            if u * u + v * v <= 1.0 && t > CONE_TOLERANCE && t < MAX_DISTANCE {
                hit(t / len, CAP_HIT);
            }
            let t = (dist - p.z) / d.z;
            let (u, v) = (p.x + t * d.x, p.y + t * d.y);
            let r2 = if self.cylinder { 1.0 } else { dist * dist };
            if u * u + v * v <= r2 && t > CONE_TOLERANCE && t < MAX_DISTANCE {
                hit(t / len, BASE_HIT);
            }
        }
    }

    /// The slabs of the grown canonical box `[-1, 1]² × [dist, 1]`, which holds the
    /// solid with its inside margin of ε.
    #[inline]
    fn span(&self, ray: &Ray) -> Option<(f64, f64)> {
        let (p, d) = super::local_ray(&self.transform, ray);
        Some(super::padded_slab(
            p,
            d,
            DVec3::new(-1.0, -1.0, self.dist),
            DVec3::ONE,
        ))
    }

    /// Inside the canonical solid, with a margin of ε outwards for an open one and
    /// inwards for a closed one (POV-Ray `Cone::Inside`).
    fn inside(&self, p: DVec3) -> bool {
        let q = self.transform.inverse_point(p);
        let offset = if self.closed { -EPSILON } else { EPSILON };
        let w2 = q.x * q.x + q.y * q.y;
        if self.cylinder {
            !(w2 > 1.0 + offset || q.z < 0.0 - offset || q.z > 1.0 + offset)
        } else {
            !(w2 > q.z * q.z + offset || q.z < self.dist - offset || q.z > 1.0 + offset)
        }
    }

    fn normal(&self, p: DVec3, sub: u32) -> DVec3 {
        let mut n = self.transform.inverse_point(p);
        match sub {
            SIDE_HIT => n.z = if self.cylinder { 0.0 } else { -n.z },
            BASE_HIT => n = DVec3::NEG_Z,
            _ => n = DVec3::Z,
        }
        self.transform.normal(n).normalize()
    }

    fn bounds(&self) -> Option<Bounds> {
        Some(
            self.transform
                .bounds(DVec3::new(-1.0, -1.0, self.dist), DVec3::new(1.0, 1.0, 1.0)),
        )
    }

    fn transform(&mut self, t: &Transform, _: &TransformOp) {
        self.transform = self.transform.then(t);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn hits(c: &Cone, r: &Ray) -> Vec<(f64, u32)> {
        let mut v = Vec::new();
        c.intersections(r, &mut |t, s| v.push((t, s)));
        v
    }

    #[test]
    fn cylinder_sides_and_caps() {
        let c = Cone::cylinder(DVec3::ZERO, DVec3::new(0.0, 2.0, 0.0), 1.0, false).unwrap();
        let across = Ray::new(DVec3::new(-3.0, 1.0, 0.0), DVec3::X);
        let h = hits(&c, &across);
        assert_eq!(h.len(), 2);
        assert!(h.iter().all(|&(_, s)| s == SIDE_HIT));
        let mut ts: Vec<f64> = h.iter().map(|x| x.0).collect();
        ts.sort_by(f64::total_cmp);
        assert!((ts[0] - 2.0).abs() < 1e-9 && (ts[1] - 4.0).abs() < 1e-9);
        let down = Ray::new(DVec3::new(0.2, 5.0, 0.0), DVec3::NEG_Y);
        let h = hits(&c, &down);
        assert_eq!(
            h.iter().map(|x| x.1).collect::<Vec<_>>(),
            vec![CAP_HIT, BASE_HIT]
        );
        assert!((h[0].0 - 3.0).abs() < 1e-9 && (h[1].0 - 5.0).abs() < 1e-9);
        let n = c.normal(down.at(h[0].0), h[0].1);
        assert!((n - DVec3::Y).length() < 1e-9, "{n}");
        // Open: no caps.
        let o = Cone::cylinder(DVec3::ZERO, DVec3::new(0.0, 2.0, 0.0), 1.0, true).unwrap();
        assert!(hits(&o, &down).is_empty());
        assert!(c.inside(DVec3::new(0.0, 1.0, 0.0)) && !c.inside(DVec3::new(0.0, 3.0, 0.0)));
        assert_eq!(
            Cone::cylinder(DVec3::ONE, DVec3::ONE, 1.0, false),
            Err(DegenerateCone)
        );
    }

    #[test]
    fn cone_to_a_point_and_truncated() {
        let c = Cone::new(DVec3::ZERO, 1.0, DVec3::new(0.0, 1.0, 0.0), 0.0, false).unwrap();
        assert!(!c.cylinder);
        // At half height the radius is 0.5.
        let across = Ray::new(DVec3::new(-3.0, 0.5, 0.0), DVec3::X);
        let mut ts: Vec<f64> = hits(&c, &across).iter().map(|x| x.0).collect();
        ts.sort_by(f64::total_cmp);
        assert!(
            (ts[0] - 2.5).abs() < 1e-9 && (ts[1] - 3.5).abs() < 1e-9,
            "{ts:?}"
        );
        assert!(c.inside(DVec3::new(0.0, 0.5, 0.0)));
        assert!(!c.inside(DVec3::new(0.6, 0.5, 0.0)));
        // Equal radii make a cylinder.
        let e = Cone::new(DVec3::ZERO, 1.0, DVec3::Y, 1.0, false).unwrap();
        assert!(e.cylinder);
    }
}
