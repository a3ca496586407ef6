//! `blob { threshold T  sphere { … }  cylinder { … } }` (POV-Ray `blob.cpp`): the points
//! where the summed field of the components exceeds the threshold. Each component adds
//! `strength · (1 − r²/R²)²` inside its radius `R` (`r` the distance from its centre or
//! axis); a cylinder is kept as three parts, the cylinder and a hemisphere at each end,
//! as POV-Ray's `Make_Blob` splits it. Along a ray the field is a quartic on every stretch
//! between the points where a component starts or stops acting; each stretch is solved
//! by the shared polynomial solver.

use glam::DVec3;

use super::{Bounds, Geometry};
use crate::scene::geometry::{EPSILON, MAX_DISTANCE, Ray};
use crate::scene::polysolve::{MAX_ORDER, solve_polynomial};
use crate::scene::transform::{Transform, coordinate_transform};
use crate::sdl::ast::{BlobComponentModifier, BlobComponentShape, BlobNode, TransformOp};

/// Smallest world distance a blob hit is accepted at (`blob.cpp`'s `DEPTH_TOLERANCE`).
const BLOB_DEPTH_TOLERANCE: f64 = 1e-2;
/// Margin below the threshold still counted inside (`blob.cpp`'s `INSIDE_TOLERANCE`).
const INSIDE_TOLERANCE: f64 = 1e-6;
/// The root tolerance handed to the solver (`All_Intersections`' `1.0e-11`).
const ROOT_TOLERANCE: f64 = 1e-11;
/// POV-Ray's `SMALL_TOLERANCE`: a first interval closer than this starts at the origin.
const SMALL_TOLERANCE: f64 = 1e-3;
/// POV-Ray's `BOUND_HUGE`.
const BOUND_HUGE: f64 = 2e10;

/// What a blob element is (POV-Ray's `BLOB_SPHERE`, `BLOB_ELLIPSOID`, …).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ElementKind {
    /// A sphere about `origin`, moved and scaled uniformly without a matrix.
    Sphere,
    /// A sphere about `origin` in the space of its own transform.
    Ellipsoid,
    /// The `z ≤ 0` half of a sphere about the origin of a cylinder's space.
    BaseHemisphere,
    /// The `z ≥ len` half of a sphere about `(0, 0, len)` of a cylinder's space.
    ApexHemisphere,
    /// The cylinder `x² + y² ≤ R²`, `0 ≤ z ≤ len` of its own space.
    Cylinder,
}

/// One field element of a blob (POV-Ray `Blob_Element`).
#[derive(Debug, Clone, PartialEq)]
pub struct BlobElement {
    /// The element's kind.
    pub kind: ElementKind,
    /// Centre of a sphere or ellipsoid (in the element's own space for the latter).
    pub origin: DVec3,
    /// Length of a cylinder (and of the cylinder its hemispheres close).
    pub len: f64,
    /// Squared radius.
    pub rad2: f64,
    /// The field `c₀·r⁴ + c₁·r² + c₂` inside the radius: `S/R⁴`, `−2S/R²`, `S`.
    pub coeffs: [f64; 3],
    /// Element space → blob space (none for a [`ElementKind::Sphere`]).
    pub transform: Option<Transform>,
    /// The component's own texture: an index into the object's `texture_list`, or −1
    /// for the blob's texture (POV-Ray's `Element_Texture` entry, `NULL` for none).
    pub texture: i32,
}

impl BlobElement {
    /// A spherical component of `radius` and `strength` about `center` (POV-Ray
    /// `Parse_Blob`'s `sphere`; its coefficients are set by [`Blob::new`]).
    pub fn sphere(center: DVec3, radius: f64, strength: f64) -> BlobElement {
        BlobElement {
            kind: ElementKind::Sphere,
            origin: center,
            len: 0.0,
            rad2: radius * radius,
            coeffs: [0.0, 0.0, strength],
            transform: None,
            texture: -1,
        }
    }

    /// A cylindrical component from `base` to `apex` (POV-Ray `Parse_Blob`'s `cylinder`:
    /// the axis becomes the z axis of the element's space by
    /// `Compute_Coordinate_Transform`); `None` when the ends are closer than ε.
    pub fn cylinder(base: DVec3, apex: DVec3, radius: f64, strength: f64) -> Option<BlobElement> {
        let axis = apex - base;
        let len = axis.length();
        if len < EPSILON {
            return None;
        }
        let axis = axis * (1.0 / len);
        Some(BlobElement {
            kind: ElementKind::Cylinder,
            origin: DVec3::ZERO,
            len,
            rad2: radius * radius,
            coeffs: [0.0, 0.0, strength],
            transform: Some(coordinate_transform(base, axis, 1.0, 1.0)),
            texture: -1,
        })
    }

