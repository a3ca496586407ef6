//! `isosurface { function { … } … }` (POV-Ray `isosurf.cpp`): the points where a user
//! function equals its threshold, inside a container box or sphere, found along each ray
//! by POV-Ray's interval subdivision bounded by `max_gradient`.

use std::cell::Cell;
use std::sync::Arc;
use std::sync::atomic::{AtomicU64, Ordering};

use glam::DVec3;

use super::boxes::slab_intersect;
use super::sphere::sphere_roots;
use super::{Bounds, Geometry};
use crate::scene::geometry::{EPSILON, Ray};
use crate::scene::transform::Transform;
use crate::sdl::ast::TransformOp;
use crate::vm::Function;

/// POV-Ray's `BOUND_HUGE`: the far end of a container interval.
const BOUND_HUGE: f64 = 2.0e10;

/// The most roots `all_intersections` (or a larger `max_trace`) reports
/// (`ISOSURFACE_MAXTRACE`).
pub const ISOSURFACE_MAXTRACE: i32 = 10;

/// The shape the surface is confined to (POV-Ray's `container` union).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Container {
    /// `contained_by { box { c1, c2 } }`, corners ordered per axis.
    Box {
        /// Lower corner.
        min: DVec3,
        /// Upper corner.
        max: DVec3,
    },
    /// `contained_by { sphere { centre, radius } }`.
    Sphere {
        /// Centre.
        center: DVec3,
        /// Radius.
        radius: f64,
    },
}

impl Container {
    /// The container a parsed `contained_by` gives: the sphere when one was written
    /// last, else the box of `corners`.
    pub fn new(sphere: Option<(DVec3, f64)>, corners: (DVec3, DVec3)) -> Container {
        match sphere {
            Some((center, radius)) => Container::Sphere { center, radius },
            None => Container::Box {
                min: corners.0,
                max: corners.1,
            },
        }
    }

    /// The container's own-space box (a sphere's the cube around it).
    pub fn corners(&self) -> (DVec3, DVec3) {
        match *self {
            Container::Box { min, max } => (min, max),
            Container::Sphere { center, radius } => {
                (center - DVec3::splat(radius), center + DVec3::splat(radius))
            }
        }
    }
}

/// `max_gradient`, which `evaluate` raises while rendering (POV-Ray writes the member
/// from every render thread); a copy of the shape starts from the value of the original.
#[derive(Debug)]
pub struct MaxGradient(AtomicU64);

impl MaxGradient {
    /// Holds `v`.
    pub fn new(v: f64) -> MaxGradient {
        MaxGradient(AtomicU64::new(v.to_bits()))
    }

    /// The current value.
    pub fn get(&self) -> f64 {
        f64::from_bits(self.0.load(Ordering::Relaxed))
    }

    fn set(&self, v: f64) {
        self.0.store(v.to_bits(), Ordering::Relaxed);
    }
}

impl Clone for MaxGradient {
    fn clone(&self) -> Self {
        MaxGradient::new(self.get())
    }
}

impl PartialEq for MaxGradient {
    fn eq(&self, other: &Self) -> bool {
        self.get() == other.get()
    }
}

/// An isosurface.
#[derive(Debug, Clone, PartialEq)]
pub struct Isosurface {
    /// The function of `x, y, z`.
    pub function: Arc<Function>,
    /// Where the surface is looked for.
    pub container: Container,
    /// The surface is where the function equals this.
    pub threshold: f64,
    /// Subdivision stops at intervals shorter than this; also the normal's step.
    pub accuracy: f64,
    /// The bound on the function's gradient that decides which intervals may hold a root.
    pub max_gradient: MaxGradient,
    /// `evaluate P0, P1, P2`: the parameters of the adaptive gradient.
    pub evaluate: Option<[f64; 3]>,
    /// Whether the container's surface closes the solid (no `open`).
    pub closed: bool,
    /// How many roots one ray reports (`max_trace`, `all_intersections`).
    pub max_trace: i32,
    /// Own space → world (POV-Ray always keeps one for an isosurface).
    pub transform: Transform,
}

