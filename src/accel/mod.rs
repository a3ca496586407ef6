//! The acceleration stage: an obvhs BVH over every object's bounding box.
//!
//! obvhs traverses in single precision; the exact tests run in double precision in the
//! callbacks, which keep the true nearest distance themselves and give obvhs a slightly
//! enlarged distance, so that rounding in the f32 box tests can never cull a closer hit.

use std::mem::MaybeUninit;
use std::time::Duration;

use glam::{DVec3, Vec3A};
use obvhs::{
    Boundable, BvhBuildParams,
    aabb::Aabb,
    bvh2::{Bvh2, builder::build_bvh2, node::Bvh2Node},
    faststack::FastStack,
    ray::{Ray as BvhRay, RayHit},
};
use smallvec::SmallVec;

mod chunked;
mod direction_grid;
mod slabs;

use direction_grid::DirectionGrid;

pub use slabs::bounding_slab_order;

use crate::scene::Object;
use crate::scene::geometry::{Pyramid, Ray};
use crate::scene::object::Isect;
use crate::scene::shape::Mesh;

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

/// The node stack of one traversal: [`INLINE_STACK`] entries in place, and the rest on
/// the heap, for trees deeper than that only. obvhs's own stacks are sized by
/// `Bvh2::max_depth`, which its builders leave at a default, and drop entries past it.
struct TraversalStack {
    inline: [MaybeUninit<u32>; INLINE_STACK],
    len: usize,
    spill: Vec<u32>,
}

/// Stack entries kept in place: more than the depth of a well-built tree of millions of
/// primitives.
const INLINE_STACK: usize = 64;

impl TraversalStack {
    /// An empty stack. The entries are left uninitialised: clearing 256 bytes for every
    /// ray cost a few per cent of the render time.
    fn new() -> TraversalStack {
        TraversalStack {
            inline: [const { MaybeUninit::uninit() }; INLINE_STACK],
            len: 0,
            spill: Vec::new(),
        }
    }
}

impl FastStack<u32> for TraversalStack {
    #[inline(always)]
    fn push(&mut self, v: u32) {
        if self.len < INLINE_STACK {
            self.inline[self.len].write(v);
            self.len += 1;
        } else {
            self.spill.push(v);
        }
    }
    #[inline(always)]
    fn pop_fast(&mut self) -> u32 {
        self.pop().unwrap_or_default()
    }
    #[inline(always)]
    fn pop(&mut self) -> Option<u32> {
        if let Some(v) = self.spill.pop() {
            return Some(v);
        }
        if self.len == 0 {
            return None;
        }
        self.len -= 1;
        // SAFETY: entries below `len` were written by `push` (`len` only grows there, by
        // one after each write, and shrinks here).
        Some(unsafe { self.inline[self.len].assume_init() })
    }
    fn len(&self) -> usize {
        self.len + self.spill.len()
    }
    fn is_empty(&self) -> bool {
        self.len() == 0
    }
    fn clear(&mut self) {
        self.len = 0;
        self.spill.clear();
    }
}

/// Calls `test` on every primitive (index into `bvh.primitive_indices`) of the leaves
/// `ray` reaches, nearest box first; `test` returns a distance to prune beyond, or
/// infinity. The order of the tests is obvhs's `ray_traverse`.
#[inline(always)]
pub(crate) fn traverse_closest(bvh: &Bvh2, ray: BvhRay, mut test: impl FnMut(usize) -> f32) {
    let mut stack = TraversalStack::new();
    let mut hit = RayHit::none();
    bvh.ray_traverse_dynamic(
        &mut stack,
        ray,
        &mut hit,
        |node: &Bvh2Node, ray: &mut BvhRay, _| {
            for id in node.first_index..node.first_index + node.prim_count {
                let t = test(id as usize);
                if t < ray.tmax {
                    ray.tmax = t;
                }
            }
            true
        },
    );
}

/// True when `blocks` accepts a primitive of a leaf `ray` reaches; stops at the first.
#[inline(always)]
pub(crate) fn traverse_any(bvh: &Bvh2, ray: BvhRay, mut blocks: impl FnMut(usize) -> bool) -> bool {
    let mut stack = TraversalStack::new();
    let mut found = false;
    bvh.ray_traverse_dynamic(
        &mut stack,
        ray,
        &mut RayHit::none(),
        |node: &Bvh2Node, _: &mut BvhRay, _| {
            for id in node.first_index..node.first_index + node.prim_count {
                if blocks(id as usize) {
                    found = true;
                    return false;
                }
            }
            true
        },
    );
    found
}

/// A distance obvhs may prune beyond without losing the hit at `t`.
pub(crate) fn prune_distance(t: f64) -> f32 {
    (t * (1.0 + 1e-4) + 1e-4) as f32
}

/// The single-precision box limit of a ray searched up to `limit` ([`prune_distance`],
/// infinity for no limit).
#[inline]
fn box_limit(limit: f64) -> f32 {
    if limit.is_finite() {
        prune_distance(limit)
    } else {
        f32::INFINITY
    }
}

/// The nearest hit of a ray.
#[derive(Debug, Clone, Copy)]
pub struct Hit<'a> {
    /// Index of the object in the scene's list (the whole CSG when a part of one is hit).
    pub object: usize,
    /// The primitive hit, with its texture, normal and flags.
    pub leaf: &'a Object,
    /// World-space distance along the ray.
    pub t: f64,
    /// Part of the primitive hit (the triangle of a mesh, the side of a box, else 0).
    pub sub: u32,
}

/// A BVH a shape keeps over its own parts (a mesh's triangles, in mesh space).
#[derive(Clone, Default)]
pub struct PartTree(Option<std::sync::Arc<Bvh2>>);

impl std::fmt::Debug for PartTree {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "PartTree({})",
            if self.0.is_some() { "built" } else { "empty" }
        )
    }
}

/// Two shapes are equal whatever their trees: the tree is derived from the parts.
impl PartialEq for PartTree {
    fn eq(&self, _: &PartTree) -> bool {
        true
    }
}