    /// Applies a component's own `translate`, `rotate`, `scale`, `transform` or `matrix`
    /// (POV-Ray `Translate_Blob_Element`, `Rotate_Blob_Element`, `Scale_Blob_Element`,
    /// `Transform_Blob_Element`): a sphere stays a sphere under a move, a rotation or a
    /// uniform scale and becomes an ellipsoid with a matrix otherwise.
    pub fn apply(&mut self, t: &Transform, op: &TransformOp) {
        if self.transform.is_none() {
            match *op {
                TransformOp::Translate(v) => {
                    self.origin += v;
                    return;
                }
                TransformOp::Rotate(_) => {
                    self.origin = t.point(self.origin);
                    return;
                }
                TransformOp::Scale(s) if s.x == s.y && s.x == s.z => {
                    self.origin *= s.x;
                    self.rad2 *= s.x * s.x;
                    return;
                }
                _ => {
                    self.kind = ElementKind::Ellipsoid;
                    self.transform = Some(Transform::IDENTITY);
                }
            }
        }
        super::compose(&mut self.transform, t);
    }

    /// The element's own transform (identity for a plain sphere).
    #[inline]
    fn space(&self) -> &Transform {
        self.transform.as_ref().unwrap_or(&Transform::IDENTITY)
    }

    /// Where the ray `p + t·d` (blob space, `d` a unit vector) is within the element's
    /// reach, `(tmin, tmax)`, ends nearer than `mindist` moved to 0; `None` when it misses
    /// or the stretch is empty (POV-Ray `intersect_element`).
    fn reach(&self, p: DVec3, d: DVec3, mindist: f64) -> Option<(f64, f64)> {
        match self.kind {
            ElementKind::Sphere => sphere_reach(p - self.origin, d, self.rad2, 1.0, mindist),
            ElementKind::Ellipsoid => {
                let t = self.space();
                let pp = t.inverse_point(p);
                let dd = t.inverse_vector(d);
                let len = dd.length();
                let dd = dd * (1.0 / len);
                sphere_reach(pp - self.origin, dd, self.rad2, len, mindist)
            }
            ElementKind::BaseHemisphere | ElementKind::ApexHemisphere => {
                self.hemisphere_reach(p, d, mindist)
            }
            ElementKind::Cylinder => self.cylinder_reach(p, d, mindist),
        }
    }

    /// POV-Ray `intersect_hemisphere`: the sphere's chord, cut at the plane that closes
    /// the hemisphere.
    fn hemisphere_reach(&self, p: DVec3, d: DVec3, mindist: f64) -> Option<(f64, f64)> {
        let t = self.space();
        let mut pp = t.inverse_point(p);
        let dd = t.inverse_vector(d);
        let len = dd.length();
        let dd = dd * (1.0 / len);
        let base = self.kind == ElementKind::BaseHemisphere;
        if !base {
            pp.z -= self.len;
        }
        let b = pp.dot(dd);
        let c = pp.dot(pp);
        let disc = b * b - c + self.rad2;
        if disc < EPSILON {
            return None;
        }
        let disc = disc.sqrt();
        let mut tmax = -b + disc;
        let mut tmin = -b - disc;
        if tmax < tmin {
            std::mem::swap(&mut tmin, &mut tmax);
        }
        let z1 = pp.z + tmin * dd.z;
        let z2 = pp.z + tmax * dd.z;
        // `inside1`, `inside2`: the chord's ends on the cylinder's side of the plane.
        let (inside1, inside2) = if base {
            (z1 >= 0.0, z2 >= 0.0)
        } else {
            (z1 <= 0.0, z2 <= 0.0)
        };
        if inside1 && inside2 {
            return None;
        }
        if !inside1 && !inside2 {
            return Some((tmin / len, tmax / len));
        }
        let tp = -pp.z / dd.z;
        let tp = if tp < mindist { 0.0 } else { tp };
        if inside1 {
            tmin = tp;
        } else {
            tmax = tp;
        }
        Some((tmin / len, tmax / len))
    }

    /// POV-Ray `intersect_cylinder`: the extreme distances at which the ray crosses the
    /// cylinder's wall or its end discs.
    fn cylinder_reach(&self, p: DVec3, d: DVec3, mindist: f64) -> Option<(f64, f64)> {
        let t = self.space();
        let pp = t.inverse_point(p);
        let dd = t.inverse_vector(d);
        let len = dd.length();
        let dd = dd * (1.0 / len);
        let mut tmin = BOUND_HUGE;
        let mut tmax = -BOUND_HUGE;
        let mut take = |k: f64| {
            if k < tmin {
                tmin = k;
            }
            if k > tmax {
                tmax = k;
            }
        };
        let a = dd.x * dd.x + dd.y * dd.y;
        if a > EPSILON {
            let b = pp.x * dd.x + pp.y * dd.y;
            let c = pp.x * pp.x + pp.y * pp.y - self.rad2;
            let disc = b * b - a * c;
            if disc > EPSILON {
                let disc = disc.sqrt();
                for k in [(-b + disc) / a, (-b - disc) / a] {
                    let w = pp.z + k * dd.z;
                    if w >= 0.0 && w <= self.len {
                        take(k);
                    }
                }
            }
        }
        if dd.z.abs() > EPSILON {
            for k in [-pp.z / dd.z, (self.len - pp.z) / dd.z] {
                let u = pp.x + k * dd.x;
                let v = pp.y + k * dd.y;
                if u * u + v * v <= self.rad2 {
                    take(k);
                }
            }
        }
        let mut tmin = tmin / len;
        let mut tmax = tmax / len;
        if tmin < mindist {
            tmin = 0.0;
        }
        if tmax < mindist {
            tmax = 0.0;
        }
        (tmin < tmax).then_some((tmin, tmax))
    }

