//! Surface appearance: `Pigment` (colour at a point), `Finish` (how light is reflected) and
//! the `Texture` that combines them, with POV-Ray 3.7's defaults.

use std::sync::Arc;

use glam::{DVec3, Vec3};

use super::colour::Colour;
use super::image_map::ImageMap;
use super::normal::Normal;
use super::pattern::warp::Warp;
use super::pattern::{ColourMap, Pattern, PatternKind, Surface};
use super::transform::Transform;

/// Colour of a surface as a function of position.
#[derive(Debug, Clone, PartialEq)]
pub enum Pigment {
    /// One colour everywhere (`pigment { color C }`).
    Solid(Colour),
    /// A pattern and the colours it selects.
    Pattern(Box<PatternPigment>),
}

/// Where a pattern pigment takes its colours from.
#[derive(Debug, Clone, PartialEq)]
pub enum PigmentColours {
    /// A colour map indexed by the pattern value.
    Map(ColourMap),
    /// The colours of a block pattern (checker, hexagon, brick), indexed by the raw value.
    List(Vec<Colour>),
    /// An image.
    Image(Arc<ImageMap>),
    /// A `pigment_map`, or the pigments of a block pattern (entries at 0, 1, 2, …): the
    /// pigments around the pattern value, evaluated at the pattern point and blended.
    Pigments(Vec<(f32, Pigment)>),
}

/// `pigment { PATTERN ... }`.
#[derive(Debug, Clone, PartialEq)]
pub struct PatternPigment {
    /// The pattern and its modifiers.
    pub pattern: Pattern,
    /// Its colours.
    pub colours: PigmentColours,
    /// Pattern space → world: every transform applied to the pigment after its last
    /// warp, in order (set by [`Texture::finalize`]).
    pub transform: Transform,
    /// The warps (and the transforms between them), applied after `transform` in this
    /// order.
    pub warps: Vec<Warp>,
}

impl PatternPigment {
    /// The pattern's value at world point `p` (pattern point, turbulence, then frequency,
    /// phase and wave form), as a pattern function gives it (POV-Ray's `f_pattern`:
    /// `Warp_EPoint` then `Evaluate_TPat`).
    pub fn pattern_value(&self, p: DVec3) -> f64 {
        self.pattern.value(self.pattern_point(p))
    }

    /// The pattern point of world point `p` (POV-Ray's `Warp_EPoint`): the inverse
    /// transform, the warps, then the classic turbulence.
    pub fn pattern_point(&self, p: DVec3) -> DVec3 {
        warp_point(&self.pattern, &self.transform, &self.warps, p)
    }

    /// The colour at world point `p`: pattern point `T = P·M⁻¹`, turbulence, then the
    /// image, the block colour `list[raw value]`, or `map(value)`.
    pub fn colour_at(&self, p: DVec3) -> Colour {
        self.colour_on(p, None)
    }

    /// [`PatternPigment::colour_at`] on `surface`, if any (what `slope` and `aoi` see).
    pub fn colour_on(&self, p: DVec3, surface: Option<&Surface>) -> Colour {
        let t = self.pattern_point(p);
        match &self.colours {
            PigmentColours::Image(img) => img.colour_at(t),
            PigmentColours::List(list) => {
                let pat = &self.pattern;
                let raw = pat.raw_on(t, surface);
                if pat.frequency == 1.0 {
                    return list[(raw as usize).min(list.len() - 1)];
                }
                // With a frequency other than 1 the value becomes `fmod(v·f + φ, 1.00001)`
                // and the list acts as a colour map with entries at 0, 1, 2; at frequency 1
                // phase is ignored (measured: `checker frequency 2` blends 0.99998 of the way
                // to the second colour, `checker phase 0.3` renders as `checker`).
                let v = pat.value_on(t, surface);
                let i = (v.floor().max(0.0) as usize).min(list.len() - 1);
                if i + 1 >= list.len() {
                    return list[i];
                }
                super::pattern::blend(list[i], list[i + 1], v - i as f64)
            }
            PigmentColours::Map(map) => map.lookup(self.pattern.value_on(t, surface)),
            PigmentColours::Pigments(entries) if self.pattern.kind == PatternKind::Average => {
                average_colour(entries, t, surface)
            }
            PigmentColours::Pigments(entries) => {
                pigment_map_colour(entries, map_value(&self.pattern, t, surface), t, surface)
            }
        }
    }
}