/// An end of a search interval: a distance and the signed function value there
/// (POV-Ray's `ISO_Pair`).
#[derive(Clone, Copy)]
struct Pair {
    t: f64,
    f: f64,
}

/// What POV-Ray keeps per render thread between calls of `Function_Find_Root`
/// (`ISO_ThreadData`'s cache): after a failed search of an isosurface, its interval's end
/// points and the smallest function value seen, so that the next search of the same
/// isosurface nearby may be skipped.
#[derive(Clone, Copy)]
struct RootCache {
    valid: bool,
    current: usize,
    start: DVec3,
    end: DVec3,
    fmax: f64,
}

thread_local! {
    static CACHE: Cell<RootCache> = const {
        Cell::new(RootCache {
            valid: false,
            current: 0,
            start: DVec3::ZERO,
            end: DVec3::ZERO,
            fmax: 0.0,
        })
    };
}

/// One ray's search state (the rest of `ISO_ThreadData`).
struct Search {
    p: DVec3,
    d: DVec3,
    vlength: f64,
    tl: f64,
    fmax: f64,
    inv3: f64,
}

/// `std::min(a, b)`: `b` only when it is smaller.
#[inline]
fn cmin(a: f64, b: f64) -> f64 {
    if b < a { b } else { a }
}

/// `std::max(a, b)`: `b` only when it is larger.
#[inline]
fn cmax(a: f64, b: f64) -> f64 {
    if a < b { b } else { a }
}

impl Isosurface {
    /// An isosurface of `function` with POV-Ray's defaults (`IsoSurface::IsoSurface`): the
    /// box `<-1,-1,-1>, <1,1,1>`, threshold 0, accuracy 0.001, max_gradient 1.1, closed,
    /// one root per ray.
    pub fn new(function: Arc<Function>) -> Isosurface {
        Isosurface {
            function,
            container: Container::Box {
                min: DVec3::splat(-1.0),
                max: DVec3::splat(1.0),
            },
            threshold: 0.0,
            accuracy: 0.001,
            max_gradient: MaxGradient::new(1.1),
            evaluate: None,
            closed: true,
            max_trace: 1,
            transform: Transform::IDENTITY,
        }
    }

    /// The function at `p` (POV-Ray `Evaluate_Function`); an evaluation error counts as 0.
    #[inline]
    fn eval(&self, p: DVec3) -> f64 {
        self.function.eval(&[p.x, p.y, p.z]).unwrap_or(0.0)
    }

    /// The function less the threshold (POV-Ray `Vector_Function`).
    #[inline]
    fn vector_function(&self, p: DVec3) -> f64 {
        self.eval(p) - self.threshold
    }

    /// The signed function along the searched ray (POV-Ray `Float_Function`).
    #[inline]
    fn float_function(&self, s: &Search, t: f64) -> f64 {
        s.inv3 * (self.eval(s.p + s.d * t) - self.threshold)
    }