    /// The element's quartic along `p + t·d` (blob space; `t2 = d·d` for a sphere, which
    /// POV-Ray takes as the square of the interval scale): its coefficients, highest
    /// first (the `switch` in POV-Ray `All_Intersections`).
    fn ray_coeffs(&self, p: DVec3, d: DVec3, scale: f64) -> [f64; 5] {
        let (t0, t1, t2) = match self.kind {
            ElementKind::Sphere => {
                let v = p - self.origin;
                (v.dot(v), v.dot(d), scale * scale)
            }
            ElementKind::Ellipsoid => {
                let t = self.space();
                let v = t.inverse_point(p) - self.origin;
                let dd = t.inverse_vector(d);
                (v.dot(v), v.dot(dd), dd.dot(dd))
            }
            ElementKind::BaseHemisphere | ElementKind::ApexHemisphere => {
                let t = self.space();
                let mut pp = t.inverse_point(p);
                let dd = t.inverse_vector(d);
                if self.kind == ElementKind::ApexHemisphere {
                    pp.z -= self.len;
                }
                (pp.dot(pp), pp.dot(dd), dd.dot(dd))
            }
            ElementKind::Cylinder => {
                let t = self.space();
                let pp = t.inverse_point(p);
                let dd = t.inverse_vector(d);
                (
                    pp.x * pp.x + pp.y * pp.y,
                    pp.x * dd.x + pp.y * dd.y,
                    dd.x * dd.x + dd.y * dd.y,
                )
            }
        };
        let [c0, c1, c2] = self.coeffs;
        [
            c0 * t2 * t2,
            4.0 * c0 * t1 * t2,
            2.0 * c0 * (2.0 * t1 * t1 + t0 * t2) + c1 * t2,
            2.0 * t1 * (2.0 * c0 * t0 + c1),
            t0 * (c0 * t0 + c1) + c2,
        ]
    }

    /// The squared distance the field of the element is measured by at blob-space `p`
    /// and the vector whose direction it grows along (element space), when `p` is within
    /// reach; `strict` is the sphere's `<` test (the others use `≤`).
    fn local(&self, p: DVec3, strict: bool) -> Option<(f64, DVec3)> {
        match self.kind {
            ElementKind::Sphere | ElementKind::Ellipsoid => {
                let v = match self.kind {
                    ElementKind::Sphere => p - self.origin,
                    _ => self.space().inverse_point(p) - self.origin,
                };
                let r2 = v.dot(v);
                let within = if strict {
                    r2 < self.rad2
                } else {
                    r2 <= self.rad2
                };
                within.then_some((r2, v))
            }
            ElementKind::BaseHemisphere => {
                let pp = self.space().inverse_point(p);
                if pp.z > 0.0 {
                    return None;
                }
                let r2 = pp.dot(pp);
                (r2 <= self.rad2).then_some((r2, pp))
            }
            ElementKind::ApexHemisphere => {
                let mut pp = self.space().inverse_point(p);
                pp.z -= self.len;
                if pp.z < 0.0 {
                    return None;
                }
                let r2 = pp.dot(pp);
                (r2 <= self.rad2).then_some((r2, pp))
            }
            ElementKind::Cylinder => {
                let mut pp = self.space().inverse_point(p);
                if pp.z < 0.0 || pp.z > self.len {
                    return None;
                }
                let r2 = pp.x * pp.x + pp.y * pp.y;
                pp.z = 0.0;
                (r2 <= self.rad2).then_some((r2, pp))
            }
        }
    }

    /// The element's field at blob-space `p` (POV-Ray `calculate_element_field`).
    pub fn field(&self, p: DVec3) -> f64 {
        match self.local(p, true) {
            Some((r2, _)) => r2 * (r2 * self.coeffs[0] + self.coeffs[1]) + self.coeffs[2],
            None => 0.0,
        }
    }