/// POV-Ray's `Warp_EPoint`: world point `p` taken into the pattern's space by the inverse
/// of `transform`, the `warps` in order, then the classic turbulence.
fn warp_point(pattern: &Pattern, transform: &Transform, warps: &[Warp], p: DVec3) -> DVec3 {
    let mut t = transform.inverse_point(p);
    for w in warps {
        t = w.apply(t);
    }
    pattern.warp(t)
}

/// The value that picks among the entries of a map or list of pigments or textures at
/// pattern point `t`: a block pattern's raw value at frequency 1 (its list entries sit at
/// 0, 1, 2, …), else the pattern value.
fn map_value(pattern: &Pattern, t: DVec3, surface: Option<&Surface>) -> f64 {
    if (pattern.is_block() && pattern.frequency == 1.0)
        || matches!(pattern.kind, PatternKind::MaterialMap { .. })
    {
        pattern.raw_on(t, surface)
    } else {
        pattern.value_on(t, surface)
    }
}

/// A texture made of other textures by a pattern (`texture { checker texture {…}
/// texture {…} }`, a `texture_map`, `tiles`, an `average` of textures). The entries are
/// evaluated at the pattern's point, so they move with it.
#[derive(Debug, Clone, PartialEq)]
pub struct TexturePattern {
    /// The pattern and its modifiers.
    pub pattern: Pattern,
    /// Pattern space → world: the transforms after the last warp.
    pub transform: Transform,
    /// The warps and the transforms between them, applied after `transform`.
    pub warps: Vec<Warp>,
    /// The textures with their map values (0, 1, 2, … for a block pattern's list) or,
    /// for `average`, their weights.
    pub entries: Vec<(f32, Texture)>,
}

/// The entries of a [`TexturePattern`] that make its colour at a point.
pub enum TextureBlend<'a> {
    /// `cur` alone, or blended with `prev` as `f·cur + (1 − f)·prev`
    /// (POV-Ray `ComputeOneTextureColour`).
    Map {
        /// The entry at or above the value.
        cur: &'a Texture,
        /// The entry below it and the weight `f` of `cur`.
        prev: Option<(&'a Texture, f64)>,
    },
    /// `Σ wᵢ·cᵢ / Σ wᵢ` over all entries (`ComputeAverageTextureColours`).
    Average(&'a [(f32, Texture)]),
}

impl TexturePattern {
    /// The pattern point of `p` (POV-Ray `Warp_EPoint`), where the entries are evaluated.
    pub fn point(&self, p: DVec3) -> DVec3 {
        warp_point(&self.pattern, &self.transform, &self.warps, p)
    }

    /// The entries that make the colour at pattern point `t` on `surface`, if any.
    pub fn blend(&self, t: DVec3, surface: Option<&Surface>) -> TextureBlend<'_> {
        if self.pattern.kind == PatternKind::Average {
            return TextureBlend::Average(&self.entries);
        }
        let v = map_value(&self.pattern, t, surface);
        // A texture pattern always has entries (the parser and the builder see to it).
        let (prev, cur) = search_blend_map(&self.entries, v).unwrap_or((0, 0));
        let cur_entry = &self.entries[cur];
        if prev == cur {
            return TextureBlend::Map {
                cur: &cur_entry.1,
                prev: None,
            };
        }
        let prev_entry = &self.entries[prev];
        let f = (v - prev_entry.0 as f64) / (cur_entry.0 as f64 - prev_entry.0 as f64);
        TextureBlend::Map {
            cur: &cur_entry.1,
            prev: Some((&prev_entry.1, f)),
        }
    }

    /// A normal into the pattern's space (POV-Ray `Warp_Normal`: each transform of the
    /// warp list, normalised before and after).
    pub fn warp_normal(&self, n: DVec3) -> DVec3 {
        let mut into = self
            .transform
            .matrix
            .transpose()
            .transform_vector3(n.normalize());
        for w in &self.warps {
            if let Warp::Transform(tr) = w {
                into = tr.matrix.transpose().transform_vector3(into);
            }
        }
        into.normalize()
    }

    /// A normal back out of the pattern's space (POV-Ray `UnWarp_Normal`).
    pub fn unwarp_normal(&self, n: DVec3) -> DVec3 {
        let mut out = n.normalize();
        for w in self.warps.iter().rev() {
            if let Warp::Transform(tr) = w {
                out = tr.normal(out);
            }
        }
        self.transform.normal(out).normalize()
    }
}

