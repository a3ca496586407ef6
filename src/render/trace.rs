//! Tracing one ray: nearest hit through the BVH, POV-Ray's lighting at the hit (ambient,
//! diffuse, phong, specular, hard shadows, fade), reflection, and refraction through the
//! objects' interiors, with POV-Ray's trace-level and `adc_bailout` rules, and the sky,
//! rainbows and fogs along each ray (`Trace::TraceRay`, `ComputeLightedTexture`,
//! `ComputeReflection`, `ComputeRefraction`, `ComputeSky`, `ComputeRainbow`,
//! `ComputeFog` in trace.cpp).

use glam::{DVec3, Vec3};
use smallvec::SmallVec;

use super::gouraud::GouraudTable;
use super::shading::{
    diffuse_intensity, highlight_colour, irid_factor, metallic_tint, opacity, phong_intensity,
    specular_intensity,
};
use super::spectral::SpectralBand;
use crate::accel::{Aggregate, Hit};
use crate::scene::atmosphere::{
    NO_HIT_DEPTH, RANDOM_TABLE_LEN, apply_fogs, apply_rainbows, random_table,
};
use crate::scene::colour::{greyscale, scale};
use crate::scene::geometry::{EPSILON, MIN_ISECT_DEPTH, Ray, SHADOW_TOLERANCE};
use crate::scene::interior::Interior;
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
struct SurfacePoint<'s> {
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
fn layer_normal(frames: &Frames<'_>, layer: &Texture, raw: DVec3, q: DVec3) -> DVec3 {
    if layer.normal.is_none() {
        return raw;
    }
    if frames[0].is_none() {
        return layer.shading_normal(raw, q);
    }
    let mut n = raw;
    for f in frames.iter().flatten() {
        n = f.warp_normal(n);
    }
    n = layer.shading_normal(n, q);
    for f in frames.iter().rev().flatten() {
        n = f.unwarp_normal(n);
    }
    n
}

/// `f·a + (1 − f)·b` channel by channel, each product rounded to single precision as
/// POV-Ray's colours are (`value1 * resultcolour + value2 * c2`).
fn blend_two(a: Vec3, b: Vec3, f: f64) -> Vec3 {
    let g = 1.0 - f;
    let mix = |x: f32, y: f32| (x as f64 * f) as f32 + (y as f64 * g) as f32;
    Vec3::new(mix(a.x, b.x), mix(a.y, b.y), mix(a.z, b.z))
}

impl SurfacePoint<'_> {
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
    /// `TracePixel::InitRayContainerState`).
    camera_interiors: Interiors<'s>,
}

/// Hard cap on nested rays (transmitted rays included) in one trace.
pub const MAX_RAY_DEPTH: u32 = 256;

thread_local! {
    /// Nesting depth of [`Tracer::trace`] on this thread.
    static RAY_DEPTH: std::cell::Cell<u32> = const { std::cell::Cell::new(0) };
    /// Where this thread is in POV-Ray's random sequence (a `Trace`'s
    /// `randomNumberGenerator`): the index of the number drawn last.
    static RANDOM_INDEX: std::cell::Cell<usize> = const { std::cell::Cell::new(0) };
}

/// Restarts this thread's random sequence, as a new POV-Ray `Trace` starts it.
pub fn restart_random_sequence() {
    RANDOM_INDEX.set(0);
}