    /// Adds the element's share of the (unnormalised) normal at blob-space `p` to `sum`
    /// (POV-Ray `element_normal`).
    fn add_normal(&self, p: DVec3, sum: &mut DVec3) {
        if let Some((r2, v)) = self.local(p, false) {
            let val = -2.0 * self.coeffs[0] * r2 - self.coeffs[1];
            let v = match self.kind {
                ElementKind::Sphere => v,
                _ => self.space().normal(v),
            };
            *sum += val * v;
        }
    }

    /// Centre and squared radius of the sphere the element acts within, in blob space
    /// (POV-Ray `get_element_bounding_sphere`).
    fn bounding_sphere(&self) -> (DVec3, f64) {
        let (c, r2) = match self.kind {
            ElementKind::Sphere | ElementKind::Ellipsoid => (self.origin, self.rad2),
            ElementKind::BaseHemisphere => (DVec3::ZERO, self.rad2),
            ElementKind::ApexHemisphere => (DVec3::new(0.0, 0.0, self.len), self.rad2),
            ElementKind::Cylinder => {
                let h = 0.5 * self.len;
                (DVec3::new(0.0, 0.0, h), self.rad2 + h * h)
            }
        };
        match &self.transform {
            None => (c, r2),
            Some(t) => {
                // POV-Ray keeps boxes in single precision.
                let r = r2.sqrt() as f32 as f64;
                let (lo, hi) = t.bounds(DVec3::ZERO, DVec3::splat(r));
                let l = hi - lo;
                let r = (l.x as f32)
                    .abs()
                    .max((l.y as f32).abs())
                    .max((l.z as f32).abs()) as f64;
                (t.point(c), r * r + EPSILON)
            }
        }
    }
}

/// The chord of the sphere of squared radius `rad2` about the origin along `v + t·d`
/// (`d` a unit vector), divided by `len`, with the ends nearer than `mindist` moved to 0
/// (POV-Ray `intersect_sphere` and `intersect_ellipsoid`).
fn sphere_reach(v: DVec3, d: DVec3, rad2: f64, len: f64, mindist: f64) -> Option<(f64, f64)> {
    let b = v.dot(d);
    let c = v.dot(v);
    let disc = b * b - c + rad2;
    if disc < EPSILON {
        return None;
    }
    let disc = disc.sqrt();
    let mut tmax = (-b + disc) / len;
    if tmax < mindist {
        tmax = 0.0;
    }
    let mut tmin = (-b - disc) / len;
    if tmin < mindist {
        tmin = 0.0;
    }
    if tmax == tmin {
        return None;
    }
    if tmax < tmin {
        std::mem::swap(&mut tmin, &mut tmax);
    }
    Some((tmin, tmax))
}

/// Where along the ray an element starts (`exit` false) or stops acting (POV-Ray
/// `Blob_Interval_Struct`).
#[derive(Debug, Clone, Copy)]
struct Interval {
    /// Whether the element stops acting here.
    exit: bool,
    /// Distance along the ray.
    bound: f64,
    /// Index of the element.
    element: u32,
}

/// Per-thread scratch space for [`Blob::trace`]: the interval list and the elements'
/// quartics, kept between rays so that tracing allocates nothing once they have grown.
type Scratch = (Vec<Interval>, Vec<[f64; 5]>);

thread_local! {
    static SCRATCH: std::cell::RefCell<Scratch> = const {
        std::cell::RefCell::new((Vec::new(), Vec::new()))
    };
}

/// A blob: its threshold and elements, in POV-Ray's order (the components in reverse
/// order of writing, each cylinder followed by its base and apex hemispheres).
#[derive(Debug, Clone, PartialEq)]
pub struct Blob {
    /// The field value the surface lies at.
    pub threshold: f64,
    /// The elements.
    pub elements: Vec<BlobElement>,
    /// Blob space → world, when the blob was transformed.
    pub transform: Option<Transform>,
    /// Whether the quartics are solved by Sturm sequences (`sturm`).
    pub sturm: bool,
    /// Whether a component has a texture of its own (POV-Ray's `MULTITEXTURE_FLAG`).
    multi_texture: bool,
}

impl Blob {
    /// The blob of `components` as written (POV-Ray `Parse_Blob`, which links them in
    /// reverse, and `Make_Blob`, which sets each field's coefficients from its strength
    /// and radius and closes every cylinder with two hemispheres).
    pub fn new(threshold: f64, components: Vec<BlobElement>) -> Blob {
        let mut elements = Vec::with_capacity(components.len() * 3);
        for mut e in components.into_iter().rev() {
            let s = e.coeffs[2];
            let rad2 = e.rad2;
            e.coeffs = [s / (rad2 * rad2), -(2.0 * s) / rad2, s];
            let cylinder = e.kind == ElementKind::Cylinder;
            elements.push(e.clone());
            if cylinder {
                for kind in [ElementKind::BaseHemisphere, ElementKind::ApexHemisphere] {
                    let mut h = e.clone();
                    h.kind = kind;
                    elements.push(h);
                }
            }
        }
        let multi_texture = elements.iter().any(|e| e.texture >= 0);
        Blob {
            threshold,
            elements,
            transform: None,
            sturm: false,
            multi_texture,
        }
    }

