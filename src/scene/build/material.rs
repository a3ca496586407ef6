//! Textures, pigments, normals and finishes: syntax nodes → scene materials.

use std::sync::Arc;

use glam::{DVec3, Vec3};

use super::BuildContext;
use crate::scene::colour::Colour;
use crate::scene::image_map::{ImageOptions, Interpolation, MapType, decode_image};
use crate::scene::interior::Interior;
use crate::scene::noise::{NoiseGenerator, Turbulence};
use crate::scene::normal::{Normal, NormalKind};
use crate::scene::pattern::{ColourMap, MapEntry, Pattern, PatternKind, Wave};
use crate::scene::texture::{Finish, PatternPigment, Pigment, PigmentColours, Texture};
use crate::scene::transform::Transform;
use crate::sdl::ast::*;
use crate::sdl::diagnostic::SyntaxError;
use crate::sdl::token::Span;

/// True when a pigment block says `uv_mapping`.
pub(super) fn uses_uv_mapping(p: &PigmentNode) -> bool {
    p.items.iter().any(|i| i.value == PigmentItem::UvMapping)
}

pub(super) fn build_texture(
    ctx: &BuildContext,
    t: &TextureNode,
    mut tex: Texture,
) -> Result<Texture, Box<SyntaxError>> {
    for item in &t.items {
        match &item.value {
            TextureItem::Pigment(p) => {
                tex.uv_mapping |= uses_uv_mapping(p);
                tex.pigment = build_pigment(ctx, p, tex.pigment, &mut tex.pigment_transform)?
            }
            TextureItem::Normal(n) => tex.normal = Some(build_normal(n, tex.normal)),
            TextureItem::Finish(f) => tex.finish = build_finish(f, tex.finish),
            TextureItem::Transform(op) => tex.apply_transform(&Transform::from_op(op)),
            TextureItem::UvMapping => tex.uv_mapping = true,
        }
    }
    Ok(tex)
}

/// A parsed number kept in single precision, as POV-Ray 3.7 stores it (`SNGL` fields:
/// a pattern's `frequency`, `phase`, `agate_turb` and brick `mortar`, turbulence `omega`
/// and `lambda`, a normal's amount); the value is then used in double-precision
/// arithmetic like any other.
fn single(v: f64) -> f64 {
    v as f32 as f64
}

/// Pattern modifiers shared by pigments and normals.
#[derive(Default)]
struct Modifiers {
    turbulence: Option<Turbulence>,
    frequency: Option<f64>,
    phase: Option<f64>,
    wave: Option<Wave>,
    noise_generator: Option<NoiseGenerator>,
    brick_size: Option<DVec3>,
    mortar: Option<f64>,
    agate_turb: Option<f64>,
}

impl Modifiers {
    fn apply(&mut self, m: &PatternModifier) {
        let turb = || Turbulence::default();
        match *m {
            PatternModifier::Turbulence(v) => self.turbulence.get_or_insert_with(turb).amount = v,
            PatternModifier::Octaves(v) => {
                self.turbulence.get_or_insert_with(turb).octaves = (v as i64).clamp(1, 10) as u32
            }
            PatternModifier::Omega(v) => self.turbulence.get_or_insert_with(turb).omega = single(v),
            PatternModifier::Lambda(v) => {
                self.turbulence.get_or_insert_with(turb).lambda = single(v)
            }
            PatternModifier::Frequency(v) => self.frequency = Some(single(v)),
            PatternModifier::Phase(v) => self.phase = Some(single(v)),
            PatternModifier::NoiseGenerator(n) => {
                self.noise_generator = NoiseGenerator::from_number(n as i64)
            }
            PatternModifier::Wave(w) => {
                self.wave = Some(match w {
                    WaveNode::Ramp => Wave::Ramp,
                    WaveNode::Triangle => Wave::Triangle,
                    WaveNode::Sine => Wave::Sine,
                    WaveNode::Scallop => Wave::Scallop,
                    WaveNode::Cubic => Wave::Cubic,
                })
            }
            PatternModifier::BrickSize(v) => self.brick_size = Some(v),
            PatternModifier::Mortar(v) => self.mortar = Some(single(v)),
            PatternModifier::AgateTurb(v) => self.agate_turb = Some(single(v)),
        }
    }

