//! Tracing one ray: nearest hit through the BVH, POV-Ray's lighting at the hit (ambient,
//! diffuse, phong, specular, hard shadows, fade), reflection, and refraction through the
//! objects' interiors, with POV-Ray's trace-level and `adc_bailout` rules, and the sky,
//! rainbows and fogs along each ray (`Trace::TraceRay`, `ComputeLightedTexture`,
//! `ComputeReflection`, `ComputeRefraction`, `ComputeSky`, `ComputeRainbow`,
//! `ComputeFog` in trace.cpp).

use glam::{DVec3, Vec3, Vec4};
use smallvec::SmallVec;

use super::gouraud::GouraudTable;
use super::shading::{
    diffuse_intensity, highlight_colour, irid_factor, metallic_tint, opacity, phong_intensity,
    specular_intensity,
};
use super::spectral::SpectralBand;
use crate::accel::{Aggregate, Beam, Frustum, Hit};
use crate::scene::atmosphere::{
    NO_HIT_DEPTH, apply_fogs, background_layer, fog_terms, rainbows_with_transmit,
};
use crate::scene::colour::{greyscale, scale};
use crate::scene::geometry::{EPSILON, MIN_ISECT_DEPTH, Ray, SHADOW_TOLERANCE};
use crate::scene::interior::Interior;
use crate::scene::light::{AreaLight, LightKind, LightSource};
use crate::scene::pattern::Surface;
use crate::scene::texture::{Finish, Texture, TextureBlend, TexturePattern};
use crate::scene::{Object, Scene};

/// The interiors a ray is inside, innermost (last entered) last (POV-Ray's
/// `Ray::interiors`).
pub type Interiors<'s> = SmallVec<[&'s Interior; 4]>;

/// What kind of ray is traced, as POV-Ray's ray flags: decides which objects it sees.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RayKind {
    /// From the camera.
    pub primary: bool,
    /// A reflected ray, or refracted after a reflection.
    pub reflection: bool,
    /// A refracted or transmitted ray, or reflected after a refraction.
    pub refraction: bool,
    /// The band of wavelengths of a ray split by dispersion (a monochromatic ray).
    pub band: Option<SpectralBand>,
}

impl RayKind {
    /// A camera ray.
    pub const PRIMARY: RayKind = RayKind {
        primary: true,
        reflection: false,
        refraction: false,
        band: None,
    };

    /// Seen as the image: `no_image` objects are skipped (`Ray::IsImageRay`).
    fn image(self) -> bool {
        self.primary || (self.refraction && !self.reflection)
    }

    /// The kind of a ray reflected from this one (`Ray::SetFlags(ReflectionRay, …)`).
    fn reflected(self) -> RayKind {
        RayKind {
            primary: false,
            reflection: true,
            refraction: self.refraction,
            band: self.band,
        }
    }

    /// The kind of a ray refracted or transmitted from this one.
    fn refracted(self) -> RayKind {
        RayKind {
            primary: false,
            reflection: self.reflection,
            refraction: true,
            band: self.band,
        }
    }
}

/// A ray being traced: where it goes, its kind and the interiors it is inside.
#[derive(Clone, Copy)]
struct RayCtx<'a, 's> {
    ray: &'a Ray,
    kind: RayKind,
    interiors: &'a Interiors<'s>,
    /// Hits at this distance or beyond are not seen (a mesh camera's longest distance;
    /// infinite for every other ray).
    limit: f64,
}

/// Where a texture is lit: the point, the pattern point, the shading normal (facing the
/// ray, perturbed), the raw normal (facing the ray), the hit distance and the object's
/// interior.
struct SurfacePoint<'c, 's> {
    p: DVec3,
    q: DVec3,
    n: DVec3,
    raw: DVec3,
    depth: f64,
    interior: &'s Interior,
    double_illuminate: bool,
    /// The object hit and its part, for the pattern points of lower texture layers.
    hit: Option<(&'s Object, u32)>,
    /// The texture patterns the texture here is an entry of.
    frames: Frames<'s>,
    /// The object's light group and whether the scene's lights light it.
    lights: (Option<u32>, bool),
    /// The shadow tests of the scene's lights already made at this point.
    shadows: &'c ShadowCache,
    /// The normal the surface's patterns see (POV-Ray's `PNormal`): the raw normal, then
    /// each layer's perturbed normal as the layers are lit, across the entries of texture
    /// patterns too.
    pnormal: &'c std::cell::Cell<DVec3>,
}

/// What each of the scene's lights sends to one hit point once shadowed, kept while the
/// point's textures are lit so that a light is shadow-tested once per point (POV-Ray's
/// `lightColorCache`, reset in `ComputeTextureColour`; a light group's lights are not
/// kept). It decides how many values jittered area lights draw. One slot per light.
type ShadowCache = [std::cell::Cell<Option<Vec3>>];

/// How many lights' shadows a hit point keeps on the stack; a scene with more keeps them
/// on the heap.
const STACK_SHADOWS: usize = 16;

/// `let $name: &mut [T]` of `$len` copies of the constant `$init`: on the stack, in the
/// caller's frame, for up to `$cap`, else on the heap. A macro, not a function: the
/// slots are filled where they live, not built and copied out of a call.
macro_rules! scratch_slice {
    ($name:ident, $len:expr, $init:expr, $cap:expr) => {
        let len = $len;
        let mut stack = [const { $init }; $cap];
        let mut heap;
        let $name = if len <= $cap {
            &mut stack[..len]
        } else {
            heap = vec![$init; len];
            &mut heap[..]
        };
    };
}

/// An empty [`ShadowCache`] for the scene's lights, as a slice named `$name`, on the
/// stack for up to [`STACK_SHADOWS`] lights ([`scratch_slice`]).
macro_rules! shadow_cache {
    ($name:ident, $scene:expr) => {
        scratch_slice!(
            $name,
            $scene.lights.len(),
            std::cell::Cell::new(None),
            STACK_SHADOWS
        );
        let $name: &ShadowCache = $name;
    };
}

/// How deep texture patterns nest with their normals warped through each (POV-Ray keeps
/// every one in its `warps` list); deeper ones are evaluated at their point all the same.
const MAX_FRAMES: usize = 4;

/// The texture patterns a texture is an entry of, outermost first.
type Frames<'s> = [Option<&'s TexturePattern>; MAX_FRAMES];

/// `frames` with `tp` added inside them.
fn push_frame<'s>(mut frames: Frames<'s>, tp: &'s TexturePattern) -> Frames<'s> {
    if let Some(slot) = frames.iter_mut().find(|f| f.is_none()) {
        *slot = Some(tp);
    }
    frames
}

/// The shading normal of texture layer `layer` at pattern point `q` for the raw normal
/// `raw`: perturbed by the layer's normal pattern, taken into and back out of the space
/// of each texture pattern it sits in (POV-Ray `Warp_Normal`, `Perturb_Normal`,
/// `UnWarp_Normal`).
///
/// With a `surface`, its patterns see it and the surface's normal becomes the perturbed
/// one as `Perturb_Normal` leaves it, inside the texture patterns' space.
fn layer_normal(
    frames: &Frames<'_>,
    layer: &Texture,
    raw: DVec3,
    q: DVec3,
    surface: Option<(&std::cell::Cell<DVec3>, DVec3, DVec3)>,
) -> DVec3 {
    if layer.normal.is_none() {
        return raw;
    }
    let mut n = raw;
    for f in frames.iter().flatten() {
        n = f.warp_normal(n);
    }
    n = match surface {
        Some((pnormal, point, direction)) => {
            let s = Surface {
                point,
                normal: pnormal.get(),
                direction,
            };
            let n = layer.shading_normal_on(n, q, Some(&s));
            pnormal.set(n);
            n
        }
        None => layer.shading_normal(n, q),
    };
    for f in frames.iter().rev().flatten() {
        n = f.unwarp_normal(n);
    }
    n
}

/// The colour (or shadow filter) a texture pattern makes at pattern point `t` from
/// what `entry` gives for each of its entries (POV-Ray `ComputeOneTextureColour`): the
/// entry above the value first, then the one below, blended as `f·a + (1 − f)·b` with
/// each product rounded to single precision (`value1 * resultcolour + value2 * c2`); or
/// `Σ wᵢ·cᵢ / Σ wᵢ` for `average` (`ComputeAverageTextureColours`). The fourth channel
/// (a transmit) is blended as the colour.
fn mix_entries<'s>(
    tp: &'s TexturePattern,
    t: DVec3,
    surface: Option<&Surface>,
    mut entry: impl FnMut(&'s Texture) -> Vec4,
) -> Vec4 {
    match tp.blend(t, surface) {
        TextureBlend::Map { cur, prev: None } => entry(cur),
        TextureBlend::Map {
            cur,
            prev: Some((prev, f)),
        } => {
            let (a, b) = (entry(cur), entry(prev));
            let g = 1.0 - f;
            let mix = |x: f32, y: f32| (x as f64 * f) as f32 + (y as f64 * g) as f32;
            Vec4::new(mix(a.x, b.x), mix(a.y, b.y), mix(a.z, b.z), mix(a.w, b.w))
        }
        TextureBlend::Average(entries) => {
            let mut sum = Vec4::ZERO;
            let mut total = 0.0f32;
            for (w, tex) in entries {
                sum += entry(tex) * *w;
                total += *w;
            }
            sum / total
        }
    }
}