/// `Do_Average_Pigments`: `Σ w_i·colour_i / Σ w_i` over the map's entries (weights and
/// sums in single precision), each pigment evaluated at the pattern point `t`.
fn average_colour(entries: &[(f32, Pigment)], t: DVec3, surface: Option<&Surface>) -> Colour {
    let mut sum = Colour::default();
    let mut total = 0.0f32;
    for (w, p) in entries {
        let c = p.colour_on(t, surface);
        sum.rgb += c.rgb * *w;
        sum.filter += c.filter * *w;
        sum.transmit += c.transmit * *w;
        total += *w;
    }
    sum.rgb /= total;
    sum.filter /= total;
    sum.transmit /= total;
    sum
}

/// POV-Ray's `Search_Blend_Map`: the indices of the entries of `entries` (sorted by their
/// value) at or around `v`, the same twice past the last entry or on an entry's value;
/// `None` for an empty map.
pub(crate) fn search_blend_map<T>(entries: &[(f32, T)], v: f64) -> Option<(usize, usize)> {
    let last = entries.len().checked_sub(1)?;
    if v >= entries[last].0 as f64 {
        return Some((last, last));
    }
    let mut i = 0;
    while v > entries[i].0 as f64 {
        i += 1;
    }
    let p = if i == 0 || v == entries[i].0 as f64 {
        i
    } else {
        i - 1
    };
    Some((p, i))
}

/// `Compute_Pigment` over a map of pigments: with the entries around `v` found as
/// `Search_Blend_Map` finds them, the pigment at or below `v`, or the blend of the two
/// around it, each evaluated at the pattern point `t`.
fn pigment_map_colour(
    entries: &[(f32, Pigment)],
    v: f64,
    t: DVec3,
    surface: Option<&Surface>,
) -> Colour {
    let Some((prev, cur)) = search_blend_map(entries, v) else {
        return Colour::default();
    };
    let c = entries[cur].1.colour_on(t, surface);
    if prev == cur {
        return c;
    }
    let pc = entries[prev].1.colour_on(t, surface);
    let f = (v - entries[prev].0 as f64) / (entries[cur].0 as f64 - entries[prev].0 as f64);
    super::pattern::blend(pc, c, f)
}

impl Default for Pigment {
    /// An object without a pigment is black.
    fn default() -> Self {
        Pigment::Solid(Colour::default())
    }
}

impl Pigment {
    /// The pigment colour at a world point.
    pub fn colour_at(&self, p: DVec3) -> Colour {
        self.colour_on(p, None)
    }

    /// The pigment colour at a world point of `surface`, if any (what `slope` and `aoi`
    /// see).
    #[inline]
    pub fn colour_on(&self, p: DVec3, surface: Option<&Surface>) -> Colour {
        match self {
            Pigment::Solid(c) => *c,
            Pigment::Pattern(pp) => pp.colour_on(p, surface),
        }
    }

    /// True when no point of the pigment lets light through.
    pub fn is_opaque(&self) -> bool {
        match self {
            Pigment::Solid(c) => c.is_opaque(),
            Pigment::Pattern(pp) => match &pp.colours {
                PigmentColours::Map(m) => m.is_opaque(),
                PigmentColours::List(l) => l.iter().all(|c| c.is_opaque()),
                PigmentColours::Image(i) => i.is_opaque(),
                PigmentColours::Pigments(e) => e.iter().all(|(_, p)| p.is_opaque()),
            },
        }
    }
}

