//! The shapes: one interface ([`Geometry`]) that every primitive implements, one file per
//! shape, after POV-Ray's `source/backend/shape/*.cpp`, and the table ([`Shape`]) that
//! lists them. A new shape is a new file here and one line in the table.
//!
//! Distances are world distances along a ray with a unit direction. A shape reports every
//! intersection it finds (CSG needs them all), each with a part number (`sub`: the side of
//! a box, the triangle of a mesh) that its normal computation reads back.

use glam::DVec3;

use super::geometry::{Pyramid, Ray};
use super::transform::Transform;
use crate::sdl::ast::TransformOp;

pub mod bcyl;
pub mod bicubic;
pub mod blob;
pub mod boxes;
pub mod cone;
pub mod disc;
pub mod height_field;
pub mod isosurface;
pub mod julia;
pub mod lathe;
pub mod mesh;
pub mod ovus;
pub mod parametric;
pub mod plane;
pub mod poly;
pub mod polygon;
pub mod prism;
pub mod quadric;
pub mod sor;
pub mod sphere;
pub mod sphere_sweep;
pub mod superellipsoid;
pub mod text;
pub mod torus;
pub mod triangle;

pub use bicubic::BicubicPatch;
pub use blob::Blob;
pub use boxes::BoxShape;
pub use cone::Cone;
pub use disc::Disc;
pub use height_field::HeightField;
pub use isosurface::Isosurface;
pub use julia::JuliaFractal;
pub use lathe::Lathe;
pub use mesh::Mesh;
pub use ovus::Ovus;
pub use parametric::Parametric;
pub use plane::Plane;
pub use poly::Poly;
pub use polygon::Polygon;
pub use prism::Prism;
pub use quadric::Quadric;
pub use sor::Sor;
pub use sphere::Sphere;
pub use sphere_sweep::SphereSweep;
pub use superellipsoid::Superellipsoid;
pub use text::Text;
pub use torus::Torus;
pub use triangle::Triangle;

/// An axis-aligned box in world space: (min, max).
pub type Bounds = (DVec3, DVec3);

/// What every shape provides (POV-Ray's `ObjectBase` interface).
pub trait Geometry {
    /// Calls `hit(t, sub)` for every intersection of `ray` with the surface that the
    /// shape's own tolerances accept (POV-Ray `All_Intersections`), in the order POV-Ray
    /// pushes them on its intersection stack.
    fn intersections(&self, ray: &Ray, hit: &mut dyn FnMut(f64, u32));

    /// The hit POV-Ray's `Find_Intersection` keeps among [`Geometry::intersections`]: the
    /// nearest in `(t_min, limit)`; of equal distances the one reported last (it pops the
    /// stack from the top and replaces its best only by a strictly nearer hit).
    fn nearest(&self, ray: &Ray, t_min: f64, limit: f64) -> Option<(f64, u32)> {
        let mut best: Option<(f64, u32)> = None;
        self.intersections(ray, &mut |t, sub| {
            if t > t_min && t < limit && best.is_none_or(|(b, _)| t <= b) {
                best = Some((t, sub));
            }
        });
        best
    }

    /// Whether `ray` hits the surface at a distance in `(t_min, t_max)` (shadow rays).
    fn any(&self, ray: &Ray, t_min: f64, t_max: f64) -> bool {
        self.nearest(ray, t_min, t_max).is_some()
    }

    /// Whether world point `p` is inside the solid (POV-Ray `Inside`, before inversion).
    /// Shapes without an inside (triangles, discs' far side…) follow POV-Ray's answer.
    fn inside(&self, p: DVec3) -> bool;

    /// Unit world-space normal at surface point `p` of part `sub`, before it is turned
    /// to face the ray.
    fn normal(&self, p: DVec3, sub: u32) -> DVec3;

    /// World bounds; `None` for an infinite shape, which is tested on every ray outside
    /// the BVH, as POV-Ray keeps infinite objects out of its bounding hierarchy.
    fn bounds(&self) -> Option<Bounds>;

    /// The distances between which `ray` may be inside the solid or on its surface,
    /// grown by a margin far above rounding ([`padded_slab`]): no point of the ray outside
    /// them is accepted by [`Geometry::inside`] or reported by
    /// [`Geometry::intersections`]. Empty (`lo > hi`) when the ray misses the solid;
    /// `None` when the shape does not say. A CSG uses it to skip children that cannot
    /// matter; POV-Ray tests every child.
    fn span(&self, _ray: &Ray) -> Option<(f64, f64)> {
        None
    }

