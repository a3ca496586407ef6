//! `ovus { bottom_radius, top_radius }` (POV-Ray `ovus.cpp`): an egg made of a bottom
//! sphere at the origin, a top sphere centred at the bottom sphere's zenith and the inner
//! part of a spindle torus joining them, kept with a transform. The torus part is a
//! quartic solved by the shared polynomial solver.

use glam::DVec3;

use super::{Bounds, Geometry};
use crate::scene::geometry::{EPSILON, Ray};
use crate::scene::polysolve::{MAX_ORDER, solve_polynomial};
use crate::scene::transform::Transform;
use crate::sdl::ast::TransformOp;

/// The root tolerance handed to the solver, also how close a torus root must lie to the
/// connecting circle to count (`ovus.cpp`'s `ROOT_TOLERANCE`).
const ROOT_TOLERANCE: f64 = 1e-4;

/// Part numbers of the hits, read back by [`Ovus::normal`].
const BOTTOM: u32 = 0;
const TOP: u32 = 1;
const CONNECTION: u32 = 2;

/// An ovus about the y axis of its own space, with the connecting surface POV-Ray's
/// parser derives from the two radii (`Parse_Ovus`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Ovus {
    /// Radius of the sphere at the origin.
    pub bottom_radius: f64,
    /// Radius of the sphere centred at `<0, bottom_radius, 0>`.
    pub top_radius: f64,
    /// Distance of the connecting circle's centre from the y axis (`HorizontalPosition`).
    pub horizontal: f64,
    /// Height of the connecting circle's centre (`VerticalPosition`).
    pub vertical: f64,
    /// Lowest height of the connecting surface (`BottomVertical`).
    pub bottom_vertical: f64,
    /// Highest height of the connecting surface (`TopVertical`).
    pub top_vertical: f64,
    /// Radius of the connecting circle (`ConnectingRadius`).
    pub connecting_radius: f64,
    /// Own space → world (POV-Ray always keeps one for an ovus).
    pub transform: Transform,
    /// Whether the quartic is solved by Sturm sequences (`sturm`).
    pub sturm: bool,
}

impl Ovus {
    /// The ovus of radii `bottom` and `top`, which must be non-negative with
    /// `top < 2·bottom` (the parser makes a sphere of the other cases). The connecting
    /// circle has twice the larger radius and touches both spheres (POV-Ray `Parse_Ovus`).
    pub fn new(bottom: f64, top: f64) -> Ovus {
        let (connecting, vertical, horizontal, bottom_vertical, top_vertical);
        if bottom > top {
            connecting = 2.0 * bottom;
            vertical = 2.0 * top - bottom - (top * top / (2.0 * bottom));
            horizontal = (bottom * bottom - vertical * vertical).sqrt();
            bottom_vertical = -vertical;
            let distance = connecting - top;
            top_vertical = ((bottom - vertical) * top / distance) + bottom;
        } else {
            connecting = 2.0 * top;
            vertical = -2.0 * top + bottom + (1.5 * top * top / bottom);
            horizontal = (top * top - ((vertical - bottom) * (vertical - bottom))).sqrt();
            top_vertical = 2.0 * bottom - vertical;
            let distance = connecting - bottom;
            bottom_vertical = -vertical * bottom / distance;
        }
        Ovus {
            bottom_radius: bottom,
            top_radius: top,
            horizontal,
            vertical,
            bottom_vertical,
            top_vertical,
            connecting_radius: connecting,
            transform: Transform::IDENTITY,
            sturm: false,
        }
    }

    /// Both roots of the ray `p + t·d` (`d` a unit vector) with the sphere of squared
    /// radius `r2` at `c`, the way POV-Ray's ovus writes its sphere test: the origin inside
    /// or the centre ahead (`tca > ε`), and a half chord² above ε.
    fn sphere(p: DVec3, d: DVec3, c: DVec3, r2: f64) -> Option<[f64; 2]> {
        let oc = c - p;
        let oc2 = oc.dot(oc);
        let tca = oc.dot(d);
        if oc2 < r2 || tca > EPSILON {
            let h2 = r2 - oc2 + tca * tca;
            if h2 > EPSILON {
                let h = h2.sqrt();
                return Some([tca - h, tca + h]);
            }
        }
        None
    }