/// Reflection properties (`finish { }`). Scalars are kept in single precision as POV-Ray
/// stores them.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Finish {
    /// Ambient factor per channel (default 0.1).
    pub ambient: Vec3,
    /// Emitted light per channel (default 0).
    pub emission: Vec3,
    /// Lambertian diffuse factor (default 0.6).
    pub diffuse: f32,
    /// Diffuse factor for light from behind the surface (`diffuse F, B`; default 0).
    pub diffuse_back: f32,
    /// Exponent on the diffuse cosine (default 1).
    pub brilliance: f32,
    /// `crand`: each light's diffuse intensity is lowered by this times a number drawn
    /// from the tracer's sequence (default 0).
    pub crand: f32,
    /// Phong highlight amount (default 0).
    pub phong: f32,
    /// Phong exponent (default 40).
    pub phong_size: f32,
    /// Blinn specular highlight amount (default 0).
    pub specular: f32,
    /// Specular exponent, the reciprocal of `roughness` (default 1/0.05 = 20).
    pub specular_exponent: f32,
    /// How much highlights take the surface colour (default 0; `metallic` alone is 1).
    pub metallic: f32,
    /// Reflectivity at grazing angles (`reflection`'s maximum; default black).
    pub reflection_max: Vec3,
    /// Reflectivity facing the viewer (`reflection`'s minimum; default black).
    pub reflection_min: Vec3,
    /// `fresnel`: the reflectivity follows the Fresnel formula (POV-Ray's
    /// `Reflection_Type` 1).
    pub reflection_fresnel: bool,
    /// `falloff`: the exponent of the blend from minimum to maximum (default 1).
    pub reflection_falloff: f32,
    /// The reciprocal of `exponent`/`reflection_exponent` (default 1).
    pub reflection_exponent: f32,
    /// `reflection { metallic }`: how much the reflection takes the surface colour.
    pub reflection_metallic: f32,
    /// `conserve_energy`: what is seen through the surface is dimmed by its reflectivity.
    pub conserve_energy: bool,
    /// `irid` amount: thin-film interference on lit and reflected light (default 0).
    pub irid: f32,
    /// `irid { thickness }` of the film (default 0).
    pub irid_thickness: f32,
    /// `irid { turbulence }`: how much the thickness varies (default 0).
    pub irid_turbulence: f32,
    /// The old `finish { ior }`, promoted to the interior; negative when not given.
    pub ior: f32,
    /// The old `finish { caustics }`, promoted to the interior; negative when not given.
    pub caustics: f32,
    /// The old `finish { refraction }` (default 1): scales what is seen through the
    /// object, and replaces the interior's own `refraction`.
    pub refraction: f32,
}

impl Default for Finish {
    fn default() -> Self {
        Finish {
            ambient: Vec3::splat(0.1),
            emission: Vec3::ZERO,
            diffuse: 0.6,
            diffuse_back: 0.0,
            brilliance: 1.0,
            crand: 0.0,
            phong: 0.0,
            phong_size: 40.0,
            specular: 0.0,
            specular_exponent: 1.0 / 0.05,
            metallic: 0.0,
            reflection_max: Vec3::ZERO,
            reflection_min: Vec3::ZERO,
            reflection_fresnel: false,
            reflection_falloff: 1.0,
            reflection_exponent: 1.0,
            reflection_metallic: 0.0,
            conserve_energy: false,
            irid: 0.0,
            irid_thickness: 0.0,
            irid_turbulence: 0.0,
            ior: -1.0,
            caustics: -1.0,
            refraction: 1.0,
        }
    }
}

impl Finish {
    /// Whether the surface reflects anything.
    pub fn reflects(&self) -> bool {
        self.reflection_max != Vec3::ZERO || self.reflection_min != Vec3::ZERO
    }
}

/// A pigment, a normal perturbation and a finish, with the transform the texture has
/// accumulated (its own transforms followed by those of the object).
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Texture {
    /// Surface colour.
    pub pigment: Pigment,
    /// Bump mapping (`normal { }`), if any.
    pub normal: Option<Normal>,
    /// Surface reflection.
    pub finish: Finish,
    /// Texture space → world: the transforms written in the texture and those of the object
    /// after it.
    pub transform: Transform,
    /// Pattern space → world of the pigment: every transform applied to the texture's
    /// pigment so far. POV-Ray keeps it when a later `pigment { }` changes the pigment in
    /// place, so a pattern written after a transform still follows it.
    pub pigment_transform: Transform,
    /// `uv_mapping`: patterns are evaluated at the surface's `(u, v, 0)`; object
    /// transforms do not move such a texture.
    pub uv_mapping: bool,
    /// The layers under this one, from the one just below down to the bottom (POV-Ray's
    /// `Next` chain: `texture { A } texture { B }` lays B over A). Each has none of its own.
    pub under: Vec<Texture>,
    /// A patterned texture: its pattern and entries (the pigment, normal and finish above
    /// are then unused and it has no layers).
    pub pattern: Option<Box<TexturePattern>>,
}