    /// The blob a parsed `blob { }` describes: each component with its own transforms
    /// applied in order (POV-Ray `Parse_Blob`, `Parse_Blob_Element_Mods`), and the
    /// texture of component `i` set to `textures[i]` (an index into the object's
    /// `texture_list`, −1 for none; missing entries count as none). A component's
    /// texture, pigment, normal and finish are read by the build stage, which gives
    /// the indices.
    pub fn from_node(node: &BlobNode, textures: &[i32]) -> Result<Blob, &'static str> {
        let mut components = Vec::with_capacity(node.components.len());
        for (i, c) in node.components.iter().enumerate() {
            let mut e = match c.shape {
                BlobComponentShape::Sphere { center, radius } => {
                    BlobElement::sphere(center, radius, c.strength)
                }
                BlobComponentShape::Cylinder { base, apex, radius } => {
                    BlobElement::cylinder(base, apex, radius, c.strength)
                        .ok_or("degenerate cylindrical component in blob")?
                }
            };
            for m in &c.modifiers {
                if let BlobComponentModifier::Transform(op) = &m.value {
                    e.apply(&Transform::from_op(op), op);
                }
            }
            e.texture = textures.get(i).copied().unwrap_or(-1);
            components.push(e);
        }
        Ok(Blob::new(node.threshold, components))
    }

    /// World point `p` in the blob's own space.
    #[inline]
    pub fn local_point(&self, p: DVec3) -> DVec3 {
        match &self.transform {
            Some(t) => t.inverse_point(p),
            None => p,
        }
    }

    /// Whether a component has a texture of its own (POV-Ray's `MULTITEXTURE_FLAG`):
    /// the blob's surface then blends the textures by the elements' fields.
    pub fn multi_textured(&self) -> bool {
        self.multi_texture
    }

    /// The textures acting at blob-space point `q` and their weights (POV-Ray
    /// `Blob::Determine_Textures`, stepping through the elements in order rather than
    /// through its bounding-sphere tree): every element whose field at `q` is not zero,
    /// weighted by the field's magnitude, the weights (single precision, as POV-Ray's
    /// `COLC`) then scaled to sum to 1. Each entry is `(weight, texture)`, the texture an
    /// index into the object's `texture_list` or −1 for the blob's own.
    pub fn texture_weights(&self, q: DVec3, out: &mut smallvec::SmallVec<[(f32, i32); 8]>) {
        out.clear();
        for e in &self.elements {
            let density = e.field(q).abs();
            if density > 0.0 {
                out.push((density as f32, e.texture));
            }
        }
        if !out.is_empty() {
            let mut sum = 0.0f32;
            for w in out.iter() {
                sum += w.0;
            }
            let sum = 1.0 / sum;
            for w in out.iter_mut() {
                w.0 *= sum;
            }
        }
    }

    /// The ray in blob space: origin, unit direction and the length the world
    /// direction had there (1 without a transform).
    #[inline]
    fn blob_ray(&self, ray: &Ray) -> (DVec3, DVec3, f64) {
        match &self.transform {
            Some(t) => {
                let (p, d) = super::local_ray(t, ray);
                let len = d.length();
                (p, d * (1.0 / len), len)
            }
            None => (ray.origin, ray.direction, 1.0),
        }
    }

    /// The sorted list of where the elements start and stop acting along `p + t·d`
    /// (POV-Ray `determine_influences` without its bounding-sphere tree, with
    /// `insert_hit`: an entry goes before the first one it is not beyond).
    fn influences(&self, p: DVec3, d: DVec3, mindist: f64, list: &mut Vec<Interval>) {
        list.clear();
        for (i, e) in self.elements.iter().enumerate() {
            let Some((t0, t1)) = e.reach(p, d, mindist) else {
                continue;
            };
            let element = i as u32;
            let k = list
                .iter()
                .position(|v| t0 <= v.bound)
                .unwrap_or(list.len());
            let enter = Interval {
                exit: false,
                bound: t0,
                element,
            };
            let exit = Interval {
                exit: true,
                bound: t1,
                element,
            };
            if k < list.len() {
                list.insert(k, enter);
                let j = list[k + 1..]
                    .iter()
                    .position(|v| t1 <= v.bound)
                    .map_or(list.len(), |j| j + k + 1);
                list.insert(j, exit);
            } else {
                list.push(enter);
                list.push(exit);
            }
        }
    }

    /// POV-Ray `All_Intersections`: the ray is moved to the first interval and scaled so
    /// the last bound is 1; along the interval list the elements' quartics are summed as
    /// they start and subtracted as they stop acting, and every stretch whose Bernstein
    /// coefficients change sign is solved, its roots within the stretch reported as
    /// world distances in `(DEPTH_TOLERANCE, MAX_DISTANCE)`. With `first_only` (a blob
    /// that is not part of a CSG) the search ends after the first stretch with a hit.
    fn trace(&self, ray: &Ray, first_only: bool, hit: &mut dyn FnMut(f64, u32)) {
        SCRATCH.with(|s| match s.try_borrow_mut() {
            Ok(mut g) => {
                let (list, own) = &mut *g;
                self.trace_with(ray, first_only, list, own, hit)
            }
            Err(_) => self.trace_with(ray, first_only, &mut Vec::new(), &mut Vec::new(), hit),
        })
    }

    /// [`Blob::trace`] with its scratch space.
    fn trace_with(
        &self,
        ray: &Ray,
        first_only: bool,
        list: &mut Vec<Interval>,
        own: &mut Vec<[f64; 5]>,
        hit: &mut dyn FnMut(f64, u32),
    ) {
        let (mut p, mut d, len) = self.blob_ray(ray);
        self.influences(p, d, BLOB_DEPTH_TOLERANCE, list);
        if list.is_empty() {
            return;
        }
        let mut start = list[0].bound;
        if start < SMALL_TOLERANCE {
            start = 0.0;
        }
        for v in list.iter_mut() {
            v.bound -= start;
        }
        p += start * d;
        let mut scale = list[0].bound;
        for v in list.iter() {
            if v.bound > scale {
                scale = v.bound;
            }
        }
        if scale != 0.0 {
            d *= scale;
            for v in list.iter_mut() {
                v.bound /= scale;
            }
        } else {
            scale = 1.0;
        }
        own.clear();
        own.resize(self.elements.len(), [0.0; 5]);
        let mut coeffs = [0.0, 0.0, 0.0, 0.0, -self.threshold];
        let mut active = 0usize;
        let mut roots = [0.0; MAX_ORDER];
        for i in 0..list.len() {
            let v = list[i];
            let e = v.element as usize;
            if !v.exit {
                active += 1;
                own[e] = self.elements[e].ray_coeffs(p, d, scale);
                for (c, f) in coeffs.iter_mut().zip(own[e]) {
                    *c += f;
                }
            } else {
                for (c, f) in coeffs.iter_mut().zip(own[e]) {
                    *c -= f;
                }
                active -= 1;
                if active == 0 {
                    continue;
                }
            }
            if i + 1 < list.len() && (v.bound - list[i + 1].bound).abs() < EPSILON {
                continue;
            }
            let l = v.bound;
            let w = list[i + 1].bound - l;
            if !changes_sign(&coeffs, l, w) {
                continue;
            }
            let n = solve_polynomial(4, &coeffs, &mut roots, self.sturm, ROOT_TOLERANCE);
            let mut found = false;
            for &r in &roots[..n] {
                if r >= v.bound && r <= list[i + 1].bound {
                    let t = (r * scale + start) / len;
                    if t > BLOB_DEPTH_TOLERANCE && t < MAX_DISTANCE {
                        hit(t, 0);
                        found = true;
                    }
                }
            }
            if first_only && found {
                break;
            }
        }
    }

    /// The blob's field at blob-space `p` (POV-Ray `calculate_field_value`).
    pub fn field(&self, p: DVec3) -> f64 {
        let mut sum = 0.0;
        for e in &self.elements {
            sum += e.field(p);
        }
        sum
    }
}