    /// The six candidate own-space distances along the unit direction `d` (−100 for none):
    /// the bottom sphere's two, the top sphere's two and up to two roots of the torus
    /// quartic on the connecting surface, in the order POV-Ray finds them; the search
    /// ends early once two sphere hits lie on the spheres' own parts (POV-Ray
    /// `Ovus::Intersect_Ovus_Spheres`).
    fn depths(&self, p: DVec3, d: DVec3) -> [f64; 6] {
        let mut depth = [-100.0; 6];
        let mut count = 0;
        let r1 = self.bottom_radius * self.bottom_radius;
        let r2 = self.top_radius * self.top_radius;
        if let Some([a, b]) = Ovus::sphere(p, d, DVec3::ZERO, r1) {
            depth[0] = a;
            depth[1] = b;
            count += usize::from((p + a * d).y < self.bottom_vertical);
            count += usize::from((p + b * d).y < self.bottom_vertical);
        }
        if count > 1 {
            return depth;
        }
        let top_centre = DVec3::new(0.0, self.bottom_radius, 0.0);
        if let Some([a, b]) = Ovus::sphere(p, d, top_centre, r2) {
            depth[2] = a;
            depth[3] = b;
            count += usize::from((p + a * d).y > self.top_vertical);
            count += usize::from((p + b * d).y > self.top_vertical);
        }
        if count > 1 {
            return depth;
        }
        // The connecting surface: the torus of major radius `horizontal` and minor radius
        // `connecting_radius` about the axis through its centre, as in `torus.cpp`.
        let q = p - DVec3::new(0.0, self.vertical, 0.0);
        let c = super::torus::ray_quartic(q, d, self.horizontal, self.connecting_radius);
        let mut roots = [0.0; MAX_ORDER];
        let n = solve_polynomial(4, &c, &mut roots, self.sturm, ROOT_TOLERANCE);
        // Only the inner "lemon" of the spindle torus belongs to the ovus, between the
        // two heights where it meets the spheres.
        for &r in roots[..n].iter().rev() {
            let ip = p + r * d;
            let vertical = ip.y;
            if vertical > self.bottom_vertical && vertical < self.top_vertical {
                let horizontal = (ip.x * ip.x + ip.z * ip.z).sqrt();
                let oc2 = (horizontal + self.horizontal) * (horizontal + self.horizontal)
                    + (vertical - self.vertical) * (vertical - self.vertical);
                if (oc2 - self.connecting_radius * self.connecting_radius).abs() < ROOT_TOLERANCE {
                    if depth[4] < 0.0 {
                        depth[4] = r;
                    } else {
                        depth[5] = r;
                    }
                }
            }
        }
        depth
    }

    /// The own-space normal at own-space point `q` of part `sub` (POV-Ray
    /// `Ovus::All_Intersections`, which computes it with each hit).
    fn own_normal(&self, q: DVec3, sub: u32) -> DVec3 {
        match sub {
            BOTTOM => q * (1.0 / self.bottom_radius),
            TOP => DVec3::new(q.x, q.y - self.bottom_radius, q.z) * (1.0 / self.top_radius),
            _ => {
                let mut n = DVec3::new(q.x, q.y - self.vertical, q.z);
                let horizontal = (n.x * n.x + n.z * n.z).sqrt();
                n.x += n.x * self.horizontal / horizontal;
                n.z += n.z * self.horizontal / horizontal;
                n.normalize()
            }
        }
    }
}

impl Geometry for Ovus {
    /// In own space with the direction normalised: each sphere root beyond ε that lies on
    /// its sphere's own part (below `bottom_vertical`, above `top_vertical`), then the
    /// connecting surface's roots beyond ε, as world distances (POV-Ray
    /// `Ovus::All_Intersections`).
    fn intersections(&self, ray: &Ray, hit: &mut dyn FnMut(f64, u32)) {
        let (p, d) = super::local_ray(&self.transform, ray);
        let len = d.length();
        let d = d * (1.0 / len);
        let depth = self.depths(p, d);
        for (i, &t) in depth.iter().enumerate() {
            if t <= EPSILON {
                continue;
            }
            let y = (p + t * d).y;
            let sub = match i {
                0 | 1 if y < self.bottom_vertical => BOTTOM,
                2 | 3 if y > self.top_vertical => TOP,
                4 | 5 => CONNECTION,
                _ => continue,
            };
            hit(t / len, sub);
        }
    }