impl SurfacePoint<'_, '_> {
    /// What the patterns evaluated here see of the surface hit by a ray along `direction`.
    fn surface(&self, direction: DVec3) -> Surface {
        Surface {
            point: self.p,
            normal: self.pnormal.get(),
            direction,
        }
    }

    /// The normal of `layer` at pattern point `q` (see [`layer_normal`]), its patterns on
    /// this surface.
    fn layer_normal(&self, layer: &Texture, q: DVec3, direction: DVec3) -> DVec3 {
        layer_normal(
            &self.frames,
            layer,
            self.raw,
            q,
            Some((self.pnormal, self.p, direction)),
        )
    }

    /// Where `layer`, a lower layer of the texture at this point, evaluates its patterns:
    /// inside a texture pattern, at the pattern's point like the top layer.
    fn layer_point(&self, layer: &Texture) -> DVec3 {
        if self.frames[0].is_some() {
            return self.q;
        }
        match self.hit {
            Some((object, sub)) => object.pattern_point(layer, sub, self.p),
            None => self.p,
        }
    }
}

/// Traces rays through one scene.
pub struct Tracer<'s> {
    scene: &'s Scene,
    aggregate: Aggregate,
    gouraud: Option<GouraudTable>,
    /// Per object: whether it blocks light completely (casts a shadow, opaque textures).
    opaque_blocker: Vec<bool>,
    /// Per object: whether it filters light (casts a shadow, some transparency).
    transparent_blocker: Vec<bool>,
    /// Whether any object filters light: otherwise shadow rays need one query only.
    any_transparent: bool,
    /// The interiors of the top-level objects the camera is in (POV-Ray
    /// `TracePixel::InitRayContainerState`), in [`Tracer::containing_order`].
    camera_interiors: Interiors<'s>,
    /// The objects in the order POV-Ray's bounding tree lists them, the order in which
    /// it fills a camera ray's list of containing interiors (`InitRayContainerStateTree`).
    containing_order: Vec<usize>,
    /// Whether an alpha channel is written (`+UA`): rays that are not reflected see the
    /// background as given, transparency included.
    alpha: bool,
}

thread_local! {
    /// The transmit (1 − alpha) of the colour the last traced ray returned on this
    /// thread: POV-Ray carries it as a fifth channel of the colour. Set by every
    /// [`Tracer::trace`]; read after a refracted ray and by the camera sample.
    static TRANSMIT: std::cell::Cell<f32> = const { std::cell::Cell::new(0.0) };
}

/// Records the transmit of the colour being returned (see [`TRANSMIT`]).
#[inline]
fn set_transmit(t: f32) {
    TRANSMIT.set(t);
}

/// The transmit (1 − alpha) of the colour the last ray traced on this thread returned:
/// 0 for an opaque colour, 1 where only the transparent background was seen.
#[inline]
pub fn last_transmit() -> f32 {
    TRANSMIT.get()
}

/// Hard cap on nested rays (transmitted rays included) in one trace.
pub const MAX_RAY_DEPTH: u32 = 256;

thread_local! {
    /// Nesting depth of [`Tracer::trace`] on this thread.
    static RAY_DEPTH: std::cell::Cell<u32> = const { std::cell::Cell::new(0) };
}

/// Slots of [`LAST_BLOCKER`].
const BLOCKER_SLOTS: usize = 8;

thread_local! {
    /// The object that last blocked a shadow ray of a light on this thread, as (the
    /// light's [`light_key`], object index), in the light's [`light_slot`]: the hint of
    /// [`Aggregate::any_hinted`]. Only a hint, so a slot shared by two lights, or left
    /// from another scene, changes no answer.
    static LAST_BLOCKER: std::cell::RefCell<[Option<(usize, usize)>; BLOCKER_SLOTS]> =
        const { std::cell::RefCell::new([None; BLOCKER_SLOTS]) };
}

/// A light's key in [`LAST_BLOCKER`]: its address.
#[inline]
fn light_key(light: &LightSource) -> usize {
    std::ptr::from_ref(light) as usize
}

/// A light's slot in [`LAST_BLOCKER`].
#[inline]
fn light_slot(light: &LightSource) -> usize {
    light_key(light) / std::mem::size_of::<LightSource>().max(1) % BLOCKER_SLOTS
}

/// Runs `f` on the last blocker [`LAST_BLOCKER`] holds for `light` (none when its slot
/// holds another light's), and keeps what `f` leaves in it.
#[inline]
fn with_last_blocker<R>(light: &LightSource, f: impl FnOnce(&mut Option<usize>) -> R) -> R {
    LAST_BLOCKER.with(|cache| {
        let mut cache = cache.borrow_mut();
        let slot = &mut cache[light_slot(light)];
        let mut hint = slot.and_then(|(l, o)| (l == light_key(light)).then_some(o));
        let r = f(&mut hint);
        *slot = hint.map(|o| (light_key(light), o));
        r
    })
}

/// Whether the shadow rays of `light` all end at its location (a point light or
/// spotlight without an area, not parallel), so that a direction grid round it serves
/// them.
fn ends_at_location(light: &LightSource) -> bool {
    light.area.is_none()
        && !light.parallel
        && light.kind != LightKind::Cylinder
        && !light.shadowless
}

/// The locations of the scene's lights whose shadow rays a direction grid serves, in
/// scene order, then the light groups'.
fn grid_lights(scene: &Scene) -> Vec<DVec3> {
    scene
        .lights
        .iter()
        .chain(scene.light_groups.iter().flatten())
        .filter(|l| ends_at_location(l))
        .map(|l| l.location)
        .collect()
}

/// Whether fog and media attenuate `light` along its shadow rays (`media_interaction`
/// and `media_attenuation` both on).
#[inline]
fn fogs_shadows(light: &LightSource) -> bool {
    light.media_interaction && light.media_attenuation
}

/// What the shadow rays of one area light's grid walk from one point share: the objects
/// they may meet, opaque then filtering ([`Aggregate::beams`], none when they walk the
/// tree), and the light's last blocker, passed from ray to ray.
struct GridRays<'b> {
    beam: Option<&'b [Beam; 2]>,
    hint: Option<usize>,
    /// Whether the beam holds nothing and nothing else acts on the rays (no fog, no
    /// `projected_through`): every grid light then sends its colour unchanged, and no
    /// ray is traced.
    clear: bool,
}

impl<'s> Tracer<'s> {
    /// Builds the acceleration structure for `scene`.
    pub fn new(scene: &'s Scene) -> Self {
        let opaque_blocker: Vec<bool> = scene
            .objects
            .iter()
            .map(|o| !o.flags.no_shadow && o.is_opaque())
            .collect();
        let transparent_blocker: Vec<bool> = scene
            .objects
            .iter()
            .map(|o| !o.flags.no_shadow && !o.is_opaque())
            .collect();
        let any_transparent = transparent_blocker.iter().any(|&t| t);
        // POV-Ray's object list holds the top-level light sources too. (A light inside a
        // CSG is counted as well: it only matters for scenes of one or two objects.)
        let top_level = scene.objects.len() + scene.lights.len();
        let containing_order = crate::accel::bounding_slab_order(&scene.objects, top_level);
        let camera_interiors =
            containing_interiors(&scene.objects, &containing_order, scene.camera.location);
        Tracer {
            scene,
            aggregate: Aggregate::build(&scene.objects)
                .with_direction_grids(Some(scene.camera.location), &grid_lights(scene)),
            gouraud: None,
            opaque_blocker,
            transparent_blocker,
            any_transparent,
            camera_interiors,
            containing_order,
            alpha: false,
        }
    }

    /// Traces for an image with an alpha channel (`+UA`): rays that are not reflected
    /// see the scene's [`Scene::background_alpha`], and each ray's transmit is kept
    /// (see [`last_transmit`]).
    pub fn with_alpha(mut self, alpha: bool) -> Self {
        self.alpha = alpha;
        self
    }

    /// Switches meshes to Gouraud shading: each vertex is lit once, and hits interpolate
    /// the vertex colours (a povrs extension; POV-Ray has no Gouraud mode).
    pub fn with_gouraud(mut self) -> Self {
        self.gouraud = Some(GouraudTable::build(&self));
        self
    }

    /// Whether rays are traced for an alpha channel (see [`Tracer::with_alpha`]).
    pub fn alpha(&self) -> bool {
        self.alpha
    }

    /// The scene being traced.
    pub fn scene(&self) -> &Scene {
        self.scene
    }

    /// Colour seen along a camera ray. A ray that leaves from elsewhere than the eye
    /// (orthographic, cylinder 3 and 4, focal blur) starts in the interiors of the
    /// objects containing its own origin (POV-Ray `InitRayContainerState(ray, true)`).
    pub fn trace_camera_ray(&self, ray: &crate::scene::camera::CameraRay) -> Vec3 {
        if !ray.moved_origin {
            return self.trace_primary(&ray.ray);
        }
        let interiors =
            containing_interiors(&self.scene.objects, &self.containing_order, ray.ray.origin);
        let ctx = RayCtx {
            ray: &ray.ray,
            kind: RayKind::PRIMARY,
            interiors: &interiors,
            limit: ray.max_distance,
        };
        self.trace(ctx, 1.0, 0, false)
    }