    fn pattern(&self, mut kind: PatternKind) -> Pattern {
        match &mut kind {
            PatternKind::Brick { size, mortar } => {
                *size = self.brick_size.unwrap_or(*size);
                *mortar = self.mortar.unwrap_or(*mortar);
            }
            PatternKind::Agate { turb } => *turb = self.agate_turb.unwrap_or(*turb),
            _ => {}
        }
        let mut p = Pattern::new(kind);
        p.turbulence = self.turbulence;
        p.frequency = self.frequency.unwrap_or(1.0);
        p.phase = self.phase.unwrap_or(0.0);
        if let Some(w) = self.wave {
            p.wave = w;
        }
        p.noise_generator = self.noise_generator;
        p
    }
}

fn syntax(ctx: &BuildContext, span: Span, message: String, label: &str) -> Box<SyntaxError> {
    Box::new(SyntaxError::new(ctx.file, span, message, label))
}

/// Builds `pigment { }` over the current pigment `pig`, whose accumulated transform is
/// `transform`: POV-Ray changes the pigment in place, so the block's transforms come after
/// the ones already applied.
pub(super) fn build_pigment(
    ctx: &BuildContext,
    p: &PigmentNode,
    pig: Pigment,
    transform: &mut Transform,
) -> Result<Pigment, Box<SyntaxError>> {
    let mut solid = match &pig {
        Pigment::Solid(c) => Some(*c),
        Pigment::Pattern(_) => None,
    };
    let mut pattern: Option<&PatternNode> = None;
    let mut map: Option<(&Vec<(f64, ColourValue)>, Span)> = None;
    let mut mods = Modifiers::default();
    let mut own = Transform::IDENTITY;
    for item in &p.items {
        match &item.value {
            PigmentItem::Colour(c) => {
                solid = Some(Colour::from_channels(c.0));
                pattern = None;
            }
            PigmentItem::Pattern(n) => pattern = Some(n),
            PigmentItem::ColourMap(m) => map = Some((m, item.span)),
            PigmentItem::Modifier(m) => mods.apply(m),
            // Recorded on the texture by the callers (`uses_uv_mapping`).
            PigmentItem::UvMapping => {}
            PigmentItem::Transform(op) => own = own.then(&Transform::from_op(op)),
        }
    }
    *transform = transform.then(&own);
    let Some(node) = pattern else {
        if let Some((_, span)) = map {
            return Err(syntax(
                ctx,
                span,
                "a color_map needs a pattern such as gradient, bozo or marble".into(),
                "no pattern",
            ));
        }
        // A solid colour looks the same however it is moved or warped.
        return Ok(match solid {
            Some(c) => Pigment::Solid(c),
            None => pig,
        });
    };
    let list = |given: &Vec<ColourValue>, defaults: &[[f32; 3]]| -> Vec<Colour> {
        defaults
            .iter()
            .enumerate()
            .map(|(i, d)| match given.get(i) {
                Some(c) => Colour::from_channels(c.0),
                None => Colour::rgb(d[0], d[1], d[2]),
            })
            .collect()
    };
    let (kind, colours) = match node {
        PatternNode::Checker(c) => (
            PatternKind::Checker,
            PigmentColours::List(list(c, &[[0.0, 0.0, 1.0], [0.0, 1.0, 0.0]])),
        ),
        PatternNode::Hexagon(c) => (
            PatternKind::Hexagon,
            PigmentColours::List(list(
                c,
                &[[0.0, 0.0, 1.0], [0.0, 1.0, 0.0], [1.0, 0.0, 0.0]],
            )),
        ),
        PatternNode::Brick(c) => (
            PatternKind::Brick {
                size: DVec3::new(8.0, 3.0, 4.5),
                mortar: 0.5,
            },
            PigmentColours::List(list(c, &[[0.5, 0.5, 0.5], [0.6, 0.15, 0.15]])),
        ),
        PatternNode::ImageMap(im) => {
            let bytes = ctx.files.read(&im.file).map_err(|e| {
                syntax(
                    ctx,
                    im.file_span,
                    format!("cannot read image file \"{}\": {e}", im.file),
                    "image file",
                )
            })?;
            let options = ImageOptions {
                map_type: match im.map_type.map(|v| v as i64) {
                    Some(1) => MapType::Spherical,
                    Some(2) => MapType::Cylindrical,
                    Some(5) => MapType::Torus,
                    _ => MapType::Planar,
                },
                interpolation: match im.interpolate.map(|v| v as i64) {
                    Some(2) => Interpolation::Bilinear,
                    Some(4) => Interpolation::NormalisedDistance,
                    _ => Interpolation::Nearest,
                },
                once: im.once,
                filter_all: im.filter_all.map(|v| v as f32),
                transmit_all: im.transmit_all.map(|v| v as f32),
            };
            let img = decode_image(&bytes, &im.format, ctx.gamma, options).map_err(|e| {
                syntax(
                    ctx,
                    im.file_span,
                    format!(
                        "cannot decode image file \"{}\" as {}: {e}",
                        im.file, im.format
                    ),
                    "image file",
                )
            })?;
            (PatternKind::Image, PigmentColours::Image(Arc::new(img)))
        }
        other => {
            let kind = match other {
                PatternNode::Bozo => PatternKind::Bozo,
                PatternNode::Spotted => PatternKind::Spotted,
                PatternNode::Granite => PatternKind::Granite,
                PatternNode::Marble => PatternKind::Marble,
                PatternNode::Agate => PatternKind::Agate { turb: 1.0 },
                // POV-Ray normalises the gradient vector.
                PatternNode::Gradient(v) => PatternKind::Gradient(*v / v.length()),
                _ => unreachable!("block patterns and image maps are handled above"),
            };
            let m = match map {
                Some((entries, _)) => ColourMap(
                    entries
                        .iter()
                        .map(|(v, c)| MapEntry {
                            value: *v as f32,
                            colour: Colour::from_channels(c.0),
                        })
                        .collect(),
                ),
                None => ColourMap::default_for(kind),
            };
            (kind, PigmentColours::Map(m))
        }
    };
    if let (Some((_, mspan)), PigmentColours::List(_) | PigmentColours::Image(_)) = (map, &colours)
    {
        return Err(syntax(
            ctx,
            mspan,
            "a color_map cannot be used with checker, hexagon, brick or image_map".into(),
            "not allowed here",
        ));
    }
    Ok(Pigment::Pattern(Box::new(PatternPigment {
        pattern: mods.pattern(kind),
        colours,
        transform: *transform,
    })))
}