/// Whether the quartic `coeffs` (highest first) may change sign on `[l, l + w]`: the
/// Bernstein coefficients of the polynomial moved to `[0, 1]` are not all of one sign
/// (the Bézier test in POV-Ray `All_Intersections`).
fn changes_sign(coeffs: &[f64; 5], l: f64, w: f64) -> bool {
    let c = coeffs;
    let n0 = c[0] * w * w * w * w;
    let n1 = (c[1] + 4.0 * c[0] * l) * w * w * w;
    let n2 = (3.0 * l * (2.0 * c[0] * l + c[1]) + c[2]) * w * w;
    let n3 = (2.0 * l * (2.0 * l * (c[0] * l + 0.75 * c[1]) + c[2]) + c[3]) * w;
    let n4 = l * (l * (l * (c[0] * l + c[1]) + c[2]) + c[3]) + c[4];
    let dk = [
        n4,
        n4 + 0.25 * n3,
        n4 + 0.50 * (n3 + n2 / 3.0),
        n4 + 0.50 * (1.5 * n3 + n2 + 0.5 * n1),
        n4 + n3 + n2 + n1 + n0,
    ];
    !(dk.iter().all(|&k| k >= 0.0) || dk.iter().all(|&k| k <= 0.0))
}

impl Geometry for Blob {
    /// Every stretch of the interval list is searched, as for a blob inside a CSG
    /// (POV-Ray `Blob::All_Intersections` with `IS_CHILD_OBJECT`).
    fn intersections(&self, ray: &Ray, hit: &mut dyn FnMut(f64, u32)) {
        self.trace(ray, false, hit);
    }