    /// Whether no segment of `pyramid` meets the surface at a distance from its apex of
    /// 1e-6 or more, far below the least at which a shadow ray accepts a hit
    /// (`MIN_ISECT_DEPTH`): none of an area light's shadow rays from the apex can hit the
    /// shape. False when the shape does not say.
    fn misses_pyramid(&self, _pyramid: &Pyramid) -> bool {
        false
    }

    /// Applies one transform statement `op` (whose matrix is `t`) by POV-Ray's rule for
    /// this shape: a sphere stays a sphere under a move or a uniform scale, a box keeps its
    /// corners under a move or a scale, anything else keeps a matrix.
    fn transform(&mut self, t: &Transform, op: &TransformOp);

    /// Called once the shape has every transform: builds what rendering needs (a mesh's
    /// BVH).
    fn prepare(&mut self) {}

    /// `inverse` on a shape that changes its own data (a plane turns its normal round);
    /// returns false for the others, whose object then flips the answer of
    /// [`Geometry::inside`] (POV-Ray's `INVERTED_FLAG`).
    fn invert(&mut self) -> bool {
        false
    }

    /// `sturm` (on or off) on a shape whose polynomial roots may be found by Sturm
    /// sequences; returns false for the others, which POV-Ray refuses it on (its
    /// `STURM_OK_OBJECT` test in `Parse_Object_Mods`).
    fn sturm(&mut self, _on: bool) -> bool {
        false
    }
}