    /// Colour seen along a primary ray.
    pub fn trace_primary(&self, ray: &Ray) -> Vec3 {
        let ctx = RayCtx {
            ray,
            kind: RayKind::PRIMARY,
            interiors: &self.camera_interiors,
            limit: f64::INFINITY,
        };
        self.trace(ctx, 1.0, 0, false)
    }

    /// Colour seen along a ray whose contribution to the pixel is `weight`, traced at
    /// trace level `level` (POV-Ray `Trace::TraceRay`): black once the level reaches
    /// `max_trace_level` or the weight falls below `adc_bailout`; a ray continued
    /// straight through a surface (`continued`) does not take a level.
    ///
    /// Continued rays still nest calls: past [`MAX_RAY_DEPTH`] nested rays the ray is
    /// black, so no scene can exhaust the stack.
    fn trace(&self, ctx: RayCtx<'_, 's>, weight: f64, level: u32, continued: bool) -> Vec3 {
        // POV-Ray passes the weight as a single-precision colour component.
        let weight = weight as f32 as f64;
        let settings = &self.scene.settings;
        if level >= settings.max_trace_level || weight < settings.adc_bailout {
            set_transmit(0.0);
            return Vec3::ZERO;
        }
        let depth = RAY_DEPTH.get();
        if depth >= MAX_RAY_DEPTH {
            set_transmit(0.0);
            return Vec3::ZERO;
        }
        RAY_DEPTH.set(depth + 1);
        let level = if continued { level } else { level + 1 };
        let c = self.trace_at_level(ctx, weight, level);
        RAY_DEPTH.set(depth);
        c
    }

    fn trace_at_level(&self, ctx: RayCtx<'_, 's>, weight: f64, level: u32) -> Vec3 {
        let objects = &self.scene.objects;
        // Image rays do not see `no_image` objects, reflected rays not `no_reflection`
        // ones (POV-Ray's `NoSomethingFlagRayObjectCondition`).
        let image = ctx.kind.image();
        let reflection = ctx.kind.reflection;
        let hit = self
            .aggregate
            .closest(objects, ctx.ray, MIN_ISECT_DEPTH, ctx.limit, |i| {
                let f = &objects[i].flags;
                !((image && f.no_image) || (reflection && f.no_reflection))
            });
        let atmosphere = &self.scene.atmosphere;
        let (c, depth) = match hit {
            None => (self.sky(ctx), NO_HIT_DEPTH),
            Some(hit) => (self.shade(ctx, &hit, weight, level), hit.t),
        };
        // Rainbows, then fogs, along the ray's length when it runs through the
        // atmosphere or hollow objects only (`Trace::TraceRay`: `IsHollowRay`).
        if atmosphere.rainbows.is_empty() && atmosphere.fogs.is_empty()
            || !ctx.interiors.iter().all(|i| i.hollow)
        {
            return c;
        }
        let d = ctx.ray.direction;
        let c = if atmosphere.rainbows.is_empty() {
            c
        } else {
            let (c, transmit) =
                rainbows_with_transmit(&atmosphere.rainbows, d, depth, c, super::random::next);
            if self.alpha {
                set_transmit(last_transmit() * transmit);
            }
            c
        };
        if atmosphere.fogs.is_empty() {
            return c;
        }
        let noise = self.scene.settings.noise_generator;
        if self.alpha {
            // The fogs let through as much of the transmit as of the grey light.
            let (sum_col, sum_att) = fog_terms(&atmosphere.fogs, ctx.ray, depth, noise, false);
            set_transmit(last_transmit() * crate::scene::colour::grey_level(sum_att) as f32);
            return sum_col + sum_att * c;
        }
        apply_fogs(&atmosphere.fogs, ctx.ray, depth, c, noise, false)
    }

    /// The colour of a ray that hits nothing (POV-Ray `Trace::ComputeSky`): the sky
    /// sphere over the background. With an alpha channel, a ray that is not reflected
    /// sees the background as given, with its transmit (and, before 3.7, only
    /// transparent black); a reflected one its colour, opaque.
    fn sky(&self, ctx: RayCtx<'_, 's>) -> Vec3 {
        let scene = self.scene;
        let sky = scene.atmosphere.sky_sphere.as_ref();
        let d = ctx.ray.direction;
        if self.alpha && !ctx.kind.reflection {
            if scene.settings.gamma.pre_37() {
                set_transmit(1.0);
                return Vec3::ZERO;
            }
            let bg = &scene.background_alpha;
            let (c, t) = match sky {
                Some(sky) => sky.colour_alpha(d, bg),
                None => background_layer(Vec3::ZERO, Vec3::ONE, bg),
            };
            set_transmit(t);
            return c;
        }
        set_transmit(0.0);
        let bg = if self.alpha {
            scene.background_alpha.rgb
        } else {
            scene.background.rgb
        };
        match sky {
            Some(sky) => sky.colour(d, bg),
            None => bg,
        }
    }

    /// Surface colour at the hit of a ray (POV-Ray `ComputeTextureColour`).
    fn shade(&self, ctx: RayCtx<'_, 's>, hit: &Hit<'s>, weight: f64, level: u32) -> Vec3 {
        let object = hit.leaf;
        let ray = ctx.ray;
        let p = ray.at(hit.t);
        let eye = ray.direction;
        // The normal always faces the incoming ray, so both sides are lit alike.
        let mut n = object.normal(p, hit.sub);
        // An inverted shape's normal points into it (POV-Ray turns it round first), and a
        // normal pointing along the ray means a hit from inside (`normaldirection > 0`):
        // the interior texture, if any, is used there.
        if object.flags.inverted {
            n = -n;
        }
        let from_inside = n.dot(eye) > 0.0;
        if from_inside {
            n = -n;
        }
        let double_illuminate = object.flags.double_illuminate;
        shadow_cache!(shadows, self.scene);
        let pnormal = std::cell::Cell::new(n);
        // A blob whose components have textures blends them, each lit on its own and
        // weighted (POV-Ray `ComputeLightedTexture`: textures below `adc_bailout` are
        // skipped, the weighted colours summed in single precision).
        // Bump mapping perturbs the normal after it has been turned to face the ray.
        let surface = |texture: &Texture, q| SurfacePoint {
            p,
            q,
            n: layer_normal(&[None; MAX_FRAMES], texture, n, q, Some((&pnormal, p, eye))),
            raw: n,
            depth: hit.t,
            interior: &object.interior,
            double_illuminate,
            hit: Some((object, hit.sub)),
            frames: [None; MAX_FRAMES],
            lights: (object.flags.light_group, object.flags.no_global_lights),
            shadows,
            pnormal: &pnormal,
        };
        if let Some(textures) = object.blended_textures(p) {
            let mut sum = Vec3::ZERO;
            let mut transmit = 0.0f32;
            for (w, texture, q) in textures {
                if (w as f64) < self.scene.settings.adc_bailout {
                    continue;
                }
                let at = surface(texture, q);
                sum += self.texture_colour(ctx, &at, texture, weight, level) * w;
                transmit += w * last_transmit();
            }
            set_transmit(transmit);
            return sum;
        }
        let texture = match (&object.interior_texture, from_inside) {
            (Some(t), true) => t,
            _ => object.texture_for(hit.sub),
        };
        let q = object.pattern_point(texture, hit.sub, p);
        if let Some(colours) = self.gouraud.as_ref().and_then(|g| g.colours(hit.object))
            && let Some(shape) = object.shape()
        {
            set_transmit(0.0);
            return colours.at(shape, hit.sub, p);
        }
        let at = surface(texture, q);
        self.texture_colour(ctx, &at, texture, weight, level)
    }