    /// The search ends after the first stretch with a hit, as POV-Ray's does for a blob
    /// that is not part of a CSG; of its hits the nearest in `(t_min, limit)` is kept,
    /// the last of equal ones.
    fn nearest(&self, ray: &Ray, t_min: f64, limit: f64) -> Option<(f64, u32)> {
        let mut best: Option<(f64, u32)> = None;
        self.trace(ray, true, &mut |t, sub| {
            if t > t_min && t < limit && best.is_none_or(|(b, _)| t <= b) {
                best = Some((t, sub));
            }
        });
        best
    }

    /// The field exceeds the threshold less `INSIDE_TOLERANCE` (POV-Ray `Blob::Inside`).
    fn inside(&self, p: DVec3) -> bool {
        let q = match &self.transform {
            Some(t) => t.inverse_point(p),
            None => p,
        };
        self.field(q) > self.threshold - INSIDE_TOLERANCE
    }

    /// The sum of the elements' field gradients, normalised (`x` when it vanishes), then
    /// carried to world space (POV-Ray `Blob::Normal`).
    fn normal(&self, p: DVec3, _: u32) -> DVec3 {
        let q = match &self.transform {
            Some(t) => t.inverse_point(p),
            None => p,
        };
        let mut n = DVec3::ZERO;
        for e in &self.elements {
            e.add_normal(q, &mut n);
        }
        let val = n.dot(n);
        let n = if val == 0.0 {
            DVec3::X
        } else {
            n * (1.0 / val.sqrt())
        };
        match &self.transform {
            Some(t) => t.normal(n).normalize(),
            None => n,
        }
    }

    /// The box around the bounding spheres of the elements of positive strength,
    /// transformed (POV-Ray `Blob::Compute_BBox`).
    fn bounds(&self) -> Option<Bounds> {
        let mut lo = DVec3::splat(BOUND_HUGE);
        let mut hi = DVec3::splat(-BOUND_HUGE);
        for e in &self.elements {
            if e.coeffs[2] > 0.0 {
                let (c, r2) = e.bounding_sphere();
                let r = r2.sqrt();
                lo = lo.min(c - r);
                hi = hi.max(c + r);
            }
        }
        if lo.x > hi.x {
            // Nothing of positive strength: an empty blob.
            lo = DVec3::ZERO;
            hi = DVec3::ZERO;
        }
        Some(match &self.transform {
            Some(t) => t.bounds(lo, hi),
            None => (lo, hi),
        })
    }

    /// Every transform is composed into the blob's matrix (POV-Ray `Blob::Transform`).
    fn transform(&mut self, t: &Transform, _: &TransformOp) {
        super::compose(&mut self.transform, t);
    }