pub(super) fn build_normal(n: &NormalNode, prev: Option<Normal>) -> Normal {
    let mut normal = prev.unwrap_or_else(|| Normal::new(NormalKind::Bumps));
    let mut mods = Modifiers::default();
    let mut own = Transform::IDENTITY;
    for item in &n.items {
        match &item.value {
            NormalItem::Pattern(k, amount) => {
                normal.kind = match k {
                    NormalPatternNode::Bumps => NormalKind::Bumps,
                    NormalPatternNode::Dents => NormalKind::Dents,
                    NormalPatternNode::Wrinkles => NormalKind::Wrinkles,
                    NormalPatternNode::Ripples => NormalKind::Ripples,
                    NormalPatternNode::Waves => NormalKind::Waves,
                    NormalPatternNode::Value(v) => NormalKind::Pattern(match v {
                        PatternNode::Bozo => PatternKind::Bozo,
                        PatternNode::Spotted => PatternKind::Spotted,
                        PatternNode::Granite => PatternKind::Granite,
                        PatternNode::Marble => PatternKind::Marble,
                        _ => PatternKind::Agate { turb: 1.0 },
                    }),
                };
                if let Some(a) = amount {
                    normal.amount = single(*a);
                }
            }
            NormalItem::BumpSize(a) => normal.amount = single(*a),
            NormalItem::NoBumpScale => normal.no_bump_scale = true,
            NormalItem::Modifier(m) => mods.apply(m),
            NormalItem::Transform(op) => own = own.then(&Transform::from_op(op)),
        }
    }
    if mods.turbulence.is_some() {
        normal.turbulence = mods.turbulence;
    }
    if let Some(f) = mods.frequency {
        normal.frequency = f;
    }
    if let Some(p) = mods.phase {
        normal.phase = p;
    }
    if mods.noise_generator.is_some() {
        normal.noise_generator = mods.noise_generator;
    }
    normal.transform = normal.transform.then(&own);
    normal
}