    /// A texture's colour at a surface point (POV-Ray `ComputeOneTextureColour`): a plain
    /// texture lit, or the entries a texture pattern picks there, each lit on its own at
    /// the pattern's point and blended.
    fn texture_colour(
        &self,
        ctx: RayCtx<'_, 's>,
        at: &SurfacePoint<'_, 's>,
        texture: &'s Texture,
        weight: f64,
        level: u32,
    ) -> Vec3 {
        let Some(tp) = texture.pattern.as_deref() else {
            return self.lit_texture(ctx, at, texture, weight, level);
        };
        let t = tp.point(at.q);
        let frames = push_frame(at.frames, tp);
        let eye = ctx.ray.direction;
        let entry = |tex: &'s Texture| {
            let inner = SurfacePoint { frames, ..*at };
            let entry_at = SurfacePoint {
                q: t,
                n: inner.layer_normal(tex, t, eye),
                ..inner
            };
            self.texture_colour(ctx, &entry_at, tex, weight, level)
        };
        let mixed = mix_entries(tp, t, Some(&at.surface(eye)), |tex| {
            entry(tex).extend(last_transmit())
        });
        set_transmit(mixed.w);
        mixed.truncate()
    }

    /// Colour of a surface point `p` with texture `texture`, unit normal `n` (already
    /// facing the viewer and perturbed), seen along unit direction `eye` from outside
    /// any object: ambient, emission, every light's diffuse and highlights, and what
    /// shows through a transparent pigment and in a reflection.
    /// `q` is where the patterns are evaluated: `p`, or `(u, v, 0)` with `uv_mapping`.
    #[allow(clippy::too_many_arguments)]
    pub fn illuminate(
        &self,
        p: DVec3,
        q: DVec3,
        n: DVec3,
        eye: DVec3,
        texture: &Texture,
        weight: f64,
        double_illuminate: bool,
    ) -> Vec3 {
        let ray = Ray::new(p - eye, eye);
        let none = Interiors::new();
        shadow_cache!(shadows, self.scene);
        let pnormal = std::cell::Cell::new(n);
        let ctx = RayCtx {
            ray: &ray,
            kind: RayKind::PRIMARY,
            interiors: &none,
            limit: f64::INFINITY,
        };
        let at = SurfacePoint {
            p,
            q,
            n,
            raw: n,
            depth: 1.0,
            interior: &crate::scene::interior::OUTSIDE,
            double_illuminate,
            hit: None,
            frames: [None; MAX_FRAMES],
            lights: (None, false),
            shadows,
            pnormal: &pnormal,
        };
        self.lit_texture(ctx, &at, texture, weight, 1)
    }

    /// A texture lit at a surface point (POV-Ray `ComputeLightedTexture`): each layer,
    /// top first, adds its own colour filtered by the layers above it, until too little
    /// shows through; then what is seen through all of them (refracted or transmitted,
    /// along the top layer's normal) and each layer's reflection.
    fn lit_texture(
        &self,
        ctx: RayCtx<'_, 's>,
        at: &SurfacePoint<'_, 's>,
        texture: &Texture,
        weight: f64,
        level: u32,
    ) -> Vec3 {
        let scene = self.scene;
        let adc = scene.settings.adc_bailout;
        let eye = ctx.ray.direction;
        // Per layer: the weight of its reflected ray, its normal, its reflectivity and
        // its reflection exponent (POV-Ray's `WNRX` list).
        let mut reflections: SmallVec<[(f64, DVec3, Vec3, f32); 8]> = SmallVec::new();
        let mut s = Vec3::ZERO;
        // What the layers so far let through (`filCol`) and its grey level (`trans`).
        let mut fil = Vec3::ONE;
        let mut trans = 1.0f64;
        for (k, layer) in texture.layers().enumerate() {
            if trans <= adc {
                break;
            }
            let (q, n) = if k == 0 {
                (at.q, at.n)
            } else {
                let q = at.layer_point(layer);
                (q, at.layer_normal(layer, q, eye))
            };
            let pigment = layer.pigment.colour_on(q, Some(&at.surface(eye)));
            let finish = &layer.finish;
            let c = pigment.rgb;

            // Reflectivity of the layer and the weight of its reflected ray
            // (`ComputeReflectivity`, then the metallic tint).
            let mut reflect_weight = weight * trans;
            let mut reflec = Vec3::ZERO;
            if finish.reflects() {
                let cos_i = -eye.dot(n);
                reflec = self.reflectivity(finish, cos_i, ctx, at.interior, &mut reflect_weight);
                if finish.reflection_metallic != 0.0 {
                    reflec = metallic_tint(reflec, c, finish.reflection_metallic, cos_i);
                }
            }
            reflections.push((reflect_weight, n, reflec, finish.reflection_exponent));

            // The top layer is lit at `at` itself (no copy of the point).
            let lower;
            let layer_at = if k == 0 {
                at
            } else {
                lower = SurfacePoint { q, n, ..*at };
                &lower
            };
            s += self.local_light(layer_at, eye, c, &pigment, finish, ctx.interiors) * fil;

            // What shows through: the filter colour `C·f + t`, dimmed by the reflectivity
            // with `conserve_energy`.
            fil *= pigment.filter_colour();
            if finish.conserve_energy {
                fil *= (Vec3::ONE - reflec).min(Vec3::ONE);
            }
            trans = greyscale(fil).abs().min(1.0) as f64;
        }

        let mut tir = false;
        // The transmit of the point: what shows through of the refracted ray's
        // transmit, none after total internal reflection.
        let mut transmit = 0.0f32;
        if trans > adc {
            let w = weight * fil.abs().max_element() as f64;
            let (seen, total) = self.refraction(ctx, at, &texture.finish, w, level);
            tir = total;
            let mut att = Vec3::splat(at.interior.old_refract);
            if ctx.interiors.iter().any(|i| i.id == at.interior.id) {
                att *= at.interior.fade(at.depth);
            }
            // After total internal reflection the light is not filtered.
            s += if tir { att * seen } else { att * seen * fil };
            if !tir {
                // `grey(att)·t` in single precision, times `trans` in double.
                let grey = crate::scene::colour::grey_level(att) as f32;
                // POV-Ray's `trans` here is the grey level of `filCol` with the weights
                // in double precision.
                let trans = crate::scene::colour::grey_level(fil).abs().min(1.0);
                transmit = (f64::from(grey * last_transmit()) * trans) as f32;
            }
        }

        // The reflections; after total internal reflection those along the top layer's
        // normal were traced already. Every reflection is traced with the top layer's
        // finish, as POV-Ray does.
        // By reference: moving the list into the loop would copy its inline buffer.
        for &(reflect_weight, n, reflec, exponent) in &reflections {
            let same_normal = (n - at.n).abs().max_element() <= EPSILON;
            if (tir && same_normal) || reflec == Vec3::ZERO {
                continue;
            }
            let seen =
                self.reflection(ctx, at.p, n, at.raw, &texture.finish, reflect_weight, level);
            s += if exponent != 1.0 {
                let e = exponent as f64;
                let pw = |r: f32, c: f32| (r as f64 * (c as f64).powf(e)) as f32;
                Vec3::new(
                    pw(reflec.x, seen.x),
                    pw(reflec.y, seen.y),
                    pw(reflec.z, seen.z),
                )
            } else {
                reflec * seen
            };
        }
        set_transmit(transmit);
        s
    }

    /// Ambient, emission and every light's diffuse and highlights.
    fn local_light(
        &self,
        at: &SurfacePoint<'_, 's>,
        eye: DVec3,
        c: Vec3,
        pigment: &crate::scene::colour::Colour,
        finish: &Finish,
        interiors: &Interiors<'s>,
    ) -> Vec3 {
        let scene = self.scene;
        let pre_37 = scene.settings.gamma.pre_37();
        let att = opacity(c, pigment.filter, pigment.transmit, pre_37);

        // Ambient and emission: C·ambient·ambient_light·att + C·emission·att.
        let mut s =
            c * finish.ambient * scene.settings.ambient_light * att + c * finish.emission * att;
        // No light is looked at (nor shadow-tested) for a finish without diffuse,
        // backside diffuse, specular or phong (POV-Ray `ComputeLightedTexture`).
        if finish.diffuse == 0.0
            && finish.diffuse_back == 0.0
            && finish.specular == 0.0
            && finish.phong == 0.0
        {
            return s;
        }
        // The scene's lights unless the object is in a light group without
        // `global_lights`, then its group's (POV-Ray `ComputeDiffuseLight`).
        let (group, no_global) = at.lights;
        let global: &[LightSource] = if no_global { &[] } else { &scene.lights };
        let local: &[LightSource] = match group {
            Some(g) => &scene.light_groups[g as usize],
            None => &[],
        };
        let lights = global.iter().enumerate().map(|(i, l)| (Some(i), l));
        for (index, light) in lights.chain(local.iter().map(|l| (None, l))) {
            s += self.one_light(light, index, at, eye, c, finish, att, interiors);
        }
        s
    }

    /// One light's diffuse and highlights at a surface point (POV-Ray
    /// `ComputeOneDiffuseLight`): the light's colour attenuated by its cone or cylinder
    /// and its fading, nothing from behind the surface (or the backside diffuse only),
    /// then shadowed, and lit from the light's direction or, with
    /// `area_illumination`, from each of its grid lights.
    #[allow(clippy::too_many_arguments)]
    fn one_light(
        &self,
        light: &LightSource,
        index: Option<usize>,
        at: &SurfacePoint<'_, 's>,
        eye: DVec3,
        c: Vec3,
        finish: &Finish,
        att: f32,
        interiors: &Interiors<'s>,
    ) -> Vec3 {
        let (p, n) = (at.p, at.n);
        let (l, dist) = light_ray(light, p, DVec3::ZERO);
        let full = light.area.is_some_and(|a| a.full);
        // `ComputeOneLightRay`: a full area light is attenuated grid light by grid light.
        let mut lc = if full {
            light.colour
        } else {
            scale(light.colour, light.attenuation(p, l, dist))
        };
        if is_black(lc) {
            return Vec3::ZERO;
        }
        // Lights behind the surface (as seen from the ray's side) contribute nothing,
        // unless the object is `double_illuminate`, or only the backside diffuse
        // amount and no highlights.
        let mut backside = false;
        if !at.double_illuminate && !full && n.dot(l) < EPSILON {
            if finish.diffuse_back == 0.0 {
                return Vec3::ZERO;
            }
            backside = true;
        }
        if !light.shadowless || light.projected_through.is_some() {
            let cached = index.and_then(|i| at.shadows.get(i));
            lc = match cached.and_then(|c| c.get()) {
                Some(c) => c,
                None => {
                    super::stats::count_shadow();
                    let c = self.light_shadow(light, p, l, dist, lc, interiors);
                    if let Some(cell) = cached {
                        cell.set(Some(c));
                    }
                    c
                }
            };
        }
        if lc.abs().max_element() <= EPSILON as f32 {
            return Vec3::ZERO;
        }
        if let Some(area) = light.area.filter(|a| a.full) {
            return self.full_area_light(light, &area, at, eye, c, finish, att, l, lc);
        }
        self.light_terms(light, at, eye, c, finish, att, l, lc, backside, l)
    }

    /// The diffuse, phong and specular terms of light of colour `lc` arriving along
    /// unit `l`, summed on their own (POV-Ray gathers them in a fresh colour before
    /// `colour += tmpCol`); `irid_l` is the direction the iridescence is computed for.
    /// Each term scales an f32 colour by an f64 intensity, rounding once:
    /// `float(double(C) · i)`.
    #[allow(clippy::too_many_arguments)]
    fn light_terms(
        &self,
        light: &LightSource,
        at: &SurfacePoint<'_, 's>,
        eye: DVec3,
        c: Vec3,
        finish: &Finish,
        att: f32,
        l: DVec3,
        lc: Vec3,
        backside: bool,
        irid_l: DVec3,
    ) -> Vec3 {
        let n = at.n;
        let cos_nl = n.dot(l);
        let mut from_light = Vec3::ZERO;
        let diffuse = if backside {
            finish.diffuse_back
        } else {
            finish.diffuse
        };
        if diffuse > 0.0 {
            let mut i = diffuse_intensity(cos_nl, finish.brilliance, diffuse, att as f64);
            // `intensity -= POV_rand(crandRandomNumberGenerator) · Crand`
            // (`Trace::ComputeDiffuseColour`): one number per light and layer.
            if finish.crand > 0.0 {
                i -= super::random::next_crand() * f64::from(finish.crand);
            }
            // `intensity · C · Lc` = `(intensity · C) · Lc`.
            from_light += scale(c, i) * lc;
        }
        if !light.shadowless && !backside {
            if finish.phong > 0.0 {
                let i = phong_intensity(eye, n, l, finish.phong, finish.phong_size);
                if i > 0.0 {
                    from_light += scale(highlight_colour(lc, c, finish.metallic, cos_nl), i);
                }
            }
            if finish.specular > 0.0 {
                let i = specular_intensity(eye, n, l, finish.specular, finish.specular_exponent);
                if i > 0.0 {
                    from_light += scale(highlight_colour(lc, c, finish.metallic, cos_nl), i);
                }
            }
        }
        if finish.irid > 0.0 {
            from_light *= irid_factor(finish, &self.scene.settings, irid_l, eye, n, at.p);
        }
        from_light
    }

    /// An area light with `area_illumination`: each grid light (jittered, bent into a
    /// disc, turned to face the point as the light asks) lights the point from its own
    /// direction with its share of the shadowed colour `lc`, attenuated on its own
    /// (POV-Ray `ComputeFullAreaDiffuseLight`).
    #[allow(clippy::too_many_arguments)]
    fn full_area_light(
        &self,
        light: &LightSource,
        area: &AreaLight,
        at: &SurfacePoint<'_, 's>,
        eye: DVec3,
        c: Vec3,
        finish: &Finish,
        att: f32,
        l: DVec3,
        lc: Vec3,
    ) -> Vec3 {
        let p = at.p;
        // POV-Ray turns the grid round `(0, 0, 0.1)` here, not `(0, 0, 1)`.
        let (axis1, axis2) = area_axes(area, l, DVec3::new(0.0, 0.0, 0.1));
        let share = lc / (area.size1 * area.size2) as f32;
        let mut s = Vec3::ZERO;
        for v in 0..area.size2 {
            for u in 0..area.size1 {
                let offset = grid_offset(area, jittered(area, u, v), axis1, axis2);
                let (ls, d) = light_ray(light, p, offset);
                let lc = scale(share, light.attenuation(p, ls, d));
                let mut backside = false;
                if !at.double_illuminate && at.n.dot(ls) < EPSILON {
                    if finish.diffuse_back == 0.0 {
                        continue;
                    }
                    backside = true;
                }
                s += self.light_terms(light, at, eye, c, finish, att, ls, lc, backside, l);
            }
        }
        s
    }

    /// The light of colour `lc` that reaches `p` from `light` (POV-Ray `TraceShadowRay`):
    /// through one shadow ray, or for an area light the average over its grid.
    fn light_shadow(
        &self,
        light: &LightSource,
        p: DVec3,
        l: DVec3,
        dist: f64,
        lc: Vec3,
        interiors: &Interiors<'s>,
    ) -> Vec3 {
        match &light.area {
            Some(area) => {
                let (axis1, axis2) = area_axes(area, l, DVec3::Z);
                // Up to 64 grid lights on the stack.
                scratch_slice!(grid, area.size1 * area.size2, None::<Vec3>, 64);
                let corners = (0, 0, area.size1 - 1, area.size2 - 1);
                let axes = (axis1, axis2);
                // The stretch of each grid light's shadow ray after its last blocker is
                // not fogged on its own: POV-Ray fogs the average once, along the ray
                // the grid walk left behind (`TraceShadowRay`).
                let mut last = LastShadowRay { l, depth: dist };
                let mut beams = [Beam::default(), Beam::default()];
                let beam = self
                    .grid_beam(light, area, p, axes, &mut beams)
                    .then_some(&beams);
                let fog = fogs_shadows(light);
                let clear = beam.is_some_and(|[a, b]| a.is_empty() && b.is_empty())
                    && !fog
                    && light.projected_through.is_none();
                // The grid's rays read and leave the light's last blocker in turn, as
                // each would through `LAST_BLOCKER`: it is taken once for the walk and
                // put back after it.
                let mut rays = GridRays {
                    beam,
                    hint: with_last_blocker(light, |hint| *hint),
                    clear,
                };
                let c = self.area_shadow(
                    light, area, p, lc, corners, 0, axes, grid, interiors, &mut last, &mut rays,
                );
                with_last_blocker(light, |hint| *hint = rays.hint);
                if fog && last.depth > SHADOW_TOLERANCE {
                    self.shadow_fog(c, p, last.l, last.depth, interiors)
                } else {
                    c
                }
            }
            None => {
                let fog = fogs_shadows(light);
                self.point_shadow(light, p, l, dist, lc, interiors, fog, None, None)
            }
        }
    }

    /// The objects the shadow rays from `p` to the grid lights of `area` (with axes
    /// `axes`) may meet, in `beams`, the opaque blockers then the filtering ones: those
    /// whose boxes reach into the pyramid over the light's rectangle, widened by the
    /// jitter's half cell. False when the rays walk the tree instead: a cylinder or
    /// parallel light (whose rays do not run to the grid lights), a rectangle seen at a
    /// wide angle, or too many objects.
    fn grid_beam(
        &self,
        light: &LightSource,
        area: &AreaLight,
        p: DVec3,
        (axis1, axis2): (DVec3, DVec3),
        beams: &mut [Beam; 2],
    ) -> bool {
        if light.kind == LightKind::Cylinder
            || light.parallel
            || area.circular && (area.size1 < 2 || area.size2 < 2)
        {
            return false;
        }
        // How far from the centre the grid lights reach along each axis, in axis
        // lengths (`grid_offset`; a circular light stays inside the same square).
        let reach = |n: usize| {
            if n < 2 {
                0.01
            } else if area.jitter {
                0.5 + 0.5 / (n - 1) as f64 + 0.01
            } else {
                0.51
            }
        };
        let (e1, e2) = (axis1 * reach(area.size1), axis2 * reach(area.size2));
        let to_centre = light.location - p;
        let axis = to_centre.normalize();
        if !axis.is_finite() {
            return false;
        }
        let corners = [e1 + e2, e1 - e2, -e1 - e2, e2 - e1].map(|e| light.location + e);
        let (mut cos, mut length) = (1.0f64, 0.0f64);
        for c in corners {
            let w = c - p;
            let len = w.length();
            cos = cos.min(w.dot(axis) / len);
            length = length.max(len);
        }
        // A rectangle seen at a wide angle: the pyramid holds most of the scene.
        if cos.is_nan() || cos <= 0.2 {
            return false;
        }
        let frustum = Frustum::new(p, corners, axis, length, cos - 1e-9);
        let opaque = |i: usize| self.opaque_blocker[i];
        let transparent = |i: usize| self.transparent_blocker[i];
        let [a, b] = beams;
        self.aggregate
            .beams(&self.scene.objects, &frustum, opaque, transparent, [a, b])
    }

    /// The light through the grid region `(u1, v1)`–`(u2, v2)` of an area light (POV-Ray
    /// `TraceAreaLightSubsetShadowRay`): its four corners are shadow-tested (each grid
    /// light once, kept in `grid`), and the region is split in four while the level is
    /// below `adaptive` or two neighbouring corners differ by more than 0.1; the
    /// average of the four.
    #[allow(clippy::too_many_arguments)]
    fn area_shadow(
        &self,
        light: &LightSource,
        area: &AreaLight,
        p: DVec3,
        lc: Vec3,
        (u1, v1, u2, v2): (usize, usize, usize, usize),
        level: i32,
        (axis1, axis2): (DVec3, DVec3),
        grid: &mut [Option<Vec3>],
        interiors: &Interiors<'s>,
        last: &mut LastShadowRay,
        rays: &mut GridRays<'_>,
    ) -> Vec3 {
        let mut sample = [Vec3::ZERO; 4];
        for (i, (u, v)) in [(u1, v1), (u2, v1), (u1, v2), (u2, v2)]
            .into_iter()
            .enumerate()
        {
            let cell = u * area.size2 + v;
            sample[i] = match grid[cell] {
                Some(c) => c,
                None => {
                    // The jitter's numbers are drawn whether the ray is traced or not.
                    let at = jittered(area, u, v);
                    if rays.clear {
                        // What `point_shadow` gives a ray that meets nothing, unfogged.
                        grid[cell] = Some(lc);
                        sample[i] = lc;
                        continue;
                    }
                    let offset = grid_offset(area, at, axis1, axis2);
                    let (ls, d) = light_ray(light, p, offset);
                    let fog = fogs_shadows(light);
                    last.depth = d;
                    let c = self.point_shadow(
                        light,
                        p,
                        ls,
                        d,
                        lc,
                        interiors,
                        fog,
                        Some(&mut last.depth),
                        Some(&mut *rays),
                    );
                    grid[cell] = Some(c);
                    c
                }
            };
        }
        if u2 - u1 > 1 || v2 - v1 > 1 {
            let far = |a: Vec3, b: Vec3| {
                (a - b)
                    .abs()
                    .to_array()
                    .iter()
                    .map(|&x| x as f64)
                    .sum::<f64>()
                    > 0.1
            };
            if level < area.adaptive
                || far(sample[0], sample[1])
                || far(sample[1], sample[3])
                || far(sample[3], sample[2])
                || far(sample[2], sample[0])
            {
                let (um, vm) = ((u1 + u2) as f64 / 2.0, (v1 + v2) as f64 / 2.0);
                let (ul, uh) = (um.floor() as usize, um.ceil() as usize);
                let (vl, vh) = (vm.floor() as usize, vm.ceil() as usize);
                let regions = [
                    (u1, v1, ul, vl),
                    (uh, v1, u2, vl),
                    (u1, vh, ul, v2),
                    (uh, vh, u2, v2),
                ];
                for (i, r) in regions.into_iter().enumerate() {
                    // POV-Ray resets the light ray before each quarter, passing the
                    // light's centre as the offset from it: the ray aims at twice the
                    // centre (`ComputeOneWhiteLightRay`). Only the fog of the walk's
                    // average reads it.
                    if fogs_shadows(light) {
                        (last.l, last.depth) = light_ray(light, p, light.location);
                    }
                    sample[i] = self.area_shadow(
                        light,
                        area,
                        p,
                        lc,
                        r,
                        level + 1,
                        (axis1, axis2),
                        grid,
                        interiors,
                        last,
                        rays,
                    );
                }
            }
        }
        (sample[0] + sample[1] + sample[2] + sample[3]) * 0.25
    }

    /// The light of colour `lc` reaching `p` along one shadow ray to a light at distance
    /// `dist` along unit `l` (POV-Ray `TracePointLightShadowRay`): with
    /// `projected_through`, none unless the ray meets that object before the light, and
    /// only what lies before the object can shadow; a shadowless light is not
    /// shadowed further.
    #[allow(clippy::too_many_arguments)]
    fn point_shadow(
        &self,
        light: &LightSource,
        p: DVec3,
        l: DVec3,
        dist: f64,
        lc: Vec3,
        interiors: &Interiors<'s>,
        fog: bool,
        remaining: Option<&mut f64>,
        rays: Option<&mut GridRays<'_>>,
    ) -> Vec3 {
        let mut cut = SHADOW_TOLERANCE;
        if let Some(through) = &light.projected_through {
            let ray = Ray::new(p, l);
            match through.nearest(&ray, MIN_ISECT_DEPTH, f64::INFINITY) {
                Some(hit) if hit.t < dist => {
                    // `SMALL_TOLERANCE` (0.001) past the object.
                    cut = cut.max(dist - hit.t + 1e-3);
                }
                _ => return Vec3::ZERO,
            }
            if light.shadowless {
                return lc;
            }
        }
        self.shadow_filter(light, p, l, dist, cut, lc, interiors, fog, remaining, rays)
    }

    /// Reflectivity at cosine of incidence `cos_i` (POV-Ray `ComputeReflectivity`):
    /// the blend from minimum to maximum by `(1 − cos)^falloff`, or by the Fresnel
    /// formula for the relative index of refraction; scales `weight` for the reflected ray.
    fn reflectivity(
        &self,
        finish: &Finish,
        cos_i: f64,
        ctx: RayCtx<'_, 's>,
        interior: &Interior,
        weight: &mut f64,
    ) -> Vec3 {
        let (max, min) = (finish.reflection_max, finish.reflection_min);
        let blend = |f: f64| scale(max, f) + scale(min, 1.0 - f);
        if !finish.reflection_fresnel {
            *weight *= max.max_element().max(min.max_element()) as f64;
            let falloff = finish.reflection_falloff as f64;
            let frac = if (falloff - 1.0).abs() > EPSILON {
                (1.0 - cos_i).powf(falloff)
            } else {
                1.0 - cos_i
            };
            return if frac.abs() < EPSILON {
                min
            } else if (frac - 1.0).abs() < EPSILON {
                max
            } else {
                blend(frac)
            };
        }
        let ior = relative_ior(ctx.interiors, interior);
        let sqx = ior * ior + cos_i * cos_i - 1.0;
        let r = if sqx > 0.0 {
            let g = sqx.sqrt();
            let sq = |x: f64| x * x;
            let mut f = 0.5 * (sq(g - cos_i) / sq(g + cos_i));
            f *= 1.0 + sq(cos_i * (g + cos_i) - 1.0) / sq(cos_i * (g - cos_i) + 1.0);
            blend(f.clamp(0.0, 1.0))
        } else {
            max
        };
        *weight *= r.max_element() as f64;
        r
    }

    /// Colour seen in the mirror direction (POV-Ray `ComputeReflection`): the eye ray
    /// mirrored about the shading normal `n`, mended with the raw normal when bump
    /// mapping would send it into the surface; tinted by the finish's `irid`.
    #[allow(clippy::too_many_arguments)]
    fn reflection(
        &self,
        ctx: RayCtx<'_, 's>,
        p: DVec3,
        n: DVec3,
        raw: DVec3,
        finish: &Finish,
        weight: f64,
        level: u32,
    ) -> Vec3 {
        let d = ctx.ray.direction;
        let mut r = d + (-2.0 * d.dot(n)) * n;
        let k = r.dot(raw);
        if k < 0.0 {
            if r.dot(n) < 0.0 {
                // Reflected inside the rear virtual surface: mirror about the raw normal.
                r = d + (-2.0 * d.dot(raw)) * raw;
            } else {
                // Mirror the reflected ray once more about the raw normal.
                r += (-2.0 * k) * raw;
            }
        }
        let ray = Ray::new(p, r.normalize());
        super::stats::count_reflected();
        let next = RayCtx {
            ray: &ray,
            kind: ctx.kind.reflected(),
            interiors: ctx.interiors,
            limit: f64::INFINITY,
        };
        let seen = self.trace(next, weight, level, false);
        if finish.irid > 0.0 {
            seen * irid_factor(finish, &self.scene.settings, ray.direction, d, n, p)
        } else {
            seen
        }
    }

    /// Colour seen through the surface (POV-Ray `ComputeRefraction`): the ray enters
    /// or leaves the object's interior; with equal indices of refraction (and
    /// dispersions) on both sides it goes straight on without taking a trace level,
    /// otherwise it is bent, or split into `dispersion_samples` bands each bent by its
    /// own index and tinted by its hue. Returns the colour and whether total internal
    /// reflection happened (never reported for a split ray, as in POV-Ray).
    fn refraction(
        &self,
        ctx: RayCtx<'_, 's>,
        at: &SurfacePoint<'_, 's>,
        finish: &Finish,
        weight: f64,
        level: u32,
    ) -> (Vec3, bool) {
        let interior = at.interior;
        let mut inside: Interiors<'s> = ctx.interiors.clone();
        let mut bands = interior.dispersion_samples;
        // Nested objects count as outside the ones containing them; in an overlap the
        // object entered last counts.
        let (ior, dispersion) = match inside.last() {
            None => {
                inside.push(interior);
                (1.0 / interior.ior as f64, 1.0 / interior.dispersion as f64)
            }
            Some(back) if back.id == interior.id => {
                remove_interior(&mut inside, interior);
                match inside.last() {
                    None => (interior.ior as f64, interior.dispersion as f64),
                    Some(outer) => {
                        bands = bands.max(outer.dispersion_samples);
                        (
                            (interior.ior / outer.ior) as f64,
                            (interior.dispersion / outer.dispersion) as f64,
                        )
                    }
                }
            }
            Some(back) => {
                let back = *back;
                if remove_interior(&mut inside, interior) {
                    (1.0, 1.0)
                } else {
                    inside.push(interior);
                    (
                        (back.ior / interior.ior) as f64,
                        (back.dispersion / interior.dispersion) as f64,
                    )
                }
            }
        };
        let d = ctx.ray.direction;
        let kind = ctx.kind.refracted();
        let no_dispersion = (dispersion - 1.0).abs() < EPSILON;
        if (ior - 1.0).abs() < EPSILON && no_dispersion {
            super::stats::count_transmitted();
            let ray = Ray::new(at.p, d);
            let next = RayCtx {
                ray: &ray,
                kind,
                interiors: &inside,
                limit: f64::INFINITY,
            };
            return (self.trace(next, weight, level, true), false);
        }
        let normal = at.n;
        let mut cos = d.dot(normal);
        let local = if cos <= 0.0 {
            cos = -cos;
            normal
        } else {
            -normal
        };
        let bend = |ior: f64, kind: RayKind| {
            let bent = (ior, cos, local);
            self.refracted_ray(ctx, at, &inside, kind, bent, finish, weight, level)
        };
        if no_dispersion {
            return bend(ior, kind);
        }
        if let Some(band) = kind.band {
            return bend(band.ior(ior, dispersion), kind);
        }
        let mut sum = Vec3::ZERO;
        for i in 0..bands {
            let band = SpectralBand::nth(i, bands);
            let kind = RayKind {
                band: Some(band),
                ..kind
            };
            let (c, _) = bend(band.ior(ior, dispersion), kind);
            sum += c * band.hue();
        }
        let n = bands as f64;
        let avg = |c: f32| (c as f64 / n) as f32;
        // The bands' mean is a colour without transmit (POV-Ray builds it from RGB).
        set_transmit(0.0);
        (Vec3::new(avg(sum.x), avg(sum.y), avg(sum.z)), false)
    }

    /// The ray bent by Heckbert's method for relative index `ior`, with `cos` the cosine
    /// of incidence and `local` the normal on the incoming side, or reflected when
    /// the angle is past the critical one (POV-Ray `TraceRefractionRay`).
    #[allow(clippy::too_many_arguments)]
    fn refracted_ray(
        &self,
        ctx: RayCtx<'_, 's>,
        at: &SurfacePoint<'_, 's>,
        inside: &Interiors<'s>,
        kind: RayKind,
        (ior, cos, local): (f64, f64, DVec3),
        finish: &Finish,
        weight: f64,
        level: u32,
    ) -> (Vec3, bool) {
        let t: f64 = 1.0 + ior * ior * (cos * cos - 1.0);
        if t < 0.0 {
            return (
                self.reflection(ctx, at.p, at.n, at.raw, finish, weight, level),
                true,
            );
        }
        let t = ior * cos - t.sqrt();
        let ray = Ray::new(at.p, ior * ctx.ray.direction + t * local);
        super::stats::count_transmitted();
        let next = RayCtx {
            ray: &ray,
            kind,
            interiors: inside,
            limit: f64::INFINITY,
        };
        (self.trace(next, weight, level, false), false)
    }

    /// Light colour reaching `p` from a light at distance `dist` along unit `l`: zero when
    /// an opaque object is in between, filtered by `C·f + t` for every transparent surface
    /// crossed. Opaque blockers count when `1e-4 ≤ t < dist − 1e-3`, transparent ones when
    /// `1e-3 < t < dist − 1e-3`. (Measured: with bump mapping a point whose geometric
    /// normal faces slightly away from the light is lit through its perturbed normal, and
    /// POV-Ray shadows it by its own sphere at t ≈ 7e-4, below the 1e-3 tolerance.)
    /// The shadow ray starts inside the eye ray's `interiors` and enters or leaves each
    /// blocker's: a blocker whose interior it is inside also fades the light by the
    /// distance travelled since the previous blocker, and an interior with
    /// `caustics` brightens it by `1 + |N·L|^caustics` (POV-Ray `ComputeShadowTexture`).
    /// The light `c` on a stretch of a shadow ray from `from` along `l` of length `depth`,
    /// dimmed by the fogs when the stretch runs through the atmosphere or hollow objects
    /// (`inside`); a shadow ray takes none of the fogs' colour (POV-Ray `ComputeFog` for
    /// a shadow test ray).
    fn shadow_fog(
        &self,
        c: Vec3,
        from: DVec3,
        l: DVec3,
        depth: f64,
        inside: &Interiors<'s>,
    ) -> Vec3 {
        let fogs = &self.scene.atmosphere.fogs;
        if fogs.is_empty() || !inside.iter().all(|i| i.hollow) || c.max_element() < EPSILON as f32 {
            return c;
        }
        let noise = self.scene.settings.noise_generator;
        apply_fogs(fogs, &Ray::new(from, l), depth, c, noise, true)
    }

    /// Whether an opaque object blocks the shadow ray `ray` towards `light`, `dist` away,
    /// between `t_min` and `t_max`, without a beam ([`Aggregate::any_hinted`], or
    /// [`Aggregate::any_toward`] for a light whose rays all end at its location: an area
    /// light's rays, even where a point light sits at its centre, do not).
    fn opaque_between(
        &self,
        light: &LightSource,
        dist: f64,
        ray: &Ray,
        t_min: f64,
        t_max: f64,
        hint: &mut Option<usize>,
    ) -> bool {
        let objects = &self.scene.objects;
        let opaque = |i: usize| self.opaque_blocker[i];
        if ends_at_location(light) {
            self.aggregate.any_toward(
                objects,
                light.location,
                dist,
                ray,
                t_min,
                t_max,
                opaque,
                hint,
            )
        } else {
            self.aggregate
                .any_hinted(objects, ray, t_min, t_max, opaque, hint)
        }
    }

    #[allow(clippy::too_many_arguments)]
    fn shadow_filter(
        &self,
        light: &LightSource,
        p: DVec3,
        l: DVec3,
        dist: f64,
        cut: f64,
        mut lc: Vec3,
        interiors: &Interiors<'s>,
        fog: bool,
        remaining_out: Option<&mut f64>,
        rays: Option<&mut GridRays<'_>>,
    ) -> Vec3 {
        let objects = &self.scene.objects;
        let ray = Ray::new(p, l);
        let t_min = MIN_ISECT_DEPTH;
        let opaque = |i: usize| self.opaque_blocker[i];
        let t_max = dist - cut;
        let any = |beam: Option<&[Beam; 2]>, hint: &mut Option<usize>| match beam {
            Some([beam, _]) => self
                .aggregate
                .any_in_beam(objects, beam, &ray, t_min, t_max, opaque, hint),
            None => self.opaque_between(light, dist, &ray, t_min, t_max, hint),
        };
        let (blocked, beam) = match rays {
            Some(rays) => (any(rays.beam, &mut rays.hint), rays.beam),
            None => (with_last_blocker(light, |hint| any(None, hint)), None),
        };
        if blocked {
            return Vec3::ZERO;
        }
        // With `media_interaction` and `media_attenuation`, the fogs act on each stretch
        // of the shadow ray through the atmosphere or hollow objects, from the point
        // towards the light (POV-Ray `ComputeShadowMedia`, and `TraceShadowRay` for the
        // stretch left before the light).
        let fogged = |c: Vec3, from: DVec3, depth: f64, inside: &Interiors<'s>| {
            if fog {
                self.shadow_fog(c, from, l, depth, inside)
            } else {
                c
            }
        };
        // The stretch after the last blocker: fogged here, or left to the caller (an
        // area light's grid) with its length.
        let mut remaining_out = remaining_out;
        let mut last_stretch = |c: Vec3, from: DVec3, depth: f64, inside: &Interiors<'s>| {
            if let Some(r) = remaining_out.as_deref_mut() {
                *r = depth;
                c
            } else if depth > SHADOW_TOLERANCE {
                fogged(c, from, depth, inside)
            } else {
                c
            }
        };
        // No filtering object in the scene, or none in the beam of an area light's rays:
        // the search below would find nothing.
        if !self.any_transparent || beam.is_some_and(|[_, filtering]| filtering.is_empty()) {
            return last_stretch(lc, p, dist, interiors);
        }
        let transparent = |i: usize| self.transparent_blocker[i];
        // The interiors the ray is in, copied only once it passes a blocker.
        let mut inside = std::borrow::Cow::Borrowed(interiors);
        let mut origin = p;
        let mut remaining = dist;
        loop {
            let seg = Ray::new(origin, l);
            let t_min = SHADOW_TOLERANCE.max(MIN_ISECT_DEPTH);
            let found = match beam {
                Some([_, beam]) => self.aggregate.closest_in_beam(
                    objects,
                    beam,
                    &seg,
                    t_min,
                    remaining - cut,
                    transparent,
                ),
                None => self
                    .aggregate
                    .closest(objects, &seg, t_min, remaining - cut, transparent),
            };
            let Some(Hit { leaf, t, sub, .. }) = found else {
                return last_stretch(lc, origin, remaining, &inside);
            };
            let hit = seg.at(t);
            // The normal turned to face the shadow ray; hit from inside, the interior
            // texture filters (POV-Ray `ComputeShadowColour`).
            let mut n = leaf.normal(hit, sub);
            if leaf.flags.inverted {
                n = -n;
            }
            let from_inside = n.dot(l) > 0.0;
            if from_inside {
                n = -n;
            }
            let shadow = ShadowPoint {
                leaf,
                sub,
                p: hit,
                raw: n,
                l,
            };
            // A blob blending its components' textures filters by the weighted sum of
            // their filter colours.
            let mut f = if let Some(textures) = leaf.blended_textures(hit) {
                let mut f = Vec3::ZERO;
                for (w, tex, q) in textures {
                    if (w as f64) < self.scene.settings.adc_bailout {
                        continue;
                    }
                    f += shadow.filter(tex, q, [None; MAX_FRAMES]) * w;
                }
                f
            } else {
                let tex = match (&leaf.interior_texture, from_inside) {
                    (Some(t), true) => t,
                    _ => leaf.texture_for(sub),
                };
                let q = leaf.pattern_point(tex, sub, hit);
                shadow.filter(tex, q, [None; MAX_FRAMES])
            };
            let interior = &leaf.interior;
            if interior.fade_power > 0.0 && inside.iter().any(|i| i.id == interior.id) {
                f *= interior.fade(t);
            }
            lc *= f;
            lc = fogged(lc, origin, t, &inside);
            // The shadow ray enters the blocker's interior, or leaves it if it was inside
            // (POV-Ray `ComputeShadowMedia`).
            let inside_mut = inside.to_mut();
            if !remove_interior(inside_mut, &leaf.interior) {
                inside_mut.push(&leaf.interior);
            }
            if lc.max_element() <= 0.0 {
                return Vec3::ZERO;
            }
            origin = hit;
            remaining -= t;
        }
    }
}

