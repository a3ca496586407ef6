//! Objects: a shape or a CSG of objects, with its textures, flags, clipping and bounding
//! objects (POV-Ray `ObjectBase`, `csg.cpp`, `objects.cpp`).

use glam::DVec3;
use smallvec::SmallVec;

use super::geometry::{Pyramid, Ray};
use super::interior::Interior;
use super::shape::{Bounds, Geometry, Shape};
use super::texture::Texture;

/// The object flags POV-Ray's parser sets (`NO_SHADOW_FLAG`, …).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct ObjectFlags {
    /// `no_shadow`: casts no shadow.
    pub no_shadow: bool,
    /// `no_image`: unseen by camera rays.
    pub no_image: bool,
    /// `no_reflection`: unseen in reflections.
    pub no_reflection: bool,
    /// `double_illuminate`: lit on both sides.
    pub double_illuminate: bool,
    /// `hollow`.
    pub hollow: bool,
    /// `inverse`: a shape's inside test is negated (a plane turns itself round instead);
    /// on a CSG, whose kind was morphed, it only keeps the CSG out of bounding-box
    /// overlaps, as in POV-Ray.
    pub inverted: bool,
    /// The `light_group` whose lights light the object (the innermost one), an index
    /// into [`Scene::light_groups`](super::Scene::light_groups).
    pub light_group: Option<u32>,
    /// In a `light_group` without `global_lights`: the scene's lights do not light it.
    pub no_global_lights: bool,
}

/// The kind of a CSG.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum CsgKind {
    /// `union`: every child's surface.
    Union,
    /// `merge`: the surfaces of the children not inside another child.
    Merge,
    /// `intersection` (and `difference`, whose later children are inverted): the
    /// surfaces of each child inside all the others.
    Intersection {
        /// Written as `difference`.
        difference: bool,
    },
}

/// What an object is made of. Most objects are shapes, kept in place: boxing them
/// would add an indirection to every intersection test.
#[allow(clippy::large_enum_variant)]
#[derive(Debug, Clone, PartialEq)]
pub enum ObjectKind {
    /// A primitive.
    Shape(Shape),
    /// A CSG of objects.
    Csg(CsgKind, Vec<Object>),
}

/// A renderable object: geometry plus appearance.
#[derive(Debug, Clone, PartialEq)]
pub struct Object {
    /// A shape or a CSG.
    pub kind: ObjectKind,
    /// Appearance (for a CSG, what its children without a texture were given).
    pub texture: Texture,
    /// `interior_texture`: the texture seen from inside.
    pub interior_texture: Option<Texture>,
    /// What is inside: index of refraction and fading.
    pub interior: Interior,
    /// A mesh's own textures (`texture_list`), selected per triangle.
    pub texture_list: Vec<Texture>,
    /// Flags.
    pub flags: ObjectFlags,
    /// `clipped_by { }`: only the parts inside all of these are kept.
    pub clip: Vec<Object>,
    /// `bounded_by { }`: rays that miss all of these skip the object.
    pub bound: Vec<Object>,
    /// World bounds; `None` when infinite.
    pub bbox: Option<Bounds>,
    /// Whether an intersection test of the object, or of a part of it, depends on the
    /// tests its thread ran before ([`history_of`]); set when the object is made.
    pub history: bool,
}

/// Whether an object made of `kind`, `clip` and `bound` has tests that depend on the tests
/// its thread ran before: an isosurface keeps POV-Ray's per-thread root cache, and a Julia
/// fractal works in a per-thread orbit buffer. Such objects are tested exactly as POV-Ray's
/// CSG and povrs's tree did before their shortcuts, which skip or reorder tests.
pub fn history_of(kind: &ObjectKind, clip: &[Object], bound: &[Object]) -> bool {
    let own = match kind {
        ObjectKind::Shape(s) => matches!(s, Shape::Isosurface(_) | Shape::JuliaFractal(_)),
        ObjectKind::Csg(_, children) => children.iter().any(|c| c.history),
    };
    own || clip.iter().chain(bound).any(|o| o.history)
}

/// One intersection of a ray with a primitive of an object (an entry of POV-Ray's
/// intersection stack).
#[derive(Debug, Clone, Copy)]
pub struct Isect<'a> {
    /// World distance along the ray.
    pub t: f64,
    /// World point.
    pub point: DVec3,
    /// Part of the primitive (see [`Geometry::intersections`]).
    pub sub: u32,
    /// The primitive hit.
    pub object: &'a Object,
}