    /// Inside either sphere, or inside the connecting circle's torus between the two
    /// heights (POV-Ray `Ovus::Inside`).
    fn inside(&self, p: DVec3) -> bool {
        let q = self.transform.inverse_point(p);
        if q.dot(q) < self.bottom_radius * self.bottom_radius {
            return true;
        }
        let o = q - DVec3::new(0.0, self.bottom_radius, 0.0);
        if o.dot(o) < self.top_radius * self.top_radius {
            return true;
        }
        let vertical = q.y;
        if vertical > self.bottom_vertical && vertical < self.top_vertical {
            let horizontal = (q.x * q.x + q.z * q.z).sqrt();
            let oc2 = (horizontal + self.horizontal) * (horizontal + self.horizontal)
                + (vertical - self.vertical) * (vertical - self.vertical);
            if oc2 < self.connecting_radius * self.connecting_radius {
                return true;
            }
        }
        false
    }

    /// The part's own-space normal carried to world space.
    fn normal(&self, p: DVec3, sub: u32) -> DVec3 {
        let q = self.transform.inverse_point(p);
        let n = self.own_normal(q, sub);
        self.transform.normal(n).normalize()
    }

    /// The box `±biggest` across (the widest of the connecting surface and the two
    /// spheres), from `−bottom_radius` to `bottom_radius + top_radius` high, transformed
    /// (POV-Ray `Ovus::Compute_BBox`).
    fn bounds(&self) -> Option<Bounds> {
        let biggest = (self.connecting_radius - self.horizontal)
            .max(self.bottom_radius)
            .max(self.top_radius);
        let lo = DVec3::new(-biggest, -self.bottom_radius, -biggest);
        let size = DVec3::new(
            2.0 * biggest,
            2.0 * self.bottom_radius + self.top_radius,
            2.0 * biggest,
        );
        Some(self.transform.bounds(lo, lo + size))
    }

    /// Every transform is composed into the matrix (POV-Ray `Ovus::Transform`).
    fn transform(&mut self, t: &Transform, _: &TransformOp) {
        self.transform = self.transform.then(t);
    }

    fn sturm(&mut self, on: bool) -> bool {
        self.sturm = on;
        true
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn hits(s: &Ovus, r: &Ray) -> Vec<(f64, u32)> {
        let mut v = Vec::new();
        s.intersections(r, &mut |t, sub| v.push((t, sub)));
        v.sort_by(|a, b| a.0.total_cmp(&b.0));
        v
    }

    #[test]
    fn along_the_axis_it_meets_both_spheres() {
        let o = Ovus::new(1.0, 0.5);
        let r = Ray::new(DVec3::new(0.0, -5.0, 0.0), DVec3::Y);
        let h = hits(&o, &r);
        assert_eq!(h.len(), 2, "{h:?}");
        assert!((h[0].0 - 4.0).abs() < 1e-9 && h[0].1 == BOTTOM, "{h:?}");
        assert!((h[1].0 - 6.5).abs() < 1e-9 && h[1].1 == TOP, "{h:?}");
        let n = o.normal(r.at(h[1].0), h[1].1);
        assert!((n - DVec3::Y).length() < 1e-9, "{n}");
    }

    #[test]
    fn the_connection_is_tangent_to_both_spheres() {
        for (b, t) in [(1.0, 0.5), (0.5, 0.8), (1.0, 1.0)] {
            let o = Ovus::new(b, t);
            // The connecting circle touches the bottom sphere at bottom_vertical and the
            // top sphere at top_vertical: its centre, the sphere's centre and the touching
            // point are in line.
            let c = DVec3::new(-o.horizontal, o.vertical, 0.0);
            let dist = c.length();
            assert!((dist + b - o.connecting_radius).abs() < 1e-9, "{b} {t}");
            let top = DVec3::new(0.0, b, 0.0);
            assert!(((c - top).length() + t - o.connecting_radius).abs() < 1e-9);
            // Horizontal rays through the waist hit the connection twice.
            let y = 0.5 * (o.bottom_vertical + o.top_vertical);
            let r = Ray::new(DVec3::new(-5.0, y, 0.0), DVec3::X);
            let h = hits(&o, &r);
            assert_eq!(h.len(), 2, "{b} {t} {h:?}");
            assert!(h.iter().all(|&(_, s)| s == CONNECTION));
            let x = r.at(h[0].0).x;
            let want =
                o.horizontal - (o.connecting_radius.powi(2) - (y - o.vertical).powi(2)).sqrt();
            assert!((x - want).abs() < 1e-6, "{x} {want}");
            assert!(o.inside(DVec3::new(0.0, y, 0.0)));
            assert!(!o.inside(DVec3::new(-x + 0.01, y, 0.0)));
        }
    }
}