/// Where a shadow ray crosses a transparent object: the object, its part, the point, the
/// raw normal facing the shadow ray and the ray's direction.
struct ShadowPoint<'s> {
    leaf: &'s Object,
    sub: u32,
    p: DVec3,
    raw: DVec3,
    l: DVec3,
}

impl<'s> ShadowPoint<'s> {
    /// What the patterns of a shadow test see of the surface (POV-Ray
    /// `ComputeShadowColour`: the raw normal facing the shadow ray, and that ray).
    fn surface(&self) -> Surface {
        Surface {
            point: self.p,
            normal: self.raw,
            direction: self.l,
        }
    }

    /// How `texture` filters the light at pattern point `q` (POV-Ray
    /// `ComputeShadowTexture`): the product of its layers' filter colours, each layer with
    /// fake caustics brightening it by its own normal; a texture pattern blends the
    /// filters of the entries it picks, as it blends their colours.
    fn filter(&self, texture: &'s Texture, q: DVec3, frames: Frames<'s>) -> Vec3 {
        if let Some(tp) = texture.pattern.as_deref() {
            let t = tp.point(q);
            let frames = push_frame(frames, tp);
            let surface = self.surface();
            return mix_entries(tp, t, Some(&surface), |tex| {
                self.filter(tex, t, frames).extend(0.0)
            })
            .truncate();
        }
        let caustics = self.leaf.interior.caustics;
        let mut f = Vec3::ONE;
        for (k, layer) in texture.layers().enumerate() {
            let q = if k == 0 || frames[0].is_some() {
                q
            } else {
                self.leaf.pattern_point(layer, self.sub, self.p)
            };
            f *= layer
                .pigment
                .colour_on(q, Some(&self.surface()))
                .filter_colour();
            if caustics != 0.0 {
                let n = layer_normal(&frames, layer, self.raw, q, None);
                f = scale(f, 1.0 + n.dot(self.l).abs().powf(caustics as f64));
            }
        }
        f
    }
}