/// The textures a blob blends at a point: each with its weight and the point at which
/// it evaluates its patterns ([`Object::blended_textures`]).
pub type BlendedTextures<'a> = SmallVec<[(f32, &'a Texture, DVec3); 8]>;

/// An intersection stack: on the machine stack for the few hits a ray usually has.
pub type Isects<'a> = SmallVec<[Isect<'a>; 16]>;

/// Keeps the entries of `list` from `start` on that satisfy `keep`, then reverses them:
/// POV-Ray moves a child's hits from a local stack to its own by popping, which turns
/// their order round.
fn filter_reversed<'a>(list: &mut Isects<'a>, start: usize, keep: impl Fn(&Isect<'a>) -> bool) {
    let mut w = start;
    for r in start..list.len() {
        if keep(&list[r]) {
            list[w] = list[r];
            w += 1;
        }
    }
    list.truncate(w);
    list[start..].reverse();
}

/// The span of `ray` in CSG child `c` ([`Geometry::span`]), when its shape gives one and
/// neither clipping nor bounding objects change what it reports or holds.
#[inline(always)]
fn child_span(c: &Object, ray: &Ray) -> Option<(f64, f64)> {
    match &c.kind {
        ObjectKind::Shape(s) if c.clip.is_empty() && c.bound.is_empty() => s.span(ray),
        _ => None,
    }
}

/// Whether child `c` of a CSG of kind `kind` bounds its window: a child of an
/// intersection (or difference) that is not inverted, every hit the CSG keeps being
/// inside it.
#[inline]
fn bounds_window(kind: CsgKind, c: &Object) -> bool {
    matches!(kind, CsgKind::Intersection { .. }) && !c.flags.inverted
}

/// The part of `range` where a hit of the CSG may lie: for an intersection (or
/// difference), within the span of each child that bounds the window
/// ([`bounds_window`]) and gives one. `None` when that part is empty, and so the CSG is
/// missed.
#[inline]
fn csg_window(
    kind: CsgKind,
    children: &[Object],
    ray: &Ray,
    range: (f64, f64),
) -> Option<(f64, f64)> {
    let mut window = range;
    if matches!(kind, CsgKind::Intersection { .. }) {
        for c in children {
            if bounds_window(kind, c)
                && let Some((a, b)) = child_span(c, ray)
            {
                window = (window.0.max(a), window.1.min(b));
                if window.0 > window.1 {
                    return None;
                }
            }
        }
    }
    Some(window)
}

/// Whether child `c` of a CSG may give a hit in `window` not beyond `before`: all its hits
/// lie in its span. A child that bounds the window ([`bounds_window`]) has a span around
/// the window already.
#[inline]
fn child_may_hit(kind: CsgKind, c: &Object, ray: &Ray, window: (f64, f64), before: f64) -> bool {
    if window.0 > before {
        return false;
    }
    if bounds_window(kind, c) {
        return true;
    }
    child_span(c, ray).is_none_or(|(a, b)| a <= window.1.min(before) && b >= window.0)
}

impl Object {
    /// A primitive with the default texture and no flags, ready to render.
    pub fn from_shape(mut shape: Shape) -> Object {
        shape.prepare();
        let bbox = shape.bounds();
        let mut texture = Texture::default();
        texture.finalize();
        let kind = ObjectKind::Shape(shape);
        Object {
            history: history_of(&kind, &[], &[]),
            kind,
            texture,
            interior_texture: None,
            interior: Interior {
                ior: 1.0,
                ..Interior::default()
            },
            texture_list: Vec::new(),
            flags: ObjectFlags::default(),
            clip: Vec::new(),
            bound: Vec::new(),
            bbox,
        }
    }

    /// The shape of a primitive object.
    #[inline]
    pub fn shape(&self) -> Option<&Shape> {
        match &self.kind {
            ObjectKind::Shape(s) => Some(s),
            ObjectKind::Csg(..) => None,
        }
    }

    /// The texture of part `sub` (a mesh triangle may have its own).
    #[inline]
    pub fn texture_for(&self, sub: u32) -> &Texture {
        if let ObjectKind::Shape(Shape::Mesh(m)) = &self.kind
            && let Some(t) = m.triangles.get(sub as usize)
            && t.texture >= 0
        {
            return &self.texture_list[t.texture as usize];
        }
        &self.texture
    }