/// Declares the table of shapes: the enum and its dispatch of every [`Geometry`] method.
macro_rules! shapes {
    ($($(#[$doc:meta])* $variant:ident($ty:ty),)*) => {
        /// Every primitive povrs renders.
        #[derive(Debug, Clone, PartialEq)]
        pub enum Shape {
            $($(#[$doc])* $variant($ty),)*
        }

        impl Geometry for Shape {
            #[inline]
            fn intersections(&self, ray: &Ray, hit: &mut dyn FnMut(f64, u32)) {
                match self { $(Shape::$variant(s) => s.intersections(ray, hit),)* }
            }
            #[inline]
            fn nearest(&self, ray: &Ray, t_min: f64, limit: f64) -> Option<(f64, u32)> {
                match self { $(Shape::$variant(s) => s.nearest(ray, t_min, limit),)* }
            }
            #[inline]
            fn any(&self, ray: &Ray, t_min: f64, t_max: f64) -> bool {
                match self { $(Shape::$variant(s) => s.any(ray, t_min, t_max),)* }
            }
            #[inline]
            fn inside(&self, p: DVec3) -> bool {
                match self { $(Shape::$variant(s) => s.inside(p),)* }
            }
            #[inline]
            fn normal(&self, p: DVec3, sub: u32) -> DVec3 {
                match self { $(Shape::$variant(s) => s.normal(p, sub),)* }
            }
            #[inline]
            fn span(&self, ray: &Ray) -> Option<(f64, f64)> {
                match self { $(Shape::$variant(s) => s.span(ray),)* }
            }
            fn bounds(&self) -> Option<Bounds> {
                match self { $(Shape::$variant(s) => s.bounds(),)* }
            }
            fn misses_pyramid(&self, pyramid: &Pyramid) -> bool {
                match self { $(Shape::$variant(s) => s.misses_pyramid(pyramid),)* }
            }
            fn transform(&mut self, t: &Transform, op: &TransformOp) {
                match self { $(Shape::$variant(s) => s.transform(t, op),)* }
            }
            fn prepare(&mut self) {
                match self { $(Shape::$variant(s) => s.prepare(),)* }
            }
            fn invert(&mut self) -> bool {
                match self { $(Shape::$variant(s) => s.invert(),)* }
            }
            fn sturm(&mut self, on: bool) -> bool {
                match self { $(Shape::$variant(s) => s.sturm(on),)* }
            }
        }
    };
}

shapes! {
    /// `sphere { }`
    Sphere(Sphere),
    /// `triangle { }` or `smooth_triangle { }`
    Triangle(Triangle),
    /// `mesh { }` or `mesh2 { }`
    Mesh(Box<Mesh>),
    /// `plane { }`
    Plane(Plane),
    /// `box { }`
    Box(BoxShape),
    /// `cone { }` and `cylinder { }`
    Cone(Cone),
    /// `disc { }`
    Disc(Disc),
    /// `torus { }`
    Torus(Torus),
    /// `quadric { }`
    Quadric(Quadric),
    /// `poly { }`, `cubic { }` or `quartic { }`
    Poly(Box<Poly>),
    /// `superellipsoid { }`
    Superellipsoid(Superellipsoid),
    /// `ovus { }`
    Ovus(Ovus),
    /// `bicubic_patch { }`
    BicubicPatch(Box<BicubicPatch>),
    /// `julia_fractal { }`
    JuliaFractal(Box<JuliaFractal>),
    /// `sor { }`
    Sor(Box<Sor>),
    /// `lathe { }`
    Lathe(Box<Lathe>),
    /// `prism { }`
    Prism(Box<Prism>),
    /// `blob { }`
    Blob(Box<Blob>),
    /// `sphere_sweep { }`
    SphereSweep(Box<SphereSweep>),
    /// `parametric { }`
    Parametric(Box<Parametric>),
    /// `isosurface { }`
    Isosurface(Box<Isosurface>),
    /// `polygon { }`
    Polygon(Box<Polygon>),
    /// `height_field { }`
    HeightField(Box<HeightField>),
    /// `text { }`
    Text(Box<Text>),
}

impl<T: Geometry + ?Sized> Geometry for Box<T> {
    #[inline]
    fn intersections(&self, ray: &Ray, hit: &mut dyn FnMut(f64, u32)) {
        (**self).intersections(ray, hit)
    }
    #[inline]
    fn nearest(&self, ray: &Ray, t_min: f64, limit: f64) -> Option<(f64, u32)> {
        (**self).nearest(ray, t_min, limit)
    }
    #[inline]
    fn any(&self, ray: &Ray, t_min: f64, t_max: f64) -> bool {
        (**self).any(ray, t_min, t_max)
    }
    fn inside(&self, p: DVec3) -> bool {
        (**self).inside(p)
    }
    fn normal(&self, p: DVec3, sub: u32) -> DVec3 {
        (**self).normal(p, sub)
    }
    fn span(&self, ray: &Ray) -> Option<(f64, f64)> {
        (**self).span(ray)
    }
    fn bounds(&self) -> Option<Bounds> {
        (**self).bounds()
    }
    fn misses_pyramid(&self, pyramid: &Pyramid) -> bool {
        (**self).misses_pyramid(pyramid)
    }
    fn transform(&mut self, t: &Transform, op: &TransformOp) {
        (**self).transform(t, op)
    }
    fn prepare(&mut self) {
        (**self).prepare()
    }
    fn invert(&mut self) -> bool {
        (**self).invert()
    }
    fn sturm(&mut self, on: bool) -> bool {
        (**self).sturm(on)
    }
}

/// A ray moved into a shape's own space by the inverse of `t`: origin and direction, the
/// direction left unnormalised (distances along it are world distances).
#[inline]
pub fn local_ray(t: &Transform, ray: &Ray) -> (DVec3, DVec3) {
    (t.inverse_point(ray.origin), t.inverse_vector(ray.direction))
}

/// Composes `t` after an optional existing transform.
pub fn compose(existing: &mut Option<Transform>, t: &Transform) {
    *existing = Some(match existing {
        None => *t,
        Some(old) => old.then(t),
    });
}

/// How much [`Geometry::span`] grows a solid, relative to the largest magnitude involved:
/// far above the rounding of a hit point or of an inside test (about 1e-15 of it), so
/// that a span never excludes a point POV-Ray's tests would accept.
pub const SPAN_MARGIN: f64 = 1e-7;

/// The distances between which the ray `o + t·d` may be in the box `lo..hi` grown by
/// [`SPAN_MARGIN`]; empty (`lo > hi`) when it misses. A direction component of zero gives
/// infinite distances, or NaN for an origin on a grown face; `f64::min` and `max` drop a
/// NaN, so such a ray, which runs outside the box itself, gets an empty span.
#[inline]
pub fn padded_slab(o: DVec3, d: DVec3, lo: DVec3, hi: DVec3) -> (f64, f64) {
    let m = lo.abs().max(hi.abs()).max(o.abs()).max_element();
    let pad = DVec3::splat(SPAN_MARGIN * (1.0 + m));
    let inv = d.recip();
    let a = (lo - pad - o) * inv;
    let b = (hi + pad - o) * inv;
    (a.min(b).max_element(), a.max(b).min_element())
}