/// Whether every channel is within `EPSILON` of zero (POV-Ray's test for a light that
/// does not reach a point).
fn is_black(c: Vec3) -> bool {
    c.abs().max_element() < EPSILON as f32
}

/// The unit direction from `p` to `light` moved by `offset` (a grid light of an area
/// light), and the distance to it along that direction (POV-Ray
/// `ComputeOneWhiteLightRay`): a cylinder light measures the distance along its axis,
/// and a parallel light sends its rays along `location − point_at`.
fn light_ray(light: &LightSource, p: DVec3, offset: DVec3) -> (DVec3, f64) {
    let centre = light.location + offset;
    let (mut l, mut dist) = if light.kind == LightKind::Cylinder {
        let d = centre - light.point_at;
        let len = d.length();
        let depth = (centre - p).dot(d) / len;
        (d * (1.0 / len), depth)
    } else {
        let d = centre - p;
        let len = d.length();
        // `VInverseScaleEq`: multiplied by the reciprocal, not divided.
        (d * (1.0 / len), len)
    };
    if light.parallel {
        if light.area.is_some() {
            let v = centre - light.point_at;
            let v = v / v.length();
            dist *= v.dot(l);
            l = v;
        } else {
            dist *= -light.direction.dot(l);
            l = -light.direction;
        }
    }
    (l, dist)
}