/// The next number of this thread's random sequence
/// (`RandomDoubleSequence::Generator::operator()`: the index moves on, then is read).
fn next_random() -> f64 {
    let i = (RANDOM_INDEX.get() + 1) % RANDOM_TABLE_LEN;
    RANDOM_INDEX.set(i);
    random_table()[i]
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
        let eye = scene.camera.location;
        let camera_interiors = scene
            .objects
            .iter()
            .filter(|o| o.inside(eye))
            .map(|o| &o.interior)
            .collect();
        Tracer {
            scene,
            aggregate: Aggregate::build(&scene.objects),
            gouraud: None,
            opaque_blocker,
            transparent_blocker,
            any_transparent,
            camera_interiors,
        }
    }

    /// Switches meshes to Gouraud shading: each vertex is lit once, and hits interpolate
    /// the vertex colours (a povrs extension; POV-Ray has no Gouraud mode).
    pub fn with_gouraud(mut self) -> Self {
        self.gouraud = Some(GouraudTable::build(&self));
        self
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
        let origin = ray.ray.origin;
        let interiors: Interiors<'s> = self
            .scene
            .objects
            .iter()
            .filter(|o| o.inside(origin))
            .map(|o| &o.interior)
            .collect();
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
            return Vec3::ZERO;
        }
        let depth = RAY_DEPTH.get();
        if depth >= MAX_RAY_DEPTH {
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
            None => {
                let bg = self.scene.background.rgb;
                let c = match &atmosphere.sky_sphere {
                    Some(sky) => sky.colour(ctx.ray.direction, bg),
                    None => bg,
                };
                (c, NO_HIT_DEPTH)
            }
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
            apply_rainbows(&atmosphere.rainbows, d, depth, c, next_random)
        };
        if atmosphere.fogs.is_empty() {
            return c;
        }
        let noise = self.scene.settings.noise_generator;
        apply_fogs(&atmosphere.fogs, ctx.ray, depth, c, noise)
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
        // A blob whose components have textures blends them, each lit on its own and
        // weighted (POV-Ray `ComputeLightedTexture`: textures below `adc_bailout` are
        // skipped, the weighted colours summed in single precision).
        // Bump mapping perturbs the normal after it has been turned to face the ray.
        let surface = |texture: &Texture, q| SurfacePoint {
            p,
            q,
            n: texture.shading_normal(n, q),
            raw: n,
            depth: hit.t,
            interior: &object.interior,
            double_illuminate,
            hit: Some((object, hit.sub)),
            frames: [None; MAX_FRAMES],
        };
        if let Some(textures) = object.blended_textures(p) {
            let mut sum = Vec3::ZERO;
            for (w, texture, q) in textures {
                if (w as f64) < self.scene.settings.adc_bailout {
                    continue;
                }
                let at = surface(texture, q);
                sum += self.texture_colour(ctx, &at, texture, weight, level) * w;
            }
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
        at: &SurfacePoint<'s>,
        texture: &'s Texture,
        weight: f64,
        level: u32,
    ) -> Vec3 {
        let Some(tp) = texture.pattern.as_deref() else {
            return self.lit_texture(ctx, at, texture, weight, level);
        };
        let t = tp.point(at.q);
        let frames = push_frame(at.frames, tp);
        let entry = |tex: &'s Texture| {
            let entry_at = SurfacePoint {
                q: t,
                n: layer_normal(&frames, tex, at.raw, t),
                frames,
                ..*at
            };
            self.texture_colour(ctx, &entry_at, tex, weight, level)
        };
        match tp.blend(t) {
            TextureBlend::Map { cur, prev: None } => entry(cur),
            // The entry above is lit first, then the one below.
            TextureBlend::Map {
                cur,
                prev: Some((prev, f)),
            } => {
                let c = entry(cur);
                blend_two(c, entry(prev), f)
            }
            TextureBlend::Average(entries) => {
                let mut sum = Vec3::ZERO;
                let mut total = 0.0f32;
                for (w, tex) in entries {
                    sum += entry(tex) * *w;
                    total += *w;
                }
                sum / total
            }
        }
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
        at: &SurfacePoint<'s>,
        texture: &Texture,
        weight: f64,
        level: u32,
    ) -> Vec3 {
        let scene = self.scene;
        let adc = scene.settings.adc_bailout;
        let eye = ctx.ray.direction;
        // Per layer: the weight of its reflected ray, its normal, its reflectivity and
        // its reflection exponent (POV-Ray's `WNRX` list).
        let mut reflections: SmallVec<[(f64, DVec3, Vec3, f32); 2]> = SmallVec::new();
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
                (q, layer_normal(&at.frames, layer, at.raw, q))
            };
            let pigment = layer.pigment.colour_at(q);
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

            let layer_at = SurfacePoint { q, n, ..*at };
            s += self.local_light(&layer_at, eye, c, &pigment, finish, ctx.interiors) * fil;

            // What shows through: the filter colour `C·f + t`, dimmed by the reflectivity
            // with `conserve_energy`.
            fil *= pigment.filter_colour();
            if finish.conserve_energy {
                fil *= (Vec3::ONE - reflec).min(Vec3::ONE);
            }
            trans = greyscale(fil).abs().min(1.0) as f64;
        }

        let mut tir = false;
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
        }

        // The reflections; after total internal reflection those along the top layer's
        // normal were traced already. Every reflection is traced with the top layer's
        // finish, as POV-Ray does.
        for (reflect_weight, n, reflec, exponent) in reflections {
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
        s
    }

    /// Ambient, emission and every light's diffuse and highlights.
    fn local_light(
        &self,
        at: &SurfacePoint<'s>,
        eye: DVec3,
        c: Vec3,
        pigment: &crate::scene::colour::Colour,
        finish: &Finish,
        interiors: &Interiors<'s>,
    ) -> Vec3 {
        let scene = self.scene;
        let (p, n) = (at.p, at.n);
        let pre_37 = scene.settings.gamma.pre_37();
        let att = opacity(c, pigment.filter, pigment.transmit, pre_37);

        // Ambient and emission: C·ambient·ambient_light·att + C·emission·att.
        let mut s =
            c * finish.ambient * scene.settings.ambient_light * att + c * finish.emission * att;
        for light in &scene.lights {
            let to_light = light.location - p;
            let dist = to_light.length();
            // `VInverseScaleEq(L, dist)`: multiplied by the reciprocal, not divided.
            let l = to_light * (1.0 / dist);
            // Light colour times its distance attenuation, `float(double(Lc) · fade)`.
            let mut lc = scale(light.colour, light.fade(dist));
            if lc.max_element() < 1e-10 {
                continue;
            }
            let cos_nl = n.dot(l);
            // Lights behind the surface (as seen from the ray's side) contribute nothing,
            // unless the object is `double_illuminate`, or only the backside diffuse
            // amount and no highlights (POV-Ray `ComputeOneDiffuseLight`).
            let mut backside = false;
            if cos_nl < 1e-10 && !at.double_illuminate {
                if finish.diffuse_back == 0.0 {
                    continue;
                }
                backside = true;
            }
            if !light.shadowless {
                super::stats::count_shadow();
                lc = self.shadow_filter(p, l, dist, lc, interiors);
                if lc.max_element() <= 0.0 {
                    continue;
                }
            }
            // One light's diffuse, phong and specular terms are summed on their own and the
            // sum is then added to the surface colour (POV-Ray `ComputeOneDiffuseLight`
            // gathers them in a fresh colour before `colour += tmpCol`). Each term scales
            // an f32 colour by an f64 intensity, rounding once: `float(double(C) · i)`.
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
                    i -= crate::scene::random::next_crand() * f64::from(finish.crand);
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
                    let i =
                        specular_intensity(eye, n, l, finish.specular, finish.specular_exponent);
                    if i > 0.0 {
                        from_light += scale(highlight_colour(lc, c, finish.metallic, cos_nl), i);
                    }
                }
            }
            if finish.irid > 0.0 {
                from_light *= irid_factor(finish, &scene.settings, l, eye, n, p);
            }
            s += from_light;
        }

        s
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
        at: &SurfacePoint<'s>,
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
        (Vec3::new(avg(sum.x), avg(sum.y), avg(sum.z)), false)
    }

    /// The ray bent by Heckbert's method for relative index `ior`, with `cos` the cosine
    /// of incidence and `local` the normal on the incoming side, or reflected when
    /// the angle is past the critical one (POV-Ray `TraceRefractionRay`).
    #[allow(clippy::too_many_arguments)]
    fn refracted_ray(
        &self,
        ctx: RayCtx<'_, 's>,
        at: &SurfacePoint<'s>,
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
    fn shadow_filter(
        &self,
        p: DVec3,
        l: DVec3,
        dist: f64,
        mut lc: Vec3,
        interiors: &Interiors<'s>,
    ) -> Vec3 {
        let objects = &self.scene.objects;
        let ray = Ray::new(p, l);
        let t_min = MIN_ISECT_DEPTH;
        let opaque = |i: usize| self.opaque_blocker[i];
        if self
            .aggregate
            .any(objects, &ray, t_min, dist - SHADOW_TOLERANCE, opaque)
        {
            return Vec3::ZERO;
        }
        if !self.any_transparent {
            return lc;
        }
        let transparent = |i: usize| self.transparent_blocker[i];
        let mut inside = interiors.clone();
        let mut origin = p;
        let mut remaining = dist;
        loop {
            let seg = Ray::new(origin, l);
            let Some(Hit { leaf, t, sub, .. }) = self.aggregate.closest(
                objects,
                &seg,
                SHADOW_TOLERANCE.max(MIN_ISECT_DEPTH),
                remaining - SHADOW_TOLERANCE,
                transparent,
            ) else {
                return lc;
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
            // The shadow ray enters the blocker's interior, or leaves it if it was inside
            // (POV-Ray `ComputeShadowMedia`).
            if !remove_interior(&mut inside, &leaf.interior) {
                inside.push(&leaf.interior);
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
    /// How `texture` filters the light at pattern point `q` (POV-Ray
    /// `ComputeShadowTexture`): the product of its layers' filter colours, each layer with
    /// fake caustics brightening it by its own normal; a texture pattern blends the
    /// filters of the entries it picks, as it blends their colours.
    fn filter(&self, texture: &'s Texture, q: DVec3, frames: Frames<'s>) -> Vec3 {
        if let Some(tp) = texture.pattern.as_deref() {
            let t = tp.point(q);
            let frames = push_frame(frames, tp);
            return match tp.blend(t) {
                TextureBlend::Map { cur, prev: None } => self.filter(cur, t, frames),
                TextureBlend::Map {
                    cur,
                    prev: Some((prev, f)),
                } => {
                    let c = self.filter(cur, t, frames);
                    blend_two(c, self.filter(prev, t, frames), f)
                }
                TextureBlend::Average(entries) => {
                    let mut sum = Vec3::ZERO;
                    let mut total = 0.0f32;
                    for (w, tex) in entries {
                        sum += self.filter(tex, t, frames) * *w;
                        total += *w;
                    }
                    sum / total
                }
            };
        }
        let caustics = self.leaf.interior.caustics;
        let mut f = Vec3::ONE;
        for (k, layer) in texture.layers().enumerate() {
            let q = if k == 0 || frames[0].is_some() {
                q
            } else {
                self.leaf.pattern_point(layer, self.sub, self.p)
            };
            f *= layer.pigment.colour_at(q).filter_colour();
            if caustics != 0.0 {
                let n = layer_normal(&frames, layer, self.raw, q);
                f = scale(f, 1.0 + n.dot(self.l).abs().powf(caustics as f64));
            }
        }
        f
    }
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