    /// Every hit along `ray` (POV-Ray `IsoSurface::All_Intersections`): the container's
    /// entry and exit bound the search; a closed isosurface also reports the container's
    /// surface where the function is negative there; then up to `max_trace` roots, each
    /// search resuming `5·accuracy` past the last root with the function's sign turned.
    fn all(&self, ray: &Ray, shadow: bool, hit: &mut dyn FnMut(f64, u32)) {
        let tr = &self.transform;
        let found = match self.container {
            Container::Sphere { center, radius } => {
                let o = tr.inverse_point(ray.origin);
                let d = tr.inverse_vector(ray.direction);
                let len = d.length();
                let d = d * (1.0 / len);
                sphere_roots(center, radius, o, d).map(|[a, b]| (a / len, 0, b / len, 0))
            }
            Container::Box { min, max } => {
                let (p, d) = super::local_ray(tr, ray);
                slab_intersect(min, max, p, d)
            }
        };
        let Some((mut depth1, side1, mut depth2, side2)) = found else {
            return;
        };
        if depth1 < 0.0 {
            depth1 = 0.0;
        }
        let (pl, dl) = super::local_ray(tr, ray);
        let accuracy = self.accuracy;
        let mut maxg = self.max_gradient.get();
        let mut s = Search {
            p: pl,
            d: dl,
            vlength: 0.0,
            tl: 0.0,
            fmax: 0.0,
            inv3: 1.0,
        };
        let mut itrace = 0;
        // The container hit, held back as POV-Ray pops it again when the interval is empty.
        let mut pending: Option<(f64, u32)> = None;
        if self.closed {
            let f = self.vector_function(pl + dl * depth1);
            if depth1 > accuracy {
                if f < 0.0 {
                    pending = Some((depth1, side1));
                    itrace += 1;
                    s.inv3 = -s.inv3;
                }
            } else {
                if f < maxg * accuracy * 4.0 {
                    depth1 = accuracy * 5.0;
                    if self.vector_function(pl + dl * depth1) < 0.0 {
                        s.inv3 = -1.0;
                    }
                }
                if self.vector_function(pl + dl * depth2) < 0.0 {
                    pending = Some((depth2, side2));
                }
            }
        }
        depth2 = cmin(depth2, BOUND_HUGE);
        depth1 = cmin(depth2, depth1);
        let mut tmax = depth2;
        let mut tmin = depth1;
        if tmax - tmin < accuracy {
            return;
        }
        if let Some((t, side)) = pending {
            hit(t, side);
        }
        if depth1 < accuracy
            && s.inv3 == 1.0
            && self.vector_function(pl + dl * tmin).abs() < maxg * accuracy * 4.0
        {
            tmin = accuracy * 5.0;
            if self.vector_function(pl + dl * tmin) < 0.0 {
                s.inv3 = -1.0;
            }
        }
        while itrace < self.max_trace {
            if !self.find_root(&mut s, &mut tmin, &mut tmax, &mut maxg, shadow) {
                break;
            }
            hit(tmin, 0);
            tmin += accuracy * 5.0;
            if tmax - tmin < accuracy {
                break;
            }
            s.inv3 = -s.inv3;
            itrace += 1;
        }
        if self.evaluate.is_some() {
            let old = self.max_gradient.get();
            self.max_gradient.set(cmax(old, maxg));
        }
    }

    /// The first root in `[depth1, depth2]`, left in `depth1` (POV-Ray
    /// `IsoSurface::Function_Find_Root`), with the per-thread cache of a failed search.
    fn find_root(
        &self,
        s: &mut Search,
        depth1: &mut f64,
        depth2: &mut f64,
        maxg: &mut f64,
        shadow: bool,
    ) -> bool {
        let (pp, dd) = (s.p, s.d);
        s.vlength = dd.length();
        let me = self as *const Isosurface as usize;
        let cache = CACHE.get();
        if cache.valid && cache.current == me {
            let l_b = (pp + dd * *depth1 - cache.start).length();
            let l_e = (pp + dd * *depth2 - cache.end).length();
            if cache.fmax - *maxg * cmax(l_b, l_e) > 0.0 {
                return false;
            }
        }
        CACHE.set(RootCache {
            valid: false,
            ..cache
        });
        let mut ep1 = Pair {
            t: *depth1,
            f: self.float_function(s, *depth1),
        };
        s.fmax = ep1.f;
        if !self.closed && ep1.f < 0.0 {
            s.inv3 = -s.inv3;
            ep1.f = -ep1.f;
        }
        let ep2 = Pair {
            t: *depth2,
            f: self.float_function(s, *depth2),
        };
        s.fmax = cmin(ep2.f, s.fmax);
        let oldmg = *maxg;
        let t21 = *depth2 - *depth1;
        if let Some(e) = self.evaluate
            && oldmg > e[0]
        {
            *maxg = oldmg * e[2];
        }
        let dt = *maxg * s.vlength * t21;
        if self.find_root_r(s, ep1, ep2, dt, t21, 1.0 / (s.vlength * t21), maxg) {
            *depth1 = s.tl;
            return true;
        }
        if !shadow {
            CACHE.set(RootCache {
                valid: true,
                current: me,
                start: pp + dd * ep1.t,
                end: pp + dd * ep2.t,
                fmax: s.fmax,
            });
        }
        false
    }