/// The light ray an area light's grid walk leaves behind (POV-Ray's `lightsourceray`
/// and `lightsourcedepth` after `TraceAreaLightShadowRay`): its direction and the depth
/// its last stretch had left to the light.
struct LastShadowRay {
    l: DVec3,
    depth: f64,
}

/// An area light's axes, turned with `orient` to face along the unit light direction
/// `l` round the helper axis `up` (used unless `l` is nearly vertical in z), both as
/// long as the first (POV-Ray `TraceAreaLightShadowRay`).
fn area_axes(area: &AreaLight, l: DVec3, up: DVec3) -> (DVec3, DVec3) {
    if !area.orient {
        return (area.axis1, area.axis2);
    }
    let len = area.axis1.length();
    let up = if (l.z.abs() - 1.0).abs() < 0.01 {
        DVec3::Y
    } else {
        up
    };
    let normalized = |v: DVec3| v / v.length();
    let a1 = normalized(l.cross(up));
    let a2 = normalized(l.cross(a1));
    (a1 * len, a2 * len)
}

/// The grid coordinates of grid light `(u, v)`, moved at random within its cell by
/// POV-Ray's sequence with `jitter` (the u offset drawn first).
fn jittered(area: &AreaLight, u: usize, v: usize) -> (f64, f64) {
    let (mut ju, mut jv) = (u as f64, v as f64);
    if area.jitter {
        ju += super::random::next() - 0.5;
        jv += super::random::next() - 0.5;
    }
    (ju, jv)
}