    fn sturm(&mut self, on: bool) -> bool {
        self.sturm = on;
        true
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn hits(b: &Blob, r: &Ray) -> Vec<f64> {
        let mut v = Vec::new();
        b.intersections(r, &mut |t, _| v.push(t));
        v.sort_by(f64::total_cmp);
        v
    }

    /// Where a single sphere of radius `r` and strength `s` meets threshold `th`:
    /// `s(1 − d²/r²)² = th`.
    fn single_radius(r: f64, s: f64, th: f64) -> f64 {
        r * (1.0 - (th / s).sqrt()).sqrt()
    }

    #[test]
    fn single_sphere_component() {
        for sturm in [false, true] {
            let mut b = Blob::new(0.5, vec![BlobElement::sphere(DVec3::ZERO, 2.0, 1.0)]);
            b.sturm = sturm;
            let r = Ray::new(DVec3::new(0.0, 0.0, -5.0), DVec3::Z);
            let h = hits(&b, &r);
            let d = single_radius(2.0, 1.0, 0.5);
            assert_eq!(h.len(), 2, "{h:?}");
            assert!((h[0] - (5.0 - d)).abs() < 1e-7, "{h:?}");
            assert!((h[1] - (5.0 + d)).abs() < 1e-7, "{h:?}");
            assert!(b.inside(DVec3::ZERO));
            assert!(!b.inside(DVec3::new(0.0, 0.0, d + 0.01)));
            let n = b.normal(r.at(h[0]), 0);
            assert!((n - DVec3::NEG_Z).length() < 1e-9, "{n}");
            // The top-level search stops after the first stretch with a hit.
            let near = b.nearest(&r, 1e-4, f64::INFINITY).unwrap();
            assert!((near.0 - h[0]).abs() < 1e-12);
        }
    }

    #[test]
    fn negative_component_carves_a_hole() {
        let b = Blob::new(
            0.5,
            vec![
                BlobElement::sphere(DVec3::ZERO, 2.0, 1.0),
                BlobElement::sphere(DVec3::ZERO, 0.8, -2.0),
            ],
        );
        assert!(!b.inside(DVec3::ZERO));
        let r = Ray::new(DVec3::new(0.0, 0.0, -5.0), DVec3::Z);
        assert_eq!(hits(&b, &r).len(), 4);
        // Only the positive component bounds the blob.
        let (lo, hi) = b.bounds().unwrap();
        assert!(
            (lo + DVec3::splat(2.0)).length() < 1e-12 && (hi - DVec3::splat(2.0)).length() < 1e-12
        );
    }

    #[test]
    fn cylinder_component_is_three_elements() {
        let c = BlobElement::cylinder(
            DVec3::new(-2.0, 0.0, 0.0),
            DVec3::new(2.0, 0.0, 0.0),
            1.0,
            1.0,
        )
        .unwrap();
        let b = Blob::new(0.25, vec![c]);
        assert_eq!(b.elements.len(), 3);
        let d = single_radius(1.0, 1.0, 0.25);
        // Across the middle: the cylinder alone.
        let r = Ray::new(DVec3::new(0.0, 5.0, 0.0), DVec3::NEG_Y);
        let h = hits(&b, &r);
        assert_eq!(h.len(), 2, "{h:?}");
        assert!((h[0] - (5.0 - d)).abs() < 1e-7, "{h:?}");
        let n = b.normal(r.at(h[0]), 0);
        assert!((n - DVec3::Y).length() < 1e-9, "{n}");
        // Along the axis: the hemispheres close it.
        let r = Ray::new(DVec3::new(-5.0, 0.0, 0.0), DVec3::X);
        let h = hits(&b, &r);
        assert_eq!(h.len(), 2, "{h:?}");
        assert!((h[0] - (3.0 - d)).abs() < 1e-7, "{h:?}");
        assert!((h[1] - (7.0 + d)).abs() < 1e-7, "{h:?}");
        assert!(b.inside(DVec3::new(2.2, 0.0, 0.0)));
        assert!(!b.inside(DVec3::new(2.0 + d + 0.01, 0.0, 0.0)));
        assert!(BlobElement::cylinder(DVec3::ONE, DVec3::ONE, 1.0, 1.0).is_none());
    }

    #[test]
    fn component_and_blob_transforms() {
        let mut e = BlobElement::sphere(DVec3::ZERO, 1.0, 1.0);
        let op = TransformOp::Scale(DVec3::splat(2.0));
        e.apply(&Transform::from_op(&op), &op);
        assert_eq!(e.kind, ElementKind::Sphere);
        assert_eq!(e.rad2, 4.0);
        let op = TransformOp::Scale(DVec3::new(1.0, 2.0, 1.0));
        e.apply(&Transform::from_op(&op), &op);
        assert_eq!(e.kind, ElementKind::Ellipsoid);
        let mut b = Blob::new(0.5, vec![e]);
        let op = TransformOp::Translate(DVec3::new(0.0, 0.0, 10.0));
        b.transform(&Transform::from_op(&op), &op);
        let d = single_radius(2.0, 1.0, 0.5);
        let r = Ray::new(DVec3::new(0.0, -10.0, 10.0), DVec3::Y);
        let h = hits(&b, &r);
        assert_eq!(h.len(), 2, "{h:?}");
        assert!((h[0] - (10.0 - 2.0 * d)).abs() < 1e-7, "{h:?}");
        let n = b.normal(r.at(h[0]), 0);
        assert!((n - DVec3::NEG_Y).length() < 1e-9, "{n}");
        assert!(b.inside(DVec3::new(0.0, 0.0, 10.0)));
        let (lo, hi) = b.bounds().unwrap();
        assert!(
            lo.z < 8.0 && hi.z > 12.0 && lo.y <= -4.0 && hi.y >= 4.0,
            "{lo} {hi}"
        );
    }

    #[test]
    fn two_spheres_merge_between() {
        let b = Blob::new(
            0.6,
            vec![
                BlobElement::sphere(DVec3::new(-0.75, 0.0, 0.0), 1.5, 1.0),
                BlobElement::sphere(DVec3::new(0.75, 0.0, 0.0), 1.5, 1.0),
            ],
        );
        // Each alone would not reach the midpoint's threshold; together they do.
        let one = Blob::new(0.6, vec![BlobElement::sphere(DVec3::ZERO, 1.5, 1.0)]);
        assert!(one.field(DVec3::new(0.75, 0.0, 0.0)) < 0.6);
        assert!(b.inside(DVec3::ZERO));
        let r = Ray::new(DVec3::new(0.0, 5.0, 0.0), DVec3::NEG_Y);
        assert_eq!(hits(&b, &r).len(), 2);
    }
}