    /// The textures blended at world point `p`, their weights and the points at which
    /// each evaluates its patterns, when the object is a blob some of whose components
    /// have textures of their own (POV-Ray's `MULTITEXTURE_FLAG` and
    /// `Determine_Textures`); `None` for one texture. A component's own texture is
    /// evaluated at `p` taken back into the blob's space, the blob's texture at `p`
    /// itself. (Measured: POV-Ray 3.7.0.10 renders a component's pattern as if every
    /// transform of the blob had moved it twice, once as a texture and once more;
    /// evaluating it at the blob-space point reproduces its images exactly.)
    pub fn blended_textures(&self, p: DVec3) -> Option<BlendedTextures<'_>> {
        let ObjectKind::Shape(Shape::Blob(b)) = &self.kind else {
            return None;
        };
        if !b.multi_textured() {
            return None;
        }
        let local = b.local_point(p);
        let mut weights = SmallVec::new();
        b.texture_weights(local, &mut weights);
        Some(
            weights
                .iter()
                .map(|&(w, i)| match usize::try_from(i) {
                    Ok(i) => (w, &self.texture_list[i], local),
                    Err(_) => (w, &self.texture, p),
                })
                .collect(),
        )
    }

    /// The point at which `texture` evaluates its patterns for world point `p` of part
    /// `sub`: `p` itself, or `(u, v, 0)` for a `uv_mapping` texture on a mesh or a bicubic patch.
    #[inline]
    pub fn pattern_point(&self, texture: &Texture, sub: u32, p: DVec3) -> DVec3 {
        match (&self.kind, texture.uv_mapping) {
            (ObjectKind::Shape(Shape::Mesh(m)), true) => m.uv_at(sub as usize, p).extend(0.0),
            (ObjectKind::Shape(Shape::BicubicPatch(b)), true) => b.uv_at(sub, p).extend(0.0),
            _ => p,
        }
    }

    /// Unit normal of the primitive at `p`, part `sub`, before it faces the ray.
    #[inline]
    pub fn normal(&self, p: DVec3, sub: u32) -> DVec3 {
        match &self.kind {
            ObjectKind::Shape(s) => s.normal(p, sub),
            ObjectKind::Csg(..) => DVec3::Z,
        }
    }

    /// True when no texture of the object, or of its parts, lets light through.
    pub fn is_opaque(&self) -> bool {
        let own = self.texture.is_opaque() && self.texture_list.iter().all(Texture::is_opaque);
        match &self.kind {
            ObjectKind::Shape(_) => own,
            ObjectKind::Csg(_, children) => children.iter().all(Object::is_opaque),
        }
    }

    /// Calls `f` on every texture layer of the object and its parts.
    pub fn visit_textures(&mut self, f: &mut dyn FnMut(&mut Texture)) {
        let mut each = |t: &mut Texture| t.visit(f);
        each(&mut self.texture);
        if let Some(t) = self.interior_texture.as_mut() {
            each(t);
        }
        for t in &mut self.texture_list {
            each(t);
        }
        if let ObjectKind::Csg(_, children) = &mut self.kind {
            for c in children {
                c.visit_textures(f);
            }
        }
    }

    /// Whether any texture layer of the object or of its parts satisfies `pred`.
    pub fn any_texture(&self, pred: &dyn Fn(&Texture) -> bool) -> bool {
        let layered = |t: &Texture| t.any(pred);
        layered(&self.texture)
            || self.interior_texture.as_ref().is_some_and(layered)
            || self.texture_list.iter().any(layered)
            || match &self.kind {
                ObjectKind::Shape(_) => false,
                ObjectKind::Csg(_, children) => children.iter().any(|c| c.any_texture(pred)),
            }
    }

    /// Whether `p` is inside every clipping object.
    #[inline]
    fn in_clip(&self, p: DVec3) -> bool {
        self.clip.iter().all(|c| c.inside(p))
    }

    /// Whether no segment of `pyramid` meets the object ([`Geometry::misses_pyramid`]):
    /// a shape that says so, whatever clips or bounds it, as those only take hits away.
    pub fn misses_pyramid(&self, pyramid: &Pyramid) -> bool {
        self.shape().is_some_and(|s| s.misses_pyramid(pyramid))
    }

    /// Whether world point `p` is inside the object (POV-Ray `Inside_Object`: inside
    /// every clipping object and inside the object itself).
    #[inline]
    pub fn inside(&self, p: DVec3) -> bool {
        if let ObjectKind::Shape(s) = &self.kind
            && self.clip.is_empty()
        {
            return s.inside(p) != self.flags.inverted;
        }
        self.inside_general(p)
    }

    /// [`Object::inside`] of a CSG or a clipped shape.
    fn inside_general(&self, p: DVec3) -> bool {
        if !self.in_clip(p) {
            return false;
        }
        match &self.kind {
            ObjectKind::Shape(s) => s.inside(p) != self.flags.inverted,
            ObjectKind::Csg(CsgKind::Union | CsgKind::Merge, children) => {
                children.iter().any(|c| c.inside(p))
            }
            ObjectKind::Csg(CsgKind::Intersection { .. }, children) => {
                children.iter().all(|c| c.inside(p))
            }
        }
    }

    /// Whether `ray` may reach the object past its `bounded_by` objects (POV-Ray
    /// `Ray_In_Bound`: each bound must be hit, or hold the ray's origin).
    fn ray_in_bound(&self, ray: &Ray) -> bool {
        self.bound.iter().all(|b| {
            b.nearest(ray, crate::scene::geometry::MIN_ISECT_DEPTH, f64::INFINITY)
                .is_some()
                || b.inside(ray.origin)
        })
    }

    /// Pushes every intersection of `ray` with the object at a distance in `range` on
    /// `out` (POV-Ray `All_Intersections` of the shape or the CSG). Hits outside the range
    /// are dropped before a CSG tests them against its other children: whether a point
    /// is inside an object does not depend on the ray, so this changes nothing that a
    /// caller asking only for hits in the range can see, and saves the inside tests.
    pub fn intersections<'a>(&'a self, ray: &Ray, range: (f64, f64), out: &mut Isects<'a>) {
        if !self.bound.is_empty() && !self.ray_in_bound(ray) {
            return;
        }
        match &self.kind {
            ObjectKind::Shape(s) => s.intersections(ray, &mut |t, sub| {
                if t <= range.0 || t >= range.1 {
                    return;
                }
                let point = ray.at(t);
                if self.in_clip(point) {
                    out.push(Isect {
                        t,
                        point,
                        sub,
                        object: self,
                    });
                }
            }),
            ObjectKind::Csg(kind, children) => {
                for (k, c) in children.iter().enumerate() {
                    let start = out.len();
                    c.intersections(ray, range, out);
                    // An unclipped union keeps its children's hits as they were pushed.
                    if *kind != CsgKind::Union || !self.clip.is_empty() {
                        filter_reversed(out, start, |i| {
                            self.csg_keeps(*kind, children, k, i.point)
                        });
                    }
                }
            }
        }
    }

    /// Whether a hit at `p` on child `k` of this CSG is on the CSG's surface: inside its
    /// clipping objects, and for an intersection inside every other child, for a merge
    /// inside none (POV-Ray's tests in `CSGUnion`, `CSGIntersection` and `CSGMerge`
    /// `All_Intersections`).
    fn csg_keeps(&self, kind: CsgKind, children: &[Object], k: usize, p: DVec3) -> bool {
        self.in_clip(p)
            && match kind {
                CsgKind::Union => true,
                CsgKind::Intersection { .. } => children
                    .iter()
                    .enumerate()
                    .all(|(j, o)| j == k || o.inside(p)),
                CsgKind::Merge => !children
                    .iter()
                    .enumerate()
                    .any(|(j, o)| j != k && o.inside(p)),
            }
    }

    /// The hit POV-Ray's `Find_Intersection` keeps: the nearest in `(t_min, limit)`, of
    /// equal ones the last pushed.
    #[inline]
    pub fn nearest(&self, ray: &Ray, t_min: f64, limit: f64) -> Option<Isect<'_>> {
        if let ObjectKind::Shape(s) = &self.kind
            && self.clip.is_empty()
            && self.bound.is_empty()
        {
            return s.nearest(ray, t_min, limit).map(|(t, sub)| Isect {
                t,
                point: ray.at(t),
                sub,
                object: self,
            });
        }
        if let ObjectKind::Csg(kind @ (CsgKind::Intersection { .. } | CsgKind::Merge), children) =
            &self.kind
        {
            return self.nearest_kept(*kind, children, ray, (t_min, limit));
        }
        let mut list = Isects::new();
        self.intersections(ray, (t_min, limit), &mut list);
        // From the top of the stack, replaced only by a strictly nearer hit.
        let mut best: Option<&Isect<'_>> = None;
        for i in list.iter().rev() {
            if best.is_none_or(|b| i.t < b.t) {
                best = Some(i);
            }
        }
        best.copied()
    }

    /// [`Object::nearest`] of an intersection or a merge: the nearest of
    /// [`Object::intersections`], without building its stack. The children's hits are
    /// taken in the order they are pushed; a hit is tested against the other children
    /// only when it would replace the best so far, which it does when nearer, or as far
    /// and from a later child: `intersections` reverses each child's hits onto its
    /// stack, so of equal distances the hit of the latest child, and of that child the
    /// first pushed, is the highest on the stack, the one `nearest` keeps. Whether a hit
    /// is kept depends only on its point, so the tests skipped change nothing.
    fn nearest_kept<'a>(
        &'a self,
        kind: CsgKind,
        children: &'a [Object],
        ray: &Ray,
        range: (f64, f64),
    ) -> Option<Isect<'a>> {
        if !self.bound.is_empty() && !self.ray_in_bound(ray) {
            return None;
        }
        let mut best: Option<(Isect<'a>, usize)> = None;
        let replaces = |best: &Option<(Isect<'a>, usize)>, t: f64, k: usize| match best {
            None => true,
            Some((b, bk)) => t < b.t || (t == b.t && k != *bk),
        };
        // A CSG whose tests depend on history tests every child ([`history_of`]).
        let window = if self.history {
            range
        } else {
            csg_window(kind, children, ray, range)?
        };
        let outside = |t: f64| t <= range.0 || t >= range.1 || t < window.0 || t > window.1;
        let mut scratch = Isects::new();
        for (k, c) in children.iter().enumerate() {
            let before = best.map_or(f64::INFINITY, |(b, _)| b.t);
            if !self.history && !child_may_hit(kind, c, ray, window, before) {
                continue;
            }
            if let ObjectKind::Shape(s) = &c.kind
                && c.bound.is_empty()
            {
                // As the push in `intersections`, without the stack.
                s.intersections(ray, &mut |t, sub| {
                    if outside(t) || !replaces(&best, t, k) {
                        return;
                    }
                    let point = ray.at(t);
                    if c.in_clip(point) && self.csg_keeps(kind, children, k, point) {
                        best = Some((
                            Isect {
                                t,
                                point,
                                sub,
                                object: c,
                            },
                            k,
                        ));
                    }
                });
            } else {
                scratch.clear();
                c.intersections(ray, range, &mut scratch);
                for i in &scratch {
                    if !outside(i.t)
                        && replaces(&best, i.t, k)
                        && self.csg_keeps(kind, children, k, i.point)
                    {
                        best = Some((*i, k));
                    }
                }
            }
        }
        best.map(|(i, _)| i)
    }

    /// Whether `ray` hits the object at a distance in `(t_min, t_max)`.
    #[inline]
    pub fn any(&self, ray: &Ray, t_min: f64, t_max: f64) -> bool {
        if let ObjectKind::Shape(s) = &self.kind
            && self.clip.is_empty()
            && self.bound.is_empty()
        {
            return s.any(ray, t_min, t_max);
        }
        let mut list = Isects::new();
        self.any_in(ray, (t_min, t_max), &mut list)
    }

    /// Whether the object has an intersection in `range` (what [`Object::intersections`]
    /// would push), stopping at the first one found: a CSG does not intersect the rest of
    /// its children once one of them gave a hit it keeps. `scratch` is working space.
    fn any_in<'a>(&'a self, ray: &Ray, range: (f64, f64), scratch: &mut Isects<'a>) -> bool {
        let start = scratch.len();
        let found = match &self.kind {
            ObjectKind::Csg(kind, children) if self.bound.is_empty() => {
                let mut found = false;
                // A CSG whose tests depend on history tests every child ([`history_of`]).
                let window = if self.history {
                    range
                } else {
                    let Some(window) = csg_window(*kind, children, ray, range) else {
                        return false;
                    };
                    window
                };
                let outside = |t: f64| t <= range.0 || t >= range.1 || t < window.0 || t > window.1;
                for (k, c) in children.iter().enumerate() {
                    if !self.history && !child_may_hit(*kind, c, ray, window, f64::INFINITY) {
                        continue;
                    }
                    if let ObjectKind::Shape(s) = &c.kind
                        && c.bound.is_empty()
                    {
                        // As the push in `intersections`, without the stack.
                        s.intersections(ray, &mut |t, _| {
                            if found || outside(t) {
                                return;
                            }
                            let point = ray.at(t);
                            found = c.in_clip(point) && self.csg_keeps(*kind, children, k, point);
                        });
                    } else {
                        let from = scratch.len();
                        c.intersections(ray, range, scratch);
                        found = scratch[from..]
                            .iter()
                            .any(|i| !outside(i.t) && self.csg_keeps(*kind, children, k, i.point));
                        scratch.truncate(from);
                    }
                    if found {
                        break;
                    }
                }
                found
            }
            _ => {
                self.intersections(ray, range, scratch);
                scratch.len() > start
            }
        };
        scratch.truncate(start);
        found
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The CSGs of a scene whose children give spans (boxes, spheres, cylinders, cones,
    /// planes), turned and moved, with inverted children and an inverse.
    const SCENE: &str = r#"
        difference {
          box { -0.45, 0.45 }
          sphere { 0, 0.58 }
          cylinder { <0, -1, 0>, <0, 1, 0>, 0.2 }
          rotate y * 27 translate <0.3, 0.5, 0.1>
        }
        intersection {
          sphere { 0, 0.5 }
          cylinder { <0, -1, 0>, <0, 1, 0>, 0.38 open }
          plane { <0.3, 1, -0.2>, 0.2 }
          translate <-1.1, 0.5, 0.4>
        }
        merge {
          box { <-0.3, 0, -0.3>, <0.3, 0.6, 0.3> rotate x * 20 }
          cone { <0, 0, 0>, 0.4, <0, 1, 0>, 0.1 }
          translate <1.2, 0, -0.8>
        }
        union {
          sphere { <0, 0.3, 0>, 0.3 inverse }
          box { <-0.2, 0, -0.2>, <0.2, 0.4, 0.2> }
          clipped_by { plane { y, 0.35 } }
          translate <-0.4, 0, -1.2>
        }
        difference {
          plane { y, 0.8 }
          sphere { <0, 0.8, 0>, 0.6 scale <1, 0.5, 1> }
          cone { <0, 0, 0>, 0.5, <0, 1.2, 0>, 0 }
          translate <0, 0, 1.4>
        }
    "#;

    /// The hit `nearest` picks from the stack `intersections` builds, as `nearest` does
    /// for a union: from the top, replaced only by a strictly nearer hit.
    fn from_stack(o: &Object, ray: &Ray, range: (f64, f64)) -> Option<(f64, u32)> {
        let mut list = Isects::new();
        o.intersections(ray, range, &mut list);
        let mut best: Option<&Isect<'_>> = None;
        for i in list.iter().rev() {
            if best.is_none_or(|b| i.t < b.t) {
                best = Some(i);
            }
        }
        best.map(|i| (i.t, i.sub))
    }

    #[test]
    fn spans_change_no_csg_answer() {
        let loaded =
            crate::load_source("csg.pov", SCENE, &crate::RenderOptions::default()).unwrap();
        let objects = &loaded.scene.objects;
        assert_eq!(objects.len(), 5);
        // A fixed sequence of rays from around the objects, through and along them.
        let mut next = crate::test_rng::uniform(12345);
        let mut hits = 0;
        for n in 0..20000 {
            let origin = DVec3::new(next() * 6.0 - 3.0, next() * 3.0 - 0.5, next() * 6.0 - 3.0);
            let mut dir = DVec3::new(next() - 0.5, next() - 0.5, next() - 0.5);
            // Some rays run along an axis.
            match n % 7 {
                0 => dir.x = 0.0,
                1 => dir = DVec3::new(0.0, -1.0, 0.0),
                _ => {}
            }
            let ray = Ray::new(origin, dir.normalize());
            let limit = if n % 3 == 0 { 2.0 } else { f64::INFINITY };
            for o in objects {
                let expected = from_stack(o, &ray, (1e-4, limit));
                let got = o.nearest(&ray, 1e-4, limit).map(|i| (i.t, i.sub));
                assert_eq!(got, expected, "ray {n}: {ray:?}");
                assert_eq!(o.any(&ray, 1e-4, limit), expected.is_some(), "ray {n}");
                hits += usize::from(expected.is_some());
            }
        }
        assert!(hits > 2000, "{hits} hits");
    }
}