impl PartTree {
    /// The tree over `m`'s triangles (mesh space).
    pub fn over_mesh(m: &Mesh) -> PartTree {
        let tree = if m.triangles.len() > LARGE_BUILD {
            chunked::build_mesh(m, BvhBuildParams::fast_build())
        } else {
            let prims: Vec<PrimitiveBounds> = (0..m.triangles.len())
                .map(|i| PrimitiveBounds(chunked::triangle_box(m, i)))
                .collect();
            build(&prims, LEAF)
        };
        PartTree(Some(std::sync::Arc::new(tree)))
    }

    /// The tree, once built.
    #[inline]
    pub fn get(&self) -> Option<&Bvh2> {
        self.0.as_deref()
    }

    /// Approximate heap size in bytes.
    pub fn heap_bytes(&self) -> usize {
        self.0.as_deref().map_or(0, |b| {
            b.nodes.capacity() * std::mem::size_of::<Bvh2Node>()
                + b.primitive_indices.capacity() * 4
        })
    }
}

/// The obvhs ray of `ray`.
#[inline]
pub(crate) fn bvh_ray(ray: &Ray) -> BvhRay {
    BvhRay::new_inf(ray.origin.as_vec3a(), ray.direction.as_vec3a())
}

/// The obvhs ray of `ray`, which prunes boxes beyond `limit` (see [`prune_distance`]).
#[inline]
fn bvh_ray_to(ray: &Ray, limit: f64) -> BvhRay {
    let tmax = box_limit(limit);
    BvhRay::new(ray.origin.as_vec3a(), ray.direction.as_vec3a(), 0.0, tmax)
}

/// Objects a [`Beam`] holds at most: past that, its rays walk the tree.
pub const BEAM_OBJECTS: usize = 24;

/// The objects a bundle of rays from one point may meet (an area light's shadow rays
/// from a surface point), found once for all of them by [`Aggregate::beams`].
#[derive(Default)]
pub struct Beam {
    /// The unbounded objects, then the bounded ones.
    objects: SmallVec<[u32; BEAM_OBJECTS]>,
    /// How many of `objects` are unbounded.
    unbounded: usize,
    /// The tree's leaf box of each bounded object, in order, and whether a ray tests
    /// that box before the object: an object whose box a ray misses is not hit (the
    /// tree's walk would not test it). Spheres and boxes are tested straight away.
    boxes: SmallVec<[(Aabb, bool); BEAM_OBJECTS]>,
}

impl Beam {
    /// Whether the beam holds no object at all.
    pub fn is_empty(&self) -> bool {
        self.objects.is_empty()
    }
}

/// The pyramid from an apex over a quadrilateral ([`Pyramid`]: it holds every segment
/// from the apex to a point of the quadrilateral, an area light's shadow rays from one
/// point), and a cone round its axis that holds it.
#[derive(Debug, Clone, Copy)]
pub struct Frustum {
    /// The pyramid, the planes of its faces and the tests' rounding margin.
    pub pyramid: Pyramid,
    /// Cosine and sine of the half-angle of a cone round the axis holding the pyramid.
    cos: f64,
    sin: f64,
}

impl Frustum {
    /// The pyramid from `apex` over the quadrilateral `corners` (in order round it),
    /// whose base is at distance `length` along unit `axis` at most, and which a cone
    /// round `axis` of half-angle cosine `cos` holds.
    pub fn new(apex: DVec3, corners: [DVec3; 4], axis: DVec3, length: f64, cos: f64) -> Frustum {
        let mut faces = [(DVec3::ZERO, 0.0); 5];
        for k in 0..4 {
            let (a, b) = (corners[k] - apex, corners[(k + 1) % 4] - apex);
            let mut n = a.cross(b).normalize_or_zero();
            // Outward: away from the axis.
            if n.dot(axis) > 0.0 {
                n = -n;
            }
            faces[k] = (n, 0.0);
        }
        faces[4] = (axis, length);
        Frustum {
            pyramid: Pyramid {
                apex,
                corners,
                faces,
                margin: 1e-7 * (1.0 + length),
            },
            cos,
            sin: (1.0 - cos * cos).max(0.0).sqrt(),
        }
    }

    /// Whether the ball round the box `min`–`max` may reach into the cone holding the
    /// pyramid (a point's signed distance to the cone's side is never more than its
    /// true distance to the cone).
    fn cone_meets(&self, min: DVec3, max: DVec3) -> bool {
        let axis = self.pyramid.faces[4].0;
        let v = (min + max) * 0.5 - self.pyramid.apex;
        let d2 = v.length_squared();
        let r = (max - min).length() * 0.5 + self.pyramid.margin * (1.0 + d2.sqrt());
        let along = v.dot(axis);
        if along < -r || along > self.pyramid.faces[4].1 + r {
            return false;
        }
        let perp = (d2 - along * along).max(0.0).sqrt();
        perp * self.cos - along * self.sin <= r
    }

    /// Whether the box `min`–`max` may reach into the pyramid: false only when the box
    /// lies wholly outside one of its faces' planes (or behind the apex).
    fn meets(&self, min: DVec3, max: DVec3) -> bool {
        let near = |n: DVec3| {
            DVec3::new(
                if n.x > 0.0 { min.x } else { max.x },
                if n.y > 0.0 { min.y } else { max.y },
                if n.z > 0.0 { min.z } else { max.z },
            )
        };
        for &(n, reach) in &self.pyramid.faces {
            if n.dot(near(n) - self.pyramid.apex) > reach + self.pyramid.margin {
                return false;
            }
        }
        // Behind the apex.
        let axis = self.pyramid.faces[4].0;
        let far = near(-axis);
        axis.dot(far - self.pyramid.apex) >= -self.pyramid.margin
    }
}