impl Texture {
    /// This layer and those under it, top first.
    pub fn layers(&self) -> impl Iterator<Item = &Texture> {
        std::iter::once(self).chain(self.under.iter())
    }

    /// Lays this texture over `below` (POV-Ray `Link_Textures`): `below` and its own
    /// layers go under this texture's.
    pub fn lay_over(&mut self, mut below: Texture) {
        let rest = std::mem::take(&mut below.under);
        self.under.push(below);
        self.under.extend(rest);
    }

    /// Whether no light passes any layer: some layer is opaque (the filter colours of
    /// the layers multiply); for a patterned texture, every entry is opaque.
    pub fn is_opaque(&self) -> bool {
        match &self.pattern {
            Some(tp) => tp.entries.iter().all(|(_, t)| t.is_opaque()),
            None => self.layers().any(|l| l.pigment.is_opaque()),
        }
    }

    /// Calls `f` on this texture, its layers and the textures of its pattern, all the
    /// way down.
    pub fn visit(&mut self, f: &mut dyn FnMut(&mut Texture)) {
        f(self);
        for layer in &mut self.under {
            layer.visit(f);
        }
        if let Some(tp) = &mut self.pattern {
            for (_, t) in &mut tp.entries {
                t.visit(f);
            }
        }
    }

    /// Whether this texture, one of its layers or a texture of its pattern, all the way
    /// down, satisfies `pred`.
    pub fn any(&self, pred: &dyn Fn(&Texture) -> bool) -> bool {
        pred(self)
            || self.under.iter().any(|l| l.any(pred))
            || self
                .pattern
                .as_ref()
                .is_some_and(|tp| tp.entries.iter().any(|(_, t)| t.any(pred)))
    }

    /// Applies a transform to every layer of the texture as POV-Ray does: to its pigment
    /// and to its normal as they are now (a normal added later starts untransformed, a
    /// pigment changed later in place keeps the transform).
    pub fn apply_transform(&mut self, t: &Transform) {
        self.transform_layer(t);
        for layer in &mut self.under {
            layer.apply_transform(t);
        }
    }

    /// [`Texture::apply_transform`] on this layer alone; a patterned texture moves its
    /// pattern, and its entries with it (POV-Ray `Transform_Textures`).
    pub fn transform_layer(&mut self, t: &Transform) {
        if let Some(tp) = &mut self.pattern {
            tp.transform = tp.transform.then(t);
            return;
        }
        self.transform = self.transform.then(t);
        self.pigment_transform = self.pigment_transform.then(t);
        if let Some(n) = &mut self.normal {
            n.transform = n.transform.then(t);
        }
    }

    /// Moves the texture with its object: every layer that is not `uv_mapping` (such a
    /// layer stays on the surface's uv coordinates).
    pub fn move_with_object(&mut self, t: &Transform) {
        if !self.uv_mapping {
            self.transform_layer(t);
        }
        for layer in &mut self.under {
            layer.move_with_object(t);
        }
    }

    /// Gives the pattern pigment of every layer its accumulated transform, so that it maps
    /// pattern space straight to world space.
    pub fn finalize(&mut self) {
        if let Pigment::Pattern(pp) = &mut self.pigment {
            pp.transform = self.pigment_transform;
        }
        for layer in &mut self.under {
            layer.finalize();
        }
        if let Some(tp) = &mut self.pattern {
            for (_, t) in &mut tp.entries {
                t.finalize();
            }
        }
    }

    /// The shading normal at world point `p` for the unit normal `n` (already facing the
    /// ray): `n` itself, or `n` perturbed by the texture's normal pattern (POV-Ray's
    /// `Perturb_Normal`).
    pub fn shading_normal(&self, n: DVec3, p: DVec3) -> DVec3 {
        self.shading_normal_on(n, p, None)
    }

    /// [`Texture::shading_normal`] on `surface`, if any.
    pub fn shading_normal_on(&self, n: DVec3, p: DVec3, surface: Option<&Surface>) -> DVec3 {
        match &self.normal {
            Some(normal) => normal.perturb_on(n, p, surface),
            None => n,
        }
    }
}
