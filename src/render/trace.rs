//! Tracing one ray: nearest hit through the BVH, POV-Ray's lighting at the hit (ambient,
//! diffuse, phong, specular, hard shadows, fade) and straight-through transparency.

use glam::{DVec3, Vec3};

use super::gouraud::GouraudTable;
use super::shading::{
    diffuse_intensity, highlight_colour, opacity, phong_intensity, specular_intensity,
};
use crate::accel::{Aggregate, Hit};
use crate::scene::Scene;
use crate::scene::colour::{greyscale, scale};
use crate::scene::geometry::{MIN_ISECT_DEPTH, Ray, SHADOW_TOLERANCE};
use crate::scene::texture::Texture;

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
}

/// Hard cap on nested rays (transmitted rays included) in one trace.
pub const MAX_RAY_DEPTH: u32 = 256;

thread_local! {
    /// Nesting depth of [`Tracer::trace`] on this thread.
    static RAY_DEPTH: std::cell::Cell<u32> = const { std::cell::Cell::new(0) };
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
        Tracer {
            scene,
            aggregate: Aggregate::build(&scene.objects),
            gouraud: None,
            opaque_blocker,
            transparent_blocker,
            any_transparent,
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

    /// Colour seen along a primary ray.
    pub fn trace_primary(&self, ray: &Ray) -> Vec3 {
        self.trace(ray, 1.0)
    }

    /// Colour seen along `ray`, whose contribution to the pixel is `weight`.
    ///
    /// Rays through transparent surfaces without an interior do not use up
    /// `max_trace_level`, but they still nest calls: past [`MAX_RAY_DEPTH`] nested rays the
    /// ray is black (POV-Ray's colour for a ray cut off by the trace level), so no scene
    /// can exhaust the stack.
    fn trace(&self, ray: &Ray, weight: f64) -> Vec3 {
        let depth = RAY_DEPTH.get();
        if depth >= MAX_RAY_DEPTH {
            return Vec3::ZERO;
        }
        RAY_DEPTH.set(depth + 1);
        let c = self.trace_at_depth(ray, weight);
        RAY_DEPTH.set(depth);
        c
    }

    fn trace_at_depth(&self, ray: &Ray, weight: f64) -> Vec3 {
        let objects = &self.scene.objects;
        // Every ray traced here is an image ray (from the camera, or continued straight
        // through a transparent surface): objects marked `no_image` are not seen
        // (POV-Ray's `NoSomethingFlagRayObjectCondition`).
        match self
            .aggregate
            .closest(objects, ray, MIN_ISECT_DEPTH, f64::INFINITY, |i| {
                !objects[i].flags.no_image
            }) {
            None => self.scene.background.rgb,
            Some(hit) => self.shade(ray, &hit, weight),
        }
    }

    /// Surface colour at the hit of `ray` with object `index` at distance `t`
    /// (POV-Ray `ComputeLightedTexture` for one layer).
    fn shade(&self, ray: &Ray, hit: &Hit, weight: f64) -> Vec3 {
        let object = hit.leaf;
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
        // A blob whose components have textures blends them, each lit on its own and
        // weighted (POV-Ray `ComputeLightedTexture`: textures below `adc_bailout` are
        // skipped, the weighted colours summed in single precision).
        if let Some(textures) = object.blended_textures(p) {
            let mut sum = Vec3::ZERO;
            for (w, texture, q) in textures {
                if (w as f64) < self.scene.settings.adc_bailout {
                    continue;
                }
                let n = texture.shading_normal(n, q);
                let double = object.flags.double_illuminate;
                sum += self.illuminate(p, q, n, eye, texture, weight, double) * w;
            }
            return sum;
        }
        let texture = match (&object.interior_texture, from_inside) {
            (Some(t), true) => t,
            _ => object.texture_for(hit.sub),
        };
        let q = object.pattern_point(texture, hit.sub, p);
        // Bump mapping perturbs the normal after it has been turned to face the ray.
        let n = texture.shading_normal(n, q);
        if let Some(colours) = self.gouraud.as_ref().and_then(|g| g.colours(hit.object))
            && let Some(shape) = object.shape()
        {
            return colours.at(shape, hit.sub, p);
        }
        self.illuminate(
            p,
            q,
            n,
            eye,
            texture,
            weight,
            object.flags.double_illuminate,
        )
    }

    /// Colour of a surface point `p` with texture `texture`, unit normal `n` (already
    /// facing the viewer and perturbed), seen along unit direction `eye`: ambient,
    /// emission, every light's diffuse and highlights, and what shows through a
    /// transparent pigment.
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
        let scene = self.scene;
        let pigment = texture.pigment.colour_at(q);
        let finish = &texture.finish;
        let c = pigment.rgb;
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
            // unless the object is `double_illuminate`.
            if cos_nl < 1e-10 && !double_illuminate {
                continue;
            }
            if !light.shadowless {
                super::stats::count_shadow();
                lc = self.shadow_filter(p, l, dist, lc);
                if lc.max_element() <= 0.0 {
                    continue;
                }
            }
            // One light's diffuse, phong and specular terms are summed on their own and the
            // sum is then added to the surface colour (POV-Ray `ComputeOneDiffuseLight`
            // gathers them in a fresh colour before `colour += tmpCol`). Each term scales
            // an f32 colour by an f64 intensity, rounding once: `float(double(C) · i)`.
            let mut from_light = Vec3::ZERO;
            if finish.diffuse > 0.0 {
                let i = diffuse_intensity(cos_nl, finish.brilliance, finish.diffuse, att as f64);
                // `intensity · C · Lc` = `(intensity · C) · Lc`.
                from_light += scale(c, i) * lc;
            }
            if !light.shadowless {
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
            s += from_light;
        }

        // Transparency with no interior (ior 1): the ray continues straight on, filtered
        // by Fc = C·f + t, without using up a trace level.
        if !pigment.is_opaque() {
            let fc = pigment.filter_colour();
            let trans = greyscale(fc).abs().min(1.0) as f64;
            let bailout = scene.settings.adc_bailout;
            if trans > bailout {
                let w = weight * fc.abs().max_element() as f64;
                let behind = if w < bailout {
                    Vec3::ZERO
                } else {
                    super::stats::count_transmitted();
                    self.trace(&Ray::new(p, eye), w)
                };
                s += fc * behind;
            }
        }
        s
    }

    /// Light colour reaching `p` from a light at distance `dist` along unit `l`: zero when
    /// an opaque object is in between, filtered by `C·f + t` for every transparent surface
    /// crossed. Opaque blockers count when `1e-4 ≤ t < dist − 1e-3`, transparent ones when
    /// `1e-3 < t < dist − 1e-3`. (Measured: with bump mapping a point whose geometric
    /// normal faces slightly away from the light is lit through its perturbed normal, and
    /// POV-Ray shadows it by its own sphere at t ≈ 7e-4, below the 1e-3 tolerance.)
    fn shadow_filter(&self, p: DVec3, l: DVec3, dist: f64, mut lc: Vec3) -> Vec3 {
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
            // A blob blending its components' textures filters by the weighted sum of
            // their filter colours (POV-Ray `ComputeShadowColour`).
            if let Some(textures) = leaf.blended_textures(hit) {
                let mut f = Vec3::ZERO;
                for (w, tex, q) in textures {
                    if (w as f64) < self.scene.settings.adc_bailout {
                        continue;
                    }
                    f += tex.pigment.colour_at(q).filter_colour() * w;
                }
                lc *= f;
            } else {
                let tex = leaf.texture_for(sub);
                let c = tex.pigment.colour_at(leaf.pattern_point(tex, sub, hit));
                lc *= c.filter_colour();
            }
            if lc.max_element() <= 0.0 {
                return Vec3::ZERO;
            }
            origin = hit;
            remaining -= t;
        }
    }
}