/// A BVH over the scene's bounded objects, and the list of unbounded ones (planes,
/// inverted solids), which every ray tests, as POV-Ray keeps infinite objects out of its
/// bounding hierarchy.
pub struct Aggregate {
    top: Option<Bvh2>,
    /// Whether the traversal prunes boxes beyond the first limit it knows (the caller's,
    /// or the nearest unbounded hit); off, like the one-object leaves, in a scene with an
    /// object whose tests depend on history ([`crate::scene::object::history_of`]).
    prune_first: bool,
    /// Index of a leaf entry of the BVH (into its `primitive_indices`) → object index.
    leaf_object: Vec<usize>,
    /// Index of a leaf entry → its object's single-precision box (the tree's leaf box).
    leaf_boxes: Vec<Aabb>,
    unbounded: Vec<usize>,
    /// The objects as the eye sees them ([`Aggregate::with_direction_grids`]).
    eye: Option<DirectionGrid>,
    /// The objects as each point light sees them.
    lights: Vec<DirectionGrid>,
}

/// Primitive count above which the quicker build preset is used (its BVH traces a little
/// slower, but building a million-triangle mesh takes a fraction of the time) and meshes
/// are built in runs ([`chunked`]), which bounds the builder's temporary memory.
const LARGE_BUILD: usize = 200_000;
/// Leaf size of the medium preset for meshes up to [`LARGE_BUILD`] triangles: smaller
/// leaves than its default 8 cost fewer exact (double-precision) primitive tests per ray.
const LEAF: u32 = 2;
/// Leaf size of the medium preset for a scene's objects: one object a leaf, as an
/// object's exact test (a CSG's above all) costs far more than a box test. (Measured on
/// benches/csg-field.pov: 6% fewer instructions than leaves of two.) A scene with an
/// object whose tests depend on history keeps leaves of [`LEAF`].
const OBJECT_LEAF: u32 = 1;

/// The tree over `prims`, with leaves of up to `leaf` primitives below [`LARGE_BUILD`].
fn build(prims: &[PrimitiveBounds], leaf: u32) -> Bvh2 {
    let params = if prims.len() > LARGE_BUILD {
        BvhBuildParams::fast_build()
    } else {
        BvhBuildParams {
            max_prims_per_leaf: leaf,
            ..BvhBuildParams::medium_build()
        }
    };
    build_bvh2(prims, params, &mut Duration::default())
}

/// Bounded objects from which the lights' direction grids are built: below, the tree's
/// walk is as short as a cell's look-up.
const GRID_OBJECTS: usize = 16;
/// Bounded objects from which the eye's direction grid is built. An eye ray mostly stops
/// at its first box, and a shallow tree finds that box for less than the cell's look-up
/// costs. (Measured: 400 objects, 4 % fewer instructions; 48, 0.7 % more.)
const EYE_GRID_OBJECTS: usize = 64;
/// Point lights that get a direction grid at most (the first ones in scene order).
const MAX_LIGHT_GRIDS: usize = 8;

/// Object count up to which the scene's tree is built with obvhs's most thorough
/// reinsertion passes ([`build_objects`]).
const THOROUGH_BUILD: usize = 4096;

/// The tree over the scene's object boxes `prims`, with leaves of up to `leaf` objects:
/// up to [`THOROUGH_BUILD`] objects with obvhs's slowest preset, whose traversals visit
/// fewer boxes (a millisecond or two to build for a few thousand objects), without its
/// splitting of primitives (which would have an object tested twice); else as [`build`].
fn build_objects(prims: &[PrimitiveBounds], leaf: u32) -> Bvh2 {
    if prims.len() > THOROUGH_BUILD {
        return build(prims, leaf);
    }
    let params = BvhBuildParams {
        max_prims_per_leaf: leaf,
        pre_split: false,
        ..BvhBuildParams::very_slow_build()
    };
    build_bvh2(prims, params, &mut Duration::default())
}

impl Aggregate {
    /// Builds the BVH over `objects` (nothing to build for an empty scene).
    pub fn build(objects: &[Object]) -> Aggregate {
        let mut bounded = Vec::new();
        let mut unbounded = Vec::new();
        let mut prims = Vec::new();
        for (i, o) in objects.iter().enumerate() {
            match o.bbox {
                Some((min, max)) => {
                    bounded.push(i);
                    prims.push(PrimitiveBounds(f32_bounds(min, max)));
                }
                None => unbounded.push(i),
            }
        }
        let prune_first = !objects.iter().any(|o| o.history);
        let leaf = if prune_first { OBJECT_LEAF } else { LEAF };
        // A scene with an object whose tests depend on history keeps the tree, and so the
        // order of tests, it had before the thorough build.
        let top = (!prims.is_empty()).then(|| {
            if prune_first {
                build_objects(&prims, leaf)
            } else {
                build(&prims, leaf)
            }
        });
        let leaf_object = top.as_ref().map_or_else(Vec::new, |t| {
            t.primitive_indices
                .iter()
                .map(|&p| bounded[p as usize])
                .collect()
        });
        let leaf_boxes = top.as_ref().map_or_else(Vec::new, |t| {
            t.primitive_indices
                .iter()
                .map(|&p| prims[p as usize].0)
                .collect()
        });
        Aggregate {
            top,
            prune_first,
            leaf_object,
            leaf_boxes,
            unbounded,
            eye: None,
            lights: Vec::new(),
        }
    }

    /// Adds the direction grids of the eye `eye` and of the point lights `lights` (up to
    /// [`MAX_LIGHT_GRIDS`]): rays from the eye, and shadow rays towards those lights, then
    /// test the objects of their direction's cell instead of walking the tree. Nothing
    /// changes in a scene with an object whose tests depend on history, whose order of
    /// tests is the tree's.
    pub fn with_direction_grids(mut self, eye: Option<DVec3>, lights: &[DVec3]) -> Aggregate {
        if !self.prune_first || self.leaf_boxes.len() < GRID_OBJECTS {
            return self;
        }
        if self.leaf_boxes.len() >= EYE_GRID_OBJECTS {
            self.eye = eye.and_then(|o| DirectionGrid::build(o, &self.leaf_boxes));
        }
        let mut seen: Vec<DVec3> = Vec::new();
        for &l in lights {
            if seen.len() == MAX_LIGHT_GRIDS {
                break;
            }
            if seen.contains(&l) {
                continue;
            }
            seen.push(l);
            if let Some(g) = DirectionGrid::build(l, &self.leaf_boxes) {
                self.lights.push(g);
            }
        }
        self
    }