    /// Halves `[ep1, ep2]` while the gradient bound allows a root in it, the first half
    /// first, down to `accuracy` (POV-Ray `IsoSurface::Function_Find_Root_R`).
    #[allow(clippy::too_many_arguments)]
    fn find_root_r(
        &self,
        s: &mut Search,
        ep1: Pair,
        ep2: Pair,
        mut dt: f64,
        mut t21: f64,
        len: f64,
        maxg: &mut f64,
    ) -> bool {
        if let Some(e) = self.evaluate {
            let temp = ((ep2.f - ep1.f) * len).abs();
            if *maxg < temp * e[1] {
                *maxg = temp * e[1] * e[1];
                dt = *maxg * s.vlength * t21;
            }
        }
        if t21 < self.accuracy {
            if ep2.f < 0.0 {
                s.tl = ep2.t;
                return true;
            }
            return false;
        }
        if ep1.f + ep2.f - dt < 0.0 {
            t21 *= 0.5;
            dt *= 0.5;
            let t = ep1.t + t21;
            let epa = Pair {
                t,
                f: self.float_function(s, t),
            };
            s.fmax = cmin(epa.f, s.fmax);
            if !self.find_root_r(s, ep1, epa, dt, t21, len * 2.0, maxg) {
                return self.find_root_r(s, epa, ep2, dt, t21, len * 2.0, maxg);
            }
            return true;
        }
        false
    }
}

impl Geometry for Isosurface {
    fn intersections(&self, ray: &Ray, hit: &mut dyn FnMut(f64, u32)) {
        self.all(ray, false, hit);
    }

    /// A shadow ray: as [`Geometry::nearest`], but a failed search leaves no cache
    /// (POV-Ray's `IsShadowTestRay` case).
    fn any(&self, ray: &Ray, t_min: f64, t_max: f64) -> bool {
        let mut found = false;
        self.all(ray, true, &mut |t, _| found |= t > t_min && t < t_max);
        found
    }

    /// Inside the container and where the function is not above the threshold (POV-Ray
    /// `IsoSurface::Inside`).
    fn inside(&self, p: DVec3) -> bool {
        let q = self.transform.inverse_point(p);
        match self.container {
            Container::Sphere { center, radius } => {
                let oc = center - q;
                if oc.dot(oc) > radius * radius {
                    return false;
                }
            }
            Container::Box { min, max } => {
                if q.x < min.x
                    || q.x > max.x
                    || q.y < min.y
                    || q.y > max.y
                    || q.z < min.z
                    || q.z > max.z
                {
                    return false;
                }
            }
        }
        // A NaN counts as inside, as POV-Ray's `> 0` test reads it.
        if self.vector_function(q) > 0.0 {
            return false;
        }
        true
    }

    /// A container box side's axis, the container sphere's radius direction on its
    /// surface, or else forward differences of step `accuracy` (POV-Ray
    /// `IsoSurface::Normal`).
    fn normal(&self, p: DVec3, sub: u32) -> DVec3 {
        let n = match sub {
            1 => DVec3::NEG_X,
            2 => DVec3::X,
            3 => DVec3::NEG_Y,
            4 => DVec3::Y,
            5 => DVec3::NEG_Z,
            6 => DVec3::Z,
            _ => self.function_normal(self.transform.inverse_point(p)),
        };
        self.transform.normal(n).normalize()
    }

    fn bounds(&self) -> Option<Bounds> {
        let (min, max) = self.container.corners();
        Some(self.transform.bounds(min, max))
    }

    fn transform(&mut self, t: &Transform, _: &TransformOp) {
        self.transform = self.transform.then(t);
    }
}