fn rgb32(c: [f64; 3]) -> Vec3 {
    Vec3::new(c[0] as f32, c[1] as f32, c[2] as f32)
}

pub(super) fn build_finish(f: &FinishNode, mut fin: Finish) -> Finish {
    for item in &f.items {
        match item.value {
            FinishItem::Ambient(c) => fin.ambient = rgb32(c),
            FinishItem::Emission(c) => fin.emission = rgb32(c),
            FinishItem::Diffuse(v, back) => {
                fin.diffuse = v as f32;
                fin.diffuse_back = back as f32;
            }
            FinishItem::Brilliance(v) => fin.brilliance = v as f32,
            FinishItem::Phong(v) => fin.phong = v as f32,
            FinishItem::PhongSize(v) => fin.phong_size = v as f32,
            FinishItem::Specular(v) => fin.specular = v as f32,
            FinishItem::Roughness(v) => fin.specular_exponent = (1.0 / v) as f32,
            FinishItem::Metallic(v) => fin.metallic = v as f32,
            // The old form resets the falloff and the type (POV-Ray `Parse_Finish`).
            FinishItem::Reflection(c) => {
                fin.reflection_max = rgb32(c);
                fin.reflection_min = rgb32(c);
                fin.reflection_falloff = 1.0;
                fin.reflection_fresnel = false;
            }
            FinishItem::ReflectionBlock(r) => {
                fin.reflection_min = rgb32(r.min);
                fin.reflection_max = rgb32(r.max.unwrap_or(r.min));
                if let Some(f) = r.fresnel {
                    fin.reflection_fresnel = f;
                }
                if r.clears_min {
                    fin.reflection_min = Vec3::ZERO;
                }
                if let Some(f) = r.falloff {
                    fin.reflection_falloff = f as f32;
                }
                if let Some(e) = r.exponent {
                    fin.reflection_exponent = (1.0 / e) as f32;
                }
                if let Some(m) = r.metallic {
                    fin.reflection_metallic = m as f32;
                }
            }
            FinishItem::ReflectionExponent(e) => fin.reflection_exponent = (1.0 / e) as f32,
            FinishItem::ConserveEnergy => fin.conserve_energy = true,
            FinishItem::Ior(v) => fin.ior = v as f32,
            FinishItem::Caustics(v) => fin.caustics = v as f32,
            FinishItem::Refraction(v) => fin.refraction = v as f32,
            FinishItem::Irid {
                amount,
                thickness,
                turbulence,
            } => {
                fin.irid = amount as f32;
                if let Some(t) = thickness {
                    fin.irid_thickness = t as f32;
                }
                if let Some(t) = turbulence {
                    fin.irid_turbulence = t as f32;
                }
            }
        }
    }
    fin
}

/// Applies `interior { }` to `interior` (POV-Ray `Parse_Interior`): a declared interior
/// at its start replaces what was there; the items then change it in order.
pub(super) fn build_interior(node: &InteriorNode, mut interior: Interior) -> Interior {
    if node.declared {
        interior = Interior {
            id: interior.id,
            ..Interior::default()
        };
    }
    for item in &node.items {
        match item.value {
            InteriorItem::Ior(v) => interior.ior = v as f32,
            InteriorItem::Dispersion(v) => interior.dispersion = v as f32,
            InteriorItem::DispersionSamples(v) => interior.dispersion_samples = v as i64 as u32,
            // Stored times 45, as POV-Ray does.
            InteriorItem::Caustics(v) => interior.caustics = (v * 45.0) as f32,
            InteriorItem::FadeColour(c) => interior.fade_colour = rgb32(c),
            InteriorItem::FadeDistance(v) => interior.fade_distance = v as f32,
            InteriorItem::FadePower(v) => interior.fade_power = v as f32,
            InteriorItem::Refraction(v) => interior.old_refract = v as f32,
        }
    }
    interior
}