    /// Nearest hit with distance in `(t_min, t_max)` among objects accepted by `filter`.
    pub fn closest<'o>(
        &self,
        objects: &'o [Object],
        ray: &Ray,
        t_min: f64,
        t_max: f64,
        filter: impl Fn(usize) -> bool,
    ) -> Option<Hit<'o>> {
        let mut best: Option<Hit<'o>> = None;
        let consider = |index: usize, best: &mut Option<Hit<'o>>| -> Option<f64> {
            if !filter(index) {
                return None;
            }
            let limit = best.map_or(t_max, |h| h.t);
            let Isect { t, sub, object, .. } = objects[index].nearest(ray, t_min, limit)?;
            *best = Some(Hit {
                object: index,
                leaf: object,
                t,
                sub,
            });
            Some(t)
        };
        for &index in &self.unbounded {
            consider(index, &mut best);
        }
        if let Some((grid, cell)) = self
            .eye
            .as_ref()
            .filter(|g| g.origin == ray.origin)
            .and_then(|g| Some((g, g.cell(ray.direction)?)))
        {
            self.closest_in_cell(grid, cell, ray, t_max, consider, &mut best);
        } else if let Some(top) = self.top.as_ref() {
            let limit = if self.prune_first {
                best.map_or(t_max, |h| h.t)
            } else {
                f64::INFINITY
            };
            traverse_closest(top, bvh_ray_to(ray, limit), |id| {
                let index = self.leaf_object[id];
                match consider(index, &mut best) {
                    Some(t) => prune_distance(t),
                    None => f32::INFINITY,
                }
            });
        }
        best
    }

    /// The rest of [`Aggregate::closest`] for a ray from the eye, whose direction falls in
    /// `cell` of the eye's grid: the objects holding the eye, then those of the cell,
    /// nearest box first, up to the first box beyond the best hit. Kept out of line:
    /// the tree's walk, which most rays take, stays as compact as it was.
    #[inline(never)]
    fn closest_in_cell<'o>(
        &self,
        grid: &DirectionGrid,
        cell: &[direction_grid::Entry],
        ray: &Ray,
        t_max: f64,
        consider: impl Fn(usize, &mut Option<Hit<'o>>) -> Option<f64>,
        best: &mut Option<Hit<'o>>,
    ) {
        let mut bray = bvh_ray_to(ray, best.map_or(t_max, |h| h.t));
        if self.reached_tree(&bray).is_none() {
            return;
        }
        let scale = ray.direction.length() * (1.0 + 1e-9);
        let mut test = |id: usize, best: &mut Option<Hit<'o>>| {
            bray.tmax = box_limit(best.map_or(t_max, |h| h.t));
            if self.leaf_boxes[id].intersect_ray(&bray) < bray.tmax {
                consider(self.leaf_object[id], best);
            }
        };
        for &id in &grid.around {
            test(id as usize, best);
        }
        for e in cell {
            if f64::from(e.near) > best.map_or(t_max, |h| h.t) * scale {
                break;
            }
            test(e.leaf as usize, best);
        }
    }

    /// True when any object accepted by `filter` is hit with distance in `(t_min, t_max)`;
    /// stops at the first one found (shadow rays).
    pub fn any(
        &self,
        objects: &[Object],
        ray: &Ray,
        t_min: f64,
        t_max: f64,
        filter: impl Fn(usize) -> bool,
    ) -> bool {
        self.any_hinted(objects, ray, t_min, t_max, filter, &mut None)
    }

    /// The tree, when `bray` reaches its root box: a ray that misses it meets no bounded
    /// object (one box test, as the walk of the tree would do).
    #[inline(always)]
    fn reached_tree(&self, bray: &BvhRay) -> Option<&Bvh2> {
        self.top
            .as_ref()
            .filter(|t| t.nodes[0].aabb().intersect_ray(bray) < bray.tmax)
    }

    /// The start of a shadow query: whether the hinted object `tried` blocks (the hint
    /// is kept), or else an unbounded object (the hint then names it). An unblocked ray
    /// forgets the hint: the rays after it are likely unblocked too, and would test the
    /// hinted object in vain.
    #[inline(always)]
    fn hinted_or_unbounded(
        &self,
        tried: Option<usize>,
        blocks: impl Fn(usize) -> bool,
        hint: &mut Option<usize>,
    ) -> bool {
        if tried.is_some_and(&blocks) {
            return true;
        }
        if let Some(&i) = self
            .unbounded
            .iter()
            .find(|&&i| Some(i) != tried && blocks(i))
        {
            *hint = Some(i);
            return true;
        }
        *hint = None;
        false
    }

    /// [`Aggregate::any`], testing first the object `hint` names, and leaving in it the
    /// object found (nothing when none is). Shadow rays of one light from neighbouring
    /// points are mostly blocked by the same object (POV-Ray's shadow cache keeps such a
    /// last blocker per light). The answer is the same whatever the hint: a hit of the
    /// hinted object is a hit the full search finds too, as every object's box holds its
    /// hits. A scene with an object whose tests depend on history ignores the hint,
    /// keeping its order of tests.
    pub fn any_hinted(
        &self,
        objects: &[Object],
        ray: &Ray,
        t_min: f64,
        t_max: f64,
        filter: impl Fn(usize) -> bool,
        hint: &mut Option<usize>,
    ) -> bool {
        let blocks = |index: usize| filter(index) && objects[index].any(ray, t_min, t_max);
        let tried = hint.filter(|&h| self.prune_first && h < objects.len());
        if self.hinted_or_unbounded(tried, blocks, hint) {
            return true;
        }
        let blocks = |index: usize| Some(index) != tried && blocks(index);
        let Some(top) = self.top.as_ref() else {
            return false;
        };
        let limit = if self.prune_first {
            t_max
        } else {
            f64::INFINITY
        };
        self.walk_for_blocker(top, bvh_ray_to(ray, limit), blocks, hint)
    }

    /// Walks the tree for an object `blocks` accepts, leaving it in `hint`.
    #[inline(always)]
    fn walk_for_blocker(
        &self,
        top: &Bvh2,
        ray: BvhRay,
        blocks: impl Fn(usize) -> bool,
        hint: &mut Option<usize>,
    ) -> bool {
        traverse_any(top, ray, |id| {
            let index = self.leaf_object[id];
            let hit = blocks(index);
            if hit {
                *hint = Some(index);
            }
            hit
        })
    }

    /// [`Aggregate::any_hinted`] for a shadow ray from a point towards the point light at
    /// `light`, `dist` away: the same answer and hint. With a direction grid round the
    /// light, the ray tests the objects of its cell that lie nearer the light than the
    /// point, instead of walking the tree.
    #[allow(clippy::too_many_arguments)]
    pub fn any_toward(
        &self,
        objects: &[Object],
        light: DVec3,
        dist: f64,
        ray: &Ray,
        t_min: f64,
        t_max: f64,
        filter: impl Fn(usize) -> bool,
        hint: &mut Option<usize>,
    ) -> bool {
        let Some(grid) = self
            .lights
            .iter()
            .find(|g| g.origin == light)
            .filter(|g| dist <= g.reach)
        else {
            return self.any_hinted(objects, ray, t_min, t_max, filter, hint);
        };
        let blocks = |index: usize| filter(index) && objects[index].any(ray, t_min, t_max);
        let tried = hint.filter(|&h| h < objects.len());
        if self.hinted_or_unbounded(tried, blocks, hint) {
            return true;
        }
        let blocks = |index: usize| Some(index) != tried && blocks(index);
        let bray = bvh_ray_to(ray, t_max);
        let Some(top) = self.reached_tree(&bray) else {
            return false;
        };
        let Some(cell) = grid.cell(-ray.direction) else {
            return self.walk_for_blocker(top, bray, blocks, hint);
        };
        let boxed = |id: usize| self.leaf_boxes[id].intersect_ray(&bray) < bray.tmax;
        // Boxes farther from the light than the point (rounding allowed for) hold no hit
        // before it.
        let beyond = dist * (1.0 + 1e-9);
        let found = grid
            .around
            .iter()
            .map(|&id| id as usize)
            .chain(
                cell.iter()
                    .take_while(|e| f64::from(e.near) <= beyond)
                    .map(|e| e.leaf as usize),
            )
            .find(|&id| boxed(id) && blocks(self.leaf_object[id]));
        *hint = found.map(|id| self.leaf_object[id]);
        found.is_some()
    }

    /// The objects that a shadow ray inside `frustum` may meet, in two parts from one
    /// walk of the tree: those `first` accepts in `beams[0]`, the others `second` accepts
    /// in `beams[1]`. Each part lists the unbounded objects, then the bounded ones whose
    /// tree boxes reach into the pyramid, in the tree's order (so that a query over one
    /// part, with a filter accepting only its objects, meets them as a walk of the tree
    /// would), but not those that say no segment of the pyramid meets them
    /// ([`Object::misses_pyramid`]). False (and the parts unusable) when there are more
    /// than [`BEAM_OBJECTS`] in both, or the scene has an object whose tests depend on
    /// history: those rays walk the tree.
    pub fn beams(
        &self,
        objects: &[Object],
        frustum: &Frustum,
        first: impl Fn(usize) -> bool,
        second: impl Fn(usize) -> bool,
        beams: [&mut Beam; 2],
    ) -> bool {
        let [a, b] = beams;
        for beam in [&mut *a, &mut *b] {
            beam.objects.clear();
            beam.boxes.clear();
        }
        if !self.prune_first {
            return false;
        }
        let part = |i: usize| {
            if first(i) {
                Some(0)
            } else if second(i) {
                Some(1)
            } else {
                None
            }
        };
        for &i in &self.unbounded {
            if objects[i].misses_pyramid(&frustum.pyramid) {
                continue;
            }
            match part(i) {
                Some(0) => a.objects.push(i as u32),
                Some(_) => b.objects.push(i as u32),
                None => {}
            }
        }
        a.unbounded = a.objects.len();
        b.unbounded = b.objects.len();
        let Some(top) = self.top.as_ref() else {
            return a.objects.len() + b.objects.len() <= BEAM_OBJECTS;
        };
        let mut stack: SmallVec<[u32; 64]> = SmallVec::new();
        stack.push(0);
        while let Some(n) = stack.pop() {
            let node = &top.nodes[n as usize];
            let aabb = node.aabb();
            let (min, max) = (aabb.min.as_dvec3(), aabb.max.as_dvec3());
            // The cheap test on every node, the pyramid's faces on the leaves only.
            if !frustum.cone_meets(min, max) || node.is_leaf() && !frustum.meets(min, max) {
                continue;
            }
            if node.is_leaf() {
                for id in node.first_index..node.first_index + node.prim_count {
                    let index = self.leaf_object[id as usize];
                    let Some(k) = part(index) else {
                        continue;
                    };
                    let o = &objects[index];
                    // However near its box comes.
                    if o.misses_pyramid(&frustum.pyramid) {
                        continue;
                    }
                    if a.objects.len() + b.objects.len() == BEAM_OBJECTS {
                        return false;
                    }
                    let beam = if k == 0 { &mut *a } else { &mut *b };
                    beam.objects.push(index as u32);
                    let cheap = o.clip.is_empty()
                        && o.bound.is_empty()
                        && matches!(
                            o.kind,
                            crate::scene::ObjectKind::Shape(
                                crate::scene::shape::Shape::Sphere(_)
                                    | crate::scene::shape::Shape::Box(_)
                            )
                        );
                    beam.boxes.push((*aabb, !cheap));
                }
            } else {
                stack.push(node.first_index + 1);
                stack.push(node.first_index);
            }
        }
        true
    }

    /// [`Aggregate::any_hinted`] for a ray inside the pyramid of `beam`: the same answer and
    /// hint, testing the hinted object, then the beam's objects, instead of walking the
    /// tree.
    #[allow(clippy::too_many_arguments)]
    pub fn any_in_beam(
        &self,
        objects: &[Object],
        beam: &Beam,
        ray: &Ray,
        t_min: f64,
        t_max: f64,
        filter: impl Fn(usize) -> bool,
        hint: &mut Option<usize>,
    ) -> bool {
        let blocks = |index: usize| filter(index) && objects[index].any(ray, t_min, t_max);
        let tried = hint.filter(|&h| h < objects.len());
        if tried.is_some_and(blocks) {
            return true;
        }
        let (unbounded, bounded) = beam.objects.split_at(beam.unbounded);
        for &i in unbounded {
            let i = i as usize;
            if Some(i) != tried && blocks(i) {
                *hint = Some(i);
                return true;
            }
        }
        let bray = bvh_ray_to(ray, t_max);
        for (&i, (b, pretest)) in bounded.iter().zip(&beam.boxes) {
            let i = i as usize;
            if Some(i) != tried
                && filter(i)
                && (!pretest || b.intersect_ray(&bray) < bray.tmax)
                && objects[i].any(ray, t_min, t_max)
            {
                *hint = Some(i);
                return true;
            }
        }
        *hint = None;
        false
    }

    /// [`Aggregate::closest`] for a ray inside the pyramid of `beam`, testing the beam's
    /// objects instead of walking the tree.
    pub fn closest_in_beam<'o>(
        &self,
        objects: &'o [Object],
        beam: &Beam,
        ray: &Ray,
        t_min: f64,
        t_max: f64,
        filter: impl Fn(usize) -> bool,
    ) -> Option<Hit<'o>> {
        let mut best: Option<Hit<'o>> = None;
        let mut bray = bvh_ray_to(ray, t_max);
        for (k, &index) in beam.objects.iter().enumerate() {
            let index = index as usize;
            if !filter(index) {
                continue;
            }
            let limit = best.map_or(t_max, |h| h.t);
            if k >= beam.unbounded && beam.boxes[k - beam.unbounded].1 {
                bray.tmax = box_limit(limit);
                if beam.boxes[k - beam.unbounded].0.intersect_ray(&bray) >= bray.tmax {
                    continue;
                }
            }
            if let Some(Isect { t, sub, object, .. }) = objects[index].nearest(ray, t_min, limit) {
                best = Some(Hit {
                    object: index,
                    leaf: object,
                    t,
                    sub,
                });
            }
        }
        best
    }

    /// Approximate heap size of the BVH in bytes.
    pub fn heap_bytes(&self) -> usize {
        self.top.as_ref().map_or(0, |b| {
            b.nodes.capacity() * std::mem::size_of::<Bvh2Node>()
                + b.primitive_indices.capacity() * 4
        }) + (self.leaf_object.capacity() + self.unbounded.capacity()) * 8
            + self.leaf_boxes.capacity() * std::mem::size_of::<Aabb>()
            + self
                .eye
                .iter()
                .chain(&self.lights)
                .map(DirectionGrid::heap_bytes)
                .sum::<usize>()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scene::shape::{Shape, Sphere};

    fn ball(x: f64, r: f64) -> Object {
        Object::from_shape(Shape::Sphere(Sphere::new(DVec3::new(x, 0.0, 0.0), r)))
    }

    fn mesh_object(triangles: &[[DVec3; 3]], inside_vector: Option<DVec3>) -> Object {
        let nodes: Vec<crate::sdl::ast::MeshTriangleNode> = triangles
            .iter()
            .map(|&points| crate::sdl::ast::MeshTriangleNode {
                points,
                normals: None,
                uvs: None,
                span: Default::default(),
            })
            .collect();
        let (m, _) = crate::scene::shape::Mesh::from_triangles(&nodes, inside_vector);
        Object::from_shape(Shape::Mesh(Box::new(m)))
    }

    /// A triangle across the z axis in the plane `z`.
    fn across(z: f64) -> [DVec3; 3] {
        [
            DVec3::new(-1.0, -1.0, z),
            DVec3::new(1.0, -1.0, z),
            DVec3::new(0.0, 1.0, z),
        ]
    }

    #[test]
    fn a_mesh_hit_too_near_hides_triangles_whose_boxes_start_beyond_it() {
        // The ray re-enters the mesh at 1e-5, below the caller's 1e-4: POV-Ray stops its
        // search there, and the triangle at distance 1 is never tested.
        let ray = Ray::new(DVec3::ZERO, DVec3::Z);
        let objects = vec![mesh_object(&[across(1e-5), across(1.0)], None)];
        let agg = Aggregate::build(&objects);
        assert!(
            agg.closest(&objects, &ray, 1e-4, f64::INFINITY, |_| true)
                .is_none()
        );
        assert!(!agg.any(&objects, &ray, 1e-4, 10.0, |_| true));
        // Without the near hit, the far triangle is found.
        let ray_past = Ray::new(DVec3::new(0.0, 0.0, 2e-5), DVec3::Z);
        let hit = agg.closest(&objects, &ray_past, 1e-4, f64::INFINITY, |_| true);
        assert!(hit.is_some_and(|h| (h.t - (1.0 - 2e-5)).abs() < 1e-6));
        // With an inside_vector POV-Ray reports every hit.
        let solid = vec![mesh_object(&[across(1e-5), across(1.0)], Some(DVec3::X))];
        let agg = Aggregate::build(&solid);
        let hit = agg.closest(&solid, &ray, 1e-4, f64::INFINITY, |_| true);
        assert!(hit.is_some_and(|h| (h.t - 1.0).abs() < 1e-6));
        assert!(agg.any(&solid, &ray, 1e-4, 10.0, |_| true));
    }

    #[test]
    fn a_triangle_whose_box_holds_the_origin_is_tested_before_the_near_hit() {
        // The tilted triangle's box contains the origin (entry < 0), so it is tested first
        // and its hit at distance 1 is reported before the near hit ends the search.
        let tilted = [
            DVec3::new(-1.0, -1.0, -1.0),
            DVec3::new(1.0, -1.0, -1.0),
            DVec3::new(0.0, 1.0, 3.0),
        ];
        let objects = vec![mesh_object(&[across(1e-5), tilted], None)];
        let agg = Aggregate::build(&objects);
        let ray = Ray::new(DVec3::ZERO, DVec3::Z);
        let hit = agg.closest(&objects, &ray, 1e-4, f64::INFINITY, |_| true);
        assert!(hit.is_some_and(|h| (h.t - 1.0).abs() < 1e-6), "{hit:?}");
    }

    /// Balls scattered in a cube, and one whose box, not itself, holds the point `eye`.
    fn scattered_balls(n: usize, eye: DVec3) -> Vec<Object> {
        let mut next = crate::test_rng::uniform(3);
        let mut objects: Vec<Object> = (0..n)
            .map(|k| {
                let c = DVec3::new(next(), next(), next()) * 20.0 - 10.0;
                let r = 0.2 + next();
                // Balls, and boxes, whose nearest hits are their boxes' nearest points.
                Object::from_shape(if k % 2 == 0 {
                    Shape::Sphere(Sphere::new(c, r))
                } else {
                    Shape::Box(crate::scene::shape::BoxShape::new(c - r, c + r))
                })
            })
            .collect();
        let corner = eye + DVec3::splat(0.45);
        objects.push(Object::from_shape(Shape::Sphere(Sphere::new(corner, 0.5))));
        objects
    }

    #[test]
    fn rays_from_the_eye_find_what_the_tree_finds() {
        let eye = DVec3::new(0.5, 1.0, -2.0);
        let objects = scattered_balls(1500, eye);
        let tree = Aggregate::build(&objects);
        let grid = Aggregate::build(&objects).with_direction_grids(Some(eye), &[]);
        assert!(grid.eye.as_ref().is_some_and(|g| !g.around.is_empty()));
        for k in 0..4000 {
            let a = k as f64 * 0.618;
            let d = DVec3::new(
                a.cos() * (k as f64 * 0.37).sin(),
                (k as f64 * 0.37).cos(),
                a.sin(),
            );
            let ray = Ray::new(eye, d.normalize());
            let expect = tree
                .closest(&objects, &ray, 1e-4, f64::INFINITY, |i| {
                    !i.is_multiple_of(7)
                })
                .map(|h| (h.object, h.t));
            let got = grid
                .closest(&objects, &ray, 1e-4, f64::INFINITY, |i| {
                    !i.is_multiple_of(7)
                })
                .map(|h| (h.object, h.t));
            assert_eq!(got, expect, "ray {k}");
            // A limit short of the hit.
            let limit = expect.map_or(5.0, |(_, t)| t * 0.9);
            assert!(
                grid.closest(&objects, &ray, 1e-4, limit, |_| true)
                    .is_none_or(|h| h.t < limit)
            );
        }
    }

    #[test]
    fn shadow_rays_towards_a_light_find_what_the_tree_finds() {
        let light = DVec3::new(-1.0, 2.0, 0.5);
        let objects = scattered_balls(301, light);
        let tree = Aggregate::build(&objects);
        let grid = Aggregate::build(&objects).with_direction_grids(None, &[light]);
        assert!(grid.lights.len() == 1 && !grid.lights[0].around.is_empty());
        let (mut blocked, mut hint_tree, mut hint_grid) = (0, None, None);
        for k in 0..4000 {
            let f = k as f64;
            let p = DVec3::new((f * 0.31).sin(), (f * 0.17).cos(), (f * 0.07).sin()) * 12.0;
            let dist = (light - p).length();
            let ray = Ray::new(p, (light - p) * (1.0 / dist));
            let t_max = dist - 1e-3;
            let filter = |i: usize| !i.is_multiple_of(5);
            let expect = tree.any_hinted(&objects, &ray, 1e-4, t_max, filter, &mut hint_tree);
            let got = grid.any_toward(
                &objects,
                light,
                dist,
                &ray,
                1e-4,
                t_max,
                filter,
                &mut hint_grid,
            );
            assert_eq!(got, expect, "ray {k}");
            blocked += usize::from(got);
        }
        // Both answers occur.
        assert!(blocked > 400 && blocked < 3600, "{blocked}");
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
                .filter_map(|(i, o)| o.nearest(&ray, 1e-4, f64::INFINITY).map(|h| (i, h.t)))
                .min_by(|a, b| a.1.total_cmp(&b.1));
            let got = agg
                .closest(&objects, &ray, 1e-4, f64::INFINITY, |_| true)
                .map(|h| (h.object, h.t));
            assert_eq!(got, brute, "ray {k}");
        }
    }

    #[test]
    fn traversal_stack_spills_past_its_inline_entries_in_order() {
        let mut stack = TraversalStack::new();
        for v in 0..200u32 {
            stack.push(v);
        }
        assert_eq!(stack.len(), 200);
        for v in (0..200u32).rev() {
            assert_eq!(stack.pop(), Some(v));
        }
        assert!(stack.is_empty());
        assert_eq!(stack.pop(), None);
    }

    #[test]
    fn a_hint_changes_no_shadow_answer() {
        let mut objects: Vec<Object> = (0..40).map(|i| ball(i as f64 * 0.9, 0.4)).collect();
        objects.push(Object::from_shape(Shape::Plane(
            crate::scene::shape::Plane::new(DVec3::Y, -0.2),
        )));
        let agg = Aggregate::build(&objects);
        let mut hint = None;
        for k in 0..400 {
            let x = k as f64 * 0.09;
            let origin = DVec3::new(x, 3.0, -4.0 + (k % 7) as f64);
            let ray = Ray::new(origin, DVec3::new(0.3, -1.0, 0.6).normalize());
            let t_max = if k % 3 == 0 { 2.0 } else { 30.0 };
            let expected = agg.any(&objects, &ray, 1e-4, t_max, |_| true);
            // The last blocker, a stale one, or none.
            if k % 11 == 0 {
                hint = Some(k % objects.len());
            }
            let got = agg.any_hinted(&objects, &ray, 1e-4, t_max, |i| i != 5, &mut hint);
            let filtered = agg.any(&objects, &ray, 1e-4, t_max, |i| i != 5);
            assert_eq!(got, filtered, "ray {k}");
            assert!(expected || !got);
            assert_eq!(hint.is_some(), got, "ray {k}: the blocker found, or none");
        }
    }

    #[test]
    fn a_beam_gives_the_answers_of_the_tree_for_rays_inside_its_pyramid() {
        let mut objects: Vec<Object> = (0..60)
            .map(|i| {
                let (x, z) = ((i % 10) as f64 * 0.8 - 4.0, (i / 10) as f64 * 0.9 - 2.0);
                let centre = DVec3::new(x, (i % 3) as f64 * 0.7, z);
                Object::from_shape(Shape::Sphere(Sphere::new(centre, 0.3)))
            })
            .collect();
        objects.push(Object::from_shape(Shape::Plane(
            crate::scene::shape::Plane::new(DVec3::Y, -0.5),
        )));
        let agg = Aggregate::build(&objects);
        let light = DVec3::new(1.0, 8.0, 0.5);
        for k in 0..30 {
            let apex = DVec3::new(-4.0 + k as f64 * 0.3, -0.4, -2.0 + (k % 5) as f64);
            let axis = (light - apex).normalize();
            let (u, v) = axis.any_orthonormal_pair();
            let corners = [(1.0, 1.0), (1.0, -1.0), (-1.0, -1.0), (-1.0, 1.0)]
                .map(|(a, b)| light + (u * a + v * b) * 0.3 * (light - apex).length());
            let cone = Frustum::new(apex, corners, axis, (light - apex).length() * 1.1, 0.9);
            let mut beam = Beam::default();
            let one = |i: usize| i % 7 != 3;
            if !agg.beams(
                &objects,
                &cone,
                one,
                |_| false,
                [&mut beam, &mut Beam::default()],
            ) {
                continue;
            }
            // Rays along the axis and tilted within the pyramid.
            for (a, b) in [
                (0.0, 0.0),
                (0.2, 0.0),
                (0.0, -0.2),
                (0.15, 0.15),
                (-0.17, 0.1),
            ] {
                let ray = Ray::new(apex, (axis + u * a + v * b).normalize());
                let filter = |i: usize| i % 7 != 3;
                let t_max = (light - apex).length();
                let (mut h1, mut h2) = (None, None);
                let tree = agg.any_hinted(&objects, &ray, 1e-4, t_max, filter, &mut h1);
                let cone = agg.any_in_beam(&objects, &beam, &ray, 1e-4, t_max, filter, &mut h2);
                assert_eq!(tree, cone, "ray {k} {a} {b}");
                let tree = agg
                    .closest(&objects, &ray, 1e-4, t_max, filter)
                    .map(|h| h.t);
                let cone = agg
                    .closest_in_beam(&objects, &beam, &ray, 1e-4, t_max, filter)
                    .map(|h| h.t);
                assert_eq!(tree, cone, "ray {k} {a} {b}");
            }
        }
    }

    #[test]
    fn planes_and_balls_a_pyramid_clears_meet_none_of_its_rays() {
        use crate::scene::geometry::MIN_ISECT_DEPTH;
        use crate::scene::shape::{Geometry, Plane};
        let mut next = crate::test_rng::uniform(17);
        let mut pick = |lo: f64, hi: f64| lo + (hi - lo) * next();
        let mut flip = crate::test_rng::uniform(18);
        let (mut planes_cleared, mut balls_cleared) = (0, 0);
        for case in 0..400 {
            let n = DVec3::new(pick(-0.4, 0.4), 1.0, pick(-0.4, 0.4)).normalize();
            let plane = Plane::new(n, pick(-2.0, 2.0));
            // An apex on the plane as a hit point is (rounded), just off it on either
            // side, or well above it.
            let foot = DVec3::new(pick(-5.0, 5.0), 0.0, pick(-5.0, 5.0));
            let on = foot - n * (n.dot(foot) + plane.distance);
            let apex = on + n * [0.0, 1e-12, -1e-12, -1e-3, pick(0.0, 3.0)][case % 5];
            let centre = apex + DVec3::new(pick(-6.0, 6.0), pick(-2.0, 9.0), pick(-6.0, 6.0));
            let axis = (centre - apex).normalize();
            let (u, v) = axis.any_orthonormal_pair();
            let size = pick(0.1, 2.0);
            let corners = [(1.0, 1.0), (1.0, -1.0), (-1.0, -1.0), (-1.0, 1.0)]
                .map(|(a, b)| centre + (u * a + v * b) * size);
            let length = corners
                .iter()
                .map(|c| (*c - apex).length())
                .fold(0.0, f64::max);
            let cos = corners
                .iter()
                .map(|c| (*c - apex).normalize().dot(axis))
                .fold(1.0, f64::min);
            let frustum = Frustum::new(apex, corners, axis, length, cos - 1e-9);
            let ball = Sphere::new(
                apex + DVec3::new(pick(-4.0, 4.0), pick(-1.0, 6.0), pick(-4.0, 4.0)),
                pick(0.05, 1.0),
            );
            let plane_clear = plane.misses_pyramid(&frustum.pyramid);
            let ball_clear = ball.misses_pyramid(&frustum.pyramid);
            planes_cleared += usize::from(plane_clear);
            balls_cleared += usize::from(ball_clear);
            // Rays to points of the quadrilateral, its corners and edges included.
            for _ in 0..60 {
                let (a, b) = (pick(-1.0, 1.0).clamp(-1.0, 1.0), pick(-1.0, 1.0));
                let (a, b) = if flip() < 0.2 {
                    (a.signum(), b)
                } else {
                    (a, b)
                };
                let target = centre + (u * a + v * b) * size;
                let d = target - apex;
                let ray = Ray::new(apex, d * (1.0 / d.length()));
                // Shadow rays stop short of the light (`SHADOW_TOLERANCE`).
                let far = d.length() - 1e-3;
                if plane_clear {
                    assert!(!plane.any(&ray, MIN_ISECT_DEPTH, far), "case {case}: plane");
                }
                if ball_clear {
                    assert!(!ball.any(&ray, MIN_ISECT_DEPTH, far), "case {case}: ball");
                }
            }
        }
        // The tests above are not vacuous: most planes below the lights, and many balls,
        // are left out.
        assert!(planes_cleared > 150, "{planes_cleared} planes cleared");
        assert!(balls_cleared > 100, "{balls_cleared} balls cleared");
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