/// Where the grid light at grid coordinates `(ju, jv)` of an area light is from its
/// centre: spread evenly along the axes, or bent into a disc with `circular` (POV-Ray
/// `TraceAreaLightSubsetShadowRay`).
fn grid_offset(area: &AreaLight, (ju, jv): (f64, f64), axis1: DVec3, axis2: DVec3) -> DVec3 {
    if area.circular {
        let ju = ju / (area.size1 - 1) as f64 - 0.5 + 0.001;
        let jv = jv / (area.size2 - 1) as f64 - 0.5 + 0.001;
        let k = ju.abs().max(jv.abs()) / (ju * ju + jv * jv).sqrt();
        return axis1 * (ju * k) + axis2 * (jv * k);
    }
    let along = |j: f64, n: usize, axis: DVec3| {
        if n > 1 {
            axis * (j / (n - 1) as f64 - 0.5)
        } else {
            DVec3::ZERO
        }
    };
    along(ju, area.size1, axis1) + along(jv, area.size2, axis2)
}

/// The interiors of the objects containing `p`, taken in `order` (POV-Ray
/// `InitRayContainerStateTree`: every object has an interior, as `Post_Process` gives one).
fn containing_interiors<'s>(objects: &'s [Object], order: &[usize], p: DVec3) -> Interiors<'s> {
    order
        .iter()
        .map(|&i| &objects[i])
        .filter(|o| o.inside(p))
        .map(|o| &o.interior)
        .collect()
}

/// Removes the first occurrence of `interior` from the list (POV-Ray
/// `Ray::RemoveInterior`); whether it was there.
fn remove_interior(list: &mut Interiors<'_>, interior: &Interior) -> bool {
    match list.iter().position(|i| i.id == interior.id) {
        Some(k) => {
            list.remove(k);
            true
        }
        None => false,
    }
}

/// The index of refraction of `interior` relative to where the ray is, as the Fresnel
/// reflectivity takes it (POV-Ray `ComputeRelativeIOR`): entering from the atmosphere,
/// leaving into it or into the innermost interior, or entering from that one.
fn relative_ior(interiors: &Interiors<'_>, interior: &Interior) -> f64 {
    match interiors.last() {
        None => interior.ior as f64,
        Some(back) => {
            if interiors.iter().any(|i| i.id == interior.id) {
                if interiors.len() == 1 {
                    1.0 / interior.ior as f64
                } else {
                    (back.ior / interior.ior) as f64
                }
            } else {
                (interior.ior / back.ior) as f64
            }
        }
    }
}