impl Isosurface {
    /// The own-space normal at own-space point `q` off the container's sides.
    fn function_normal(&self, q: DVec3) -> DVec3 {
        if let Container::Sphere { center, radius } = self.container {
            let r = q - center;
            if (r.length() - radius).abs() < EPSILON {
                return r * (1.0 / radius);
            }
        }
        let h = self.accuracy;
        let f = self.eval(q);
        let mut n = DVec3::new(
            self.eval(DVec3::new(q.x + h, q.y, q.z)) - f,
            self.eval(DVec3::new(q.x, q.y + h, q.z)) - f,
            self.eval(DVec3::new(q.x, q.y, q.z + h)) - f,
        );
        if n == DVec3::ZERO {
            n.x = 1.0;
        }
        n.normalize()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::vm::{BinaryOp, Body, Op};

    /// `x² + y² + z² − r²`: a sphere of radius `r`.
    fn sphere_function(r: f64) -> Arc<Function> {
        let mut code = Vec::new();
        for i in 0..3 {
            code.push(Op::Param(i));
            code.push(Op::Param(i));
            code.push(Op::Binary(BinaryOp::Mul));
            if i > 0 {
                code.push(Op::Binary(BinaryOp::Add));
            }
        }
        code.push(Op::Const(r * r));
        code.push(Op::Binary(BinaryOp::Sub));
        Arc::new(Function {
            params: vec!["x".into(), "y".into(), "z".into()],
            body: Body::Code(code),
            calls: Vec::new(),
            max_stack: 3,
        })
    }

    fn hits(s: &Isosurface, r: &Ray) -> Vec<(f64, u32)> {
        let mut v = Vec::new();
        s.intersections(r, &mut |t, sub| v.push((t, sub)));
        v
    }

    #[test]
    fn finds_the_sphere_within_accuracy() {
        let s = Isosurface::new(sphere_function(0.5));
        let r = Ray::new(DVec3::new(0.0, 0.0, -3.0), DVec3::Z);
        let h = hits(&s, &r);
        assert_eq!(h.len(), 1);
        assert!((h[0].0 - 2.5).abs() < 0.002, "{h:?}");
        let n = s.normal(r.at(h[0].0), h[0].1);
        assert!((n - DVec3::NEG_Z).length() < 0.01);
        assert!(s.inside(DVec3::ZERO) && !s.inside(DVec3::new(0.0, 0.7, 0.0)));
        // A miss.
        let r = Ray::new(DVec3::new(0.0, 0.8, -3.0), DVec3::Z);
        assert!(hits(&s, &r).is_empty());
    }

    #[test]
    fn all_intersections_reports_both_sides() {
        let mut s = Isosurface::new(sphere_function(0.5));
        s.max_trace = ISOSURFACE_MAXTRACE;
        let r = Ray::new(DVec3::new(0.0, 0.0, -3.0), DVec3::Z);
        let h = hits(&s, &r);
        assert_eq!(h.len(), 2, "{h:?}");
        assert!((h[1].0 - 3.5).abs() < 0.002, "{h:?}");
    }

    #[test]
    fn closed_container_caps_a_function_negative_at_its_side() {
        // Radius 2 overflows the unit box: the box's side is the surface.
        let s = Isosurface::new(sphere_function(2.0));
        let r = Ray::new(DVec3::new(0.0, 0.0, -3.0), DVec3::Z);
        let h = hits(&s, &r);
        assert_eq!(h, vec![(2.0, 5)]);
        assert_eq!(s.normal(r.at(2.0), 5), DVec3::NEG_Z);
        let mut open = s.clone();
        open.closed = false;
        assert!(hits(&open, &r).is_empty());
    }

    #[test]
    fn transformed_and_in_a_sphere_container() {
        let mut s = Isosurface::new(sphere_function(0.5));
        s.container = Container::Sphere {
            center: DVec3::ZERO,
            radius: 1.0,
        };
        let op = TransformOp::Scale(DVec3::splat(2.0));
        s.transform(&Transform::from_op(&op), &op);
        let r = Ray::new(DVec3::new(0.0, 0.0, -5.0), DVec3::Z);
        let h = hits(&s, &r);
        assert_eq!(h.len(), 1);
        assert!((h[0].0 - 4.0).abs() < 0.004, "{h:?}");
        let (lo, hi) = s.bounds().unwrap();
        assert_eq!((lo, hi), (DVec3::splat(-2.0), DVec3::splat(2.0)));
    }
}
