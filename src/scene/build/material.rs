//! Textures, pigments, normals and finishes: syntax nodes → scene materials.

use std::sync::Arc;

use glam::{DVec3, Vec3};

use super::BuildContext;
use crate::scene::colour::Colour;
use crate::scene::image_map::{
    FileGamma, ImageMap, ImageOptions, Interpolation, MapType, decode_image,
};
use crate::scene::interior::Interior;
use crate::scene::noise::{NoiseGenerator, Turbulence};
use crate::scene::normal::{Facets, Normal, NormalKind};
use crate::scene::pattern::density::DensityData;
use crate::scene::pattern::warp::{BlackHole, Warp};
use crate::scene::pattern::{
    ColourMap, Crackle, Fractal, FractalKind, MapEntry, ObjectPattern, Pattern, PatternKind,
    Pavement, Wave,
};
use crate::scene::texture::TexturePattern;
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
) -> Result<Texture, Box<SyntaxError>> {
    // A block starts from the default texture where it was written.
    let mut tex = match &t.default {
        Some(d) => build_texture(ctx, d)?,
        None => Texture::default(),
    };
    if let Some(first) = t.items.iter().find(|i| {
        matches!(
            i.value,
            TextureItem::Pattern(_) | TextureItem::Tiles(_) | TextureItem::MaterialMap(_)
        )
    }) {
        if !t.under.is_empty() {
            return Err(syntax(
                ctx,
                first.span,
                "a patterned texture cannot be layered over another texture (POV-Ray: \"Cannot layer a patterned texture over another.\")".into(),
                "patterned texture",
            ));
        }
        return build_texture_pattern(ctx, t, &tex);
    }
    for layer in &t.under {
        let mut built = build_texture(ctx, layer)?;
        if built.pattern.is_some() {
            return Err(syntax(
                ctx,
                t.items.first().map(|i| i.span).unwrap_or_default(),
                "a texture cannot be layered over a patterned texture (POV-Ray: \"Cannot layer over a patterned texture.\")".into(),
                "layered texture",
            ));
        }
        let rest = std::mem::take(&mut built.under);
        tex.under.push(built);
        tex.under.extend(rest);
    }
    for item in &t.items {
        match &item.value {
            TextureItem::Pigment(p) => {
                tex.uv_mapping |= uses_uv_mapping(p);
                tex.pigment = build_pigment(ctx, p, tex.pigment, &mut tex.pigment_transform)?
            }
            TextureItem::Normal(n) => tex.normal = Some(build_normal(ctx, n, tex.normal.take())?),
            TextureItem::Finish(f) => tex.finish = build_finish(f, tex.finish),
            // The layers under this one hold their own copy of the transform.
            TextureItem::Transform(op) => tex.transform_layer(&Transform::from_op(op)),
            TextureItem::UvMapping => tex.uv_mapping = true,
            TextureItem::Modifier(_) | TextureItem::TextureMap(_) | TextureItem::TextureList(_) => {
                return Err(syntax(
                    ctx,
                    item.span,
                    "a pattern modifier or texture_map needs a texture pattern such as checker, gradient or bozo".into(),
                    "no pattern",
                ));
            }
            TextureItem::Pattern(_) | TextureItem::Tiles(_) | TextureItem::MaterialMap(_) => {
                unreachable!("built above")
            }
        }
    }
    Ok(tex)
}

/// A patterned texture (POV-Ray `Parse_Pattern` for a texture, `Parse_Tiles`): the
/// pattern with its modifiers, warps and transforms, and its textures from a
/// `texture_map`, a block pattern's list (the default texture `default` for those left
/// out) or `tiles`.
fn build_texture_pattern(
    ctx: &BuildContext,
    t: &TextureNode,
    default: &Texture,
) -> Result<Texture, Box<SyntaxError>> {
    let mut node: Option<(&PatternNode, Span)> = None;
    let mut entries: Option<Vec<(f32, Texture)>> = None;
    let mut mods = Modifiers::default();
    let mut own = Transform::IDENTITY;
    let mut warps = Vec::new();
    let mut uv_mapping = false;
    let mut kind: Option<PatternKind> = None;
    for item in &t.items {
        match &item.value {
            TextureItem::Pattern(n) => {
                if matches!(n, PatternNode::ImageMap(_) | PatternNode::Facets) {
                    return Err(syntax(
                        ctx,
                        item.span,
                        "this pattern cannot make a patterned texture (a texture takes `material_map` for an image)".into(),
                        "not a texture pattern",
                    ));
                }
                node = Some((n, item.span));
                kind = Some(pattern_kind(ctx, n)?);
                entries = None;
                if let PatternNode::Object { list, .. } = n {
                    entries = Some(match list {
                        BlendList::Textures(l) => {
                            let mut built = Vec::with_capacity(2);
                            for i in 0..2 {
                                let tex = match l.get(i) {
                                    Some(t) => build_texture(ctx, t)?,
                                    None => default.clone(),
                                };
                                built.push((i as f32, tex));
                            }
                            built
                        }
                        BlendList::Colours(c) if c.is_empty() => {
                            vec![(0.0, default.clone()), (1.0, default.clone())]
                        }
                        _ => {
                            return Err(syntax(
                                ctx,
                                item.span,
                                "the object pattern of a texture takes textures".into(),
                                "not a texture list",
                            ));
                        }
                    });
                }
            }
            TextureItem::MaterialMap(m) => {
                let (im, textures) = &**m;
                let image = Arc::new(build_image(ctx, im, true)?);
                kind = Some(PatternKind::MaterialMap {
                    image,
                    count: textures.len(),
                });
                let mut built = Vec::with_capacity(textures.len());
                for (i, t) in textures.iter().enumerate() {
                    built.push((i as f32, build_texture(ctx, t)?));
                }
                entries = Some(built);
            }
            TextureItem::Tiles(pair) => {
                // The first tiles are the checker's second entry (POV-Ray keeps the
                // order of the old `tiles`).
                kind = Some(PatternKind::Checker);
                entries = Some(vec![
                    (0.0, build_texture(ctx, &pair.1)?),
                    (1.0, build_texture(ctx, &pair.0)?),
                ]);
            }
            TextureItem::TextureMap(m) => {
                if let Some((n, _)) = node
                    && (n.list_len() > 0 || matches!(n, PatternNode::Object { .. }))
                {
                    return Err(syntax(
                        ctx,
                        item.span,
                        "a texture_map cannot be used with checker, hexagon, brick, square, triangular or cubic".into(),
                        "not allowed here",
                    ));
                }
                entries = Some(
                    m.iter()
                        .map(|(v, n)| Ok((*v as f32, build_texture(ctx, n)?)))
                        .collect::<Result<_, Box<SyntaxError>>>()?,
                );
            }
            TextureItem::TextureList(list) => {
                let count = node.map_or(list.len(), |(n, _)| n.list_len());
                let mut built = Vec::with_capacity(count);
                for i in 0..count {
                    let tex = match list.get(i) {
                        Some(n) => build_texture(ctx, n)?,
                        None => default.clone(),
                    };
                    built.push((i as f32, tex));
                }
                entries = Some(built);
            }
            TextureItem::Modifier(PatternModifier::Warp(w)) => push_warp(&mut warps, &mut own, w),
            TextureItem::Modifier(m) => {
                let owner = match &kind {
                    Some(k) => Owner::Pattern(k.clone()),
                    None => Owner::Other,
                };
                check_modifier(ctx, owner, m, item.span)?;
                mods.apply(m)
            }
            TextureItem::Transform(op) => own = own.then(&Transform::from_op(op)),
            TextureItem::UvMapping => uv_mapping = true,
            TextureItem::Pigment(_) | TextureItem::Normal(_) | TextureItem::Finish(_) => {
                return Err(syntax(
                    ctx,
                    item.span,
                    "a patterned texture has no pigment, normal or finish of its own: give them to the textures of its map".into(),
                    "in a patterned texture",
                ));
            }
        }
    }
    let Some(kind) = kind else {
        unreachable!("a patterned texture has a pattern")
    };
    if let Some((_, span)) = node {
        check_pattern(ctx, &mods, &kind, span)?;
    }
    let entries = match (entries, node) {
        (Some(e), _) => e,
        // A block pattern without a list: the default texture in every entry.
        (None, Some((n, _))) if n.list_len() > 0 => (0..n.list_len())
            .map(|i| (i as f32, default.clone()))
            .collect(),
        (None, Some((n, span))) => {
            let message = if *n == PatternNode::Average {
                "Average must have map."
            } else {
                "a patterned texture needs a texture_map (POV-Ray: \"Patterned texture must have texture_map.\")"
            };
            return Err(syntax(ctx, span, message.into(), "no texture_map"));
        }
        (None, None) => unreachable!("tiles always have entries"),
    };
    Ok(Texture {
        pattern: Some(Box::new(TexturePattern {
            pattern: mods.pattern(kind),
            transform: own,
            warps,
            entries,
        })),
        uv_mapping,
        ..Texture::default()
    })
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
    form: Option<DVec3>,
    metric: Option<f64>,
    offset: Option<f64>,
    solid: bool,
    control0: Option<f64>,
    control1: Option<f64>,
    size: Option<f64>,
    coords: Option<f64>,
    accuracy: Option<f64>,
    /// `interpolate` of a density file.
    interpolate: Option<f64>,
    exterior: Option<(f64, f64)>,
    interior: Option<(f64, f64)>,
    exponent: Option<f64>,
    /// The options of a pavement, as written.
    pavement: PavementOptions,
}

/// `number_of_sides`, `number_of_tiles`, `pattern`, `exterior`, `interior` of a
/// pavement (its `form` is the crackle one's first component).
#[derive(Default)]
struct PavementOptions {
    sides: Option<f64>,
    tiles: Option<f64>,
    pattern: Option<f64>,
    exterior: Option<f64>,
    interior: Option<f64>,
}

/// A float stored in one of POV-Ray's byte fields (`(unsigned char)Parse_Float()`).
fn byte(v: f64) -> u8 {
    (v as i32) as u8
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
                    // The exponent is a single-precision field kept across `poly_wave`s.
                    WaveNode::Poly(e) => Wave::Poly(match (e, self.wave) {
                        (Some(e), _) => single(e),
                        (None, Some(Wave::Poly(prev))) => prev,
                        (None, _) => 1.0,
                    }),
                })
            }
            PatternModifier::BrickSize(v) => self.brick_size = Some(v),
            PatternModifier::Mortar(v) => self.mortar = Some(single(v)),
            PatternModifier::AgateTurb(v) => self.agate_turb = Some(single(v)),
            PatternModifier::Form(v) => self.form = Some(v),
            PatternModifier::Metric(v) => self.metric = Some(v),
            PatternModifier::Offset(v) => self.offset = Some(v),
            PatternModifier::Solid => self.solid = true,
            PatternModifier::Control0(v) => self.control0 = Some(single(v)),
            PatternModifier::Control1(v) => self.control1 = Some(single(v)),
            PatternModifier::Size(v) => self.size = Some(v),
            PatternModifier::Coords(v) => self.coords = Some(v),
            PatternModifier::Accuracy(v) => self.accuracy = Some(single(v)),
            PatternModifier::Interpolate(v) => self.interpolate = Some(v),
            // Warps are placed by the pigment and normal builders, in order.
            PatternModifier::Warp(_) => {}
            PatternModifier::Exterior(k, f) => self.exterior = Some((k, f)),
            PatternModifier::Interior(k, f) => self.interior = Some((k, f)),
            PatternModifier::Exponent(e) => self.exponent = Some(e),
            PatternModifier::PavementExterior(v) => self.pavement.exterior = Some(v),
            PatternModifier::PavementInterior(v) => self.pavement.interior = Some(v),
            PatternModifier::NumberOfSides(v) => self.pavement.sides = Some(v),
            PatternModifier::NumberOfTiles(v) => self.pavement.tiles = Some(v),
            PatternModifier::PavementPattern(v) => self.pavement.pattern = Some(v),
        }
    }

    /// A pavement's options over `base`, checked as `Parse_Pattern` does at the end of
    /// the pattern (POV-Ray's error message when they are out of range).
    fn pavement(&self, base: Pavement) -> Result<Pavement, &'static str> {
        let o = &self.pavement;
        let pick = |v: Option<f64>, old: u8| v.map(byte).unwrap_or(old);
        Pavement {
            sides: pick(o.sides, base.sides),
            tiles: pick(o.tiles, base.tiles),
            pattern: pick(o.pattern, base.pattern),
            exterior: pick(o.exterior, base.exterior),
            interior: pick(o.interior, base.interior),
            form: pick(self.form.map(|f| f.x), base.form),
        }
        .finished()
    }

    /// The kind with the pattern-specific modifiers applied.
    fn specialise(&self, mut kind: PatternKind) -> PatternKind {
        match &mut kind {
            PatternKind::Brick { size, mortar } => {
                *size = self.brick_size.unwrap_or(*size);
                *mortar = self.mortar.unwrap_or(*mortar);
            }
            PatternKind::Agate { turb } => *turb = self.agate_turb.unwrap_or(*turb),
            PatternKind::DensityFile { interpolation, .. } => {
                *interpolation = self.interpolate.map(|v| v as i32).unwrap_or(*interpolation)
            }
            PatternKind::Quilted { c0, c1 } => {
                *c0 = self.control0.unwrap_or(*c0);
                *c1 = self.control1.unwrap_or(*c1);
            }
            PatternKind::Fractal(f) => {
                if let Some((k, v)) = self.exterior {
                    f.exterior = (k as u8, v);
                }
                if let Some((k, v)) = self.interior {
                    f.interior = (k as u8, v);
                }
                // Exponents 2 to 33 (POV-Ray warns and uses 2 for others); magnets have
                // none.
                if let Some(e) = self.exponent
                    && matches!(f.kind, FractalKind::Mandel | FractalKind::Julia(_))
                {
                    let e = e as i32;
                    f.exponent = if (2..=33).contains(&e) { e } else { 2 };
                }
            }
            PatternKind::Pavement(pv) => *pv = self.pavement(*pv).unwrap_or(*pv),
            PatternKind::Crackle(c) => {
                c.form = self.form.unwrap_or(c.form);
                c.metric = self.metric.unwrap_or(c.metric);
                c.offset = self.offset.unwrap_or(c.offset);
                c.solid |= self.solid;
            }
            _ => {}
        }
        kind
    }

    fn pattern(&self, kind: PatternKind) -> Pattern {
        let kind = self.specialise(kind);
        let mut p = Pattern::new(kind);
        p.turbulence = self.turbulence;
        p.frequency = self.frequency.unwrap_or(p.kind.default_frequency());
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
    let mut pattern_span = p.items.first().map(|i| i.span).unwrap_or_default();
    let mut map: Option<(&Vec<(f64, ColourValue)>, Span)> = None;
    let mut pigment_map: Option<(&Vec<(f64, PigmentNode)>, Span)> = None;
    let mut pigment_list: Option<&Vec<PigmentNode>> = None;
    let mut mods = Modifiers::default();
    // A block without a pattern changes the pattern there in place (POV-Ray's
    // `Parse_Pattern` on the existing pigment): its modifiers start from the pattern's.
    if let Pigment::Pattern(pp) = &pig
        && !p
            .items
            .iter()
            .any(|i| matches!(i.value, PigmentItem::Pattern(_)))
    {
        let old = &pp.pattern;
        mods.turbulence = old.turbulence;
        mods.frequency = Some(old.frequency);
        mods.phase = Some(old.phase);
        mods.wave = Some(old.wave);
        mods.noise_generator = old.noise_generator;
    }
    let mut own = Transform::IDENTITY;
    let mut warps = match &pig {
        Pigment::Pattern(pp) => pp.warps.clone(),
        Pigment::Solid(_) => Vec::new(),
    };
    for item in &p.items {
        if let PigmentItem::Modifier(PatternModifier::Warp(w)) = &item.value {
            *transform = transform.then(&own);
            own = Transform::IDENTITY;
            push_warp(&mut warps, transform, w);
            continue;
        }
        match &item.value {
            PigmentItem::Colour(c) => {
                solid = Some(Colour::from_channels(c.0));
                pattern = None;
            }
            PigmentItem::Pattern(n) => {
                pattern = Some(n);
                pattern_span = item.span;
                pigment_list = None;
            }
            PigmentItem::ColourMap(m) => {
                map = Some((m, item.span));
                pigment_map = None;
            }
            PigmentItem::PigmentMap(m) => {
                pigment_map = Some((m, item.span));
                map = None;
            }
            PigmentItem::PigmentList(l) => pigment_list = Some(l),
            PigmentItem::Modifier(m) => {
                let owner = match pattern {
                    Some(PatternNode::Crackle) => {
                        Owner::Pattern(PatternKind::Crackle(Crackle::default()))
                    }
                    Some(PatternNode::Quilted) => Owner::Quilted,
                    Some(PatternNode::DensityFile { .. }) => Owner::Density,
                    Some(PatternNode::Pavement) => {
                        Owner::Pattern(PatternKind::Pavement(Pavement::default()))
                    }
                    Some(
                        PatternNode::Mandel(_)
                        | PatternNode::Julia(..)
                        | PatternNode::Magnet { .. },
                    ) => Owner::Fractal,
                    // Without a pattern of its own the block changes the one there.
                    None => match &pig {
                        Pigment::Pattern(pp) => Owner::Pattern(pp.pattern.kind.clone()),
                        Pigment::Solid(_) => Owner::Other,
                    },
                    _ => Owner::Other,
                };
                check_modifier(ctx, owner, m, item.span)?;
                mods.apply(m)
            }
            // Recorded on the texture by the callers (`uses_uv_mapping`).
            PigmentItem::UvMapping => {}
            PigmentItem::Transform(op) => own = own.then(&Transform::from_op(op)),
        }
    }
    *transform = transform.then(&own);
    let Some(node) = pattern else {
        if let Some((_, span)) = map
            && !matches!(pig, Pigment::Pattern(_))
        {
            return Err(syntax(
                ctx,
                span,
                "a color_map needs a pattern such as gradient, bozo or marble".into(),
                "no pattern",
            ));
        }
        // A solid colour looks the same however it is moved or warped.
        return Ok(match (solid, pig) {
            (Some(c), _) => Pigment::Solid(c),
            // The pattern there with this block's modifiers, colour map and warps.
            (None, Pigment::Pattern(pp)) => {
                let PatternPigment {
                    pattern, colours, ..
                } = *pp;
                let colours = match (map, colours) {
                    (Some((entries, _)), PigmentColours::Map(_)) => {
                        PigmentColours::Map(colour_map(entries))
                    }
                    (_, c) => c,
                };
                check_pattern(ctx, &mods, &pattern.kind, pattern_span)?;
                Pigment::Pattern(Box::new(PatternPigment {
                    pattern: mods.pattern(pattern.kind),
                    colours,
                    transform: *transform,
                    warps,
                }))
            }
            (None, pig) => pig,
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
        // Square, triangular and cubic take their defaults from POV-Ray's cubic map: red,
        // green, blue, yellow, cyan, magenta.
        PatternNode::Square(c) => (
            PatternKind::Square,
            PigmentColours::List(list(c, &CUBIC_COLOURS[..4])),
        ),
        PatternNode::Triangular(c) => (
            PatternKind::Triangular,
            PigmentColours::List(list(c, &CUBIC_COLOURS)),
        ),
        PatternNode::Cubic(c) => (
            PatternKind::Cubic,
            PigmentColours::List(list(c, &CUBIC_COLOURS)),
        ),
        PatternNode::Brick(c) => (
            PatternKind::Brick {
                size: DVec3::new(8.0, 3.0, 4.5),
                mortar: 0.5,
            },
            PigmentColours::List(list(c, &[[0.5, 0.5, 0.5], [0.6, 0.15, 0.15]])),
        ),
        PatternNode::ImageMap(im) => {
            let img = build_image(ctx, im, false)?;
            (PatternKind::Image, PigmentColours::Image(Arc::new(img)))
        }
        PatternNode::Object { list: l, .. } => {
            let kind = pattern_kind(ctx, node)?;
            // `Parse_Pattern` refuses the maps with the object pattern.
            if let Some((_, span)) = map {
                return Err(syntax(
                    ctx,
                    span,
                    "Cannot use color_map with this pattern type.".into(),
                    "object pattern",
                ));
            }
            if let Some((_, span)) = pigment_map {
                return Err(syntax(
                    ctx,
                    span,
                    "Keyword 'pigment_map' cannot be used with this pigment type.".into(),
                    "object pattern",
                ));
            }
            let colours = match l {
                BlendList::Colours(c) => {
                    PigmentColours::List(list(c, &[[0.0, 0.0, 1.0], [0.0, 1.0, 0.0]]))
                }
                BlendList::Pigments(ps) => {
                    let mut entries = Vec::with_capacity(2);
                    for i in 0..2 {
                        let pig = match ps.get(i) {
                            Some(n) => {
                                let mut own = Transform::IDENTITY;
                                build_pigment(ctx, n, Pigment::default(), &mut own)?
                            }
                            None => Pigment::default(),
                        };
                        entries.push((i as f32, pig));
                    }
                    PigmentColours::Pigments(entries)
                }
                BlendList::Normals(_) | BlendList::Textures(_) => {
                    return Err(syntax(
                        ctx,
                        pattern_span,
                        "the object pattern of a pigment takes colours or pigments".into(),
                        "not a pigment list",
                    ));
                }
            };
            (kind, colours)
        }
        PatternNode::Average if pigment_map.is_none() => {
            return Err(syntax(
                ctx,
                pattern_span,
                "Average must have map.".into(),
                "no pigment_map",
            ));
        }
        PatternNode::Facets => {
            return Err(syntax(
                ctx,
                pattern_span,
                "facets can only be used in a normal".into(),
                "normal only",
            ));
        }
        other => {
            let kind = pattern_kind(ctx, other)?;
            check_pattern(ctx, &mods, &kind, pattern_span)?;
            let m = match map {
                Some((entries, _)) => colour_map(entries),
                // Chosen for the final pattern (`Post_Pigment`), after its modifiers.
                None => ColourMap::default_for(mods.specialise(kind.clone())),
            };
            (kind, PigmentColours::Map(m))
        }
    };
    // A pigment map or list in place of the colours.
    let sub = |node: &PigmentNode| -> Result<Pigment, Box<SyntaxError>> {
        let mut own = Transform::IDENTITY;
        build_pigment(ctx, node, Pigment::default(), &mut own)
    };
    let colours = match (colours, pigment_map, pigment_list) {
        (PigmentColours::Map(_), Some((entries, _)), _) => PigmentColours::Pigments(
            entries
                .iter()
                .map(|(v, n)| Ok((*v as f32, sub(n)?)))
                .collect::<Result<_, Box<SyntaxError>>>()?,
        ),
        (PigmentColours::List(defaults), None, Some(list)) => {
            // Entries not given are the default pigment (`Parse_Blend_List`).
            let mut entries = Vec::new();
            for i in 0..defaults.len() {
                let p = match list.get(i) {
                    Some(n) => sub(n)?,
                    None => Pigment::default(),
                };
                entries.push((i as f32, p));
            }
            PigmentColours::Pigments(entries)
        }
        (PigmentColours::List(_) | PigmentColours::Image(_), Some((_, span)), _) => {
            return Err(syntax(
                ctx,
                span,
                "a pigment_map cannot be used with checker, hexagon, brick, square, triangular, cubic or image_map".into(),
                "not allowed here",
            ));
        }
        (c, _, _) => c,
    };
    if let (Some((_, mspan)), PigmentColours::List(_) | PigmentColours::Image(_)) = (map, &colours)
    {
        return Err(syntax(
            ctx,
            mspan,
            "a color_map cannot be used with checker, hexagon, brick, square, triangular, cubic or image_map".into(),
            "not allowed here",
        ));
    }
    Ok(Pigment::Pattern(Box::new(PatternPigment {
        pattern: mods.pattern(kind),
        colours,
        transform: *transform,
        warps,
    })))
}

/// A `color_map`'s entries as the scene model keeps them.
fn colour_map(entries: &[(f64, ColourValue)]) -> ColourMap {
    ColourMap(
        entries
            .iter()
            .map(|(v, c)| MapEntry {
                value: *v as f32,
                colour: Colour::from_channels(c.0),
            })
            .collect(),
    )
}

/// Reads and decodes the image of an `image_map` or (`raw`, no gamma handling unless a
/// `gamma` is given) a `bump_map`.
pub(super) fn build_image(
    ctx: &BuildContext,
    im: &ImageMapNode,
    raw: bool,
) -> Result<ImageMap, Box<SyntaxError>> {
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
        gamma: im.gamma.map(|g| match g {
            Some(g) => FileGamma::Decode(g),
            None => FileGamma::Srgb,
        }),
        raw,
    };
    let mut image = decode_image(&bytes, &im.format, ctx.gamma, options).map_err(|e| {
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
    for op in &im.palette_ops {
        image
            .set_palette_channel(op.transmit, op.index, op.value as f32)
            .map_err(|e| syntax(ctx, op.span, e, "palette entry"))?;
    }
    // `repeat` and `offset` as `Parse_Image_Map` keeps them: the offset in texels,
    // negated.
    if let Some([u, v]) = im.repeat {
        image.repeat = (u, v);
    }
    if let Some([u, v]) = im.offset {
        image.offset = (u * -(image.width as f64), v * -(image.height as f64));
    }
    Ok(image)
}

pub(super) fn build_normal(
    ctx: &BuildContext,
    n: &NormalNode,
    prev: Option<Normal>,
) -> Result<Normal, Box<SyntaxError>> {
    let mut normal = prev.unwrap_or_else(|| Normal::new(NormalKind::Bumps));
    let mut mods = Modifiers::default();
    let mut own = Transform::IDENTITY;
    for item in &n.items {
        if let NormalItem::Modifier(PatternModifier::Warp(w)) = &item.value {
            normal.transform = normal.transform.then(&own);
            own = Transform::IDENTITY;
            push_warp(&mut normal.warps, &mut normal.transform, w);
            continue;
        }
        if let NormalItem::Modifier(m) = &item.value {
            let owner = match &normal.kind {
                NormalKind::Pattern(k) => Owner::Pattern(k.clone()),
                NormalKind::Quilted { .. } => Owner::Quilted,
                NormalKind::Facets(_) => Owner::Facets,
                _ => Owner::Other,
            };
            check_modifier(ctx, owner, m, item.span)?;
        }
        match &item.value {
            NormalItem::Pattern(k, amount) => {
                normal.kind = match k {
                    NormalPatternNode::Bumps => NormalKind::Bumps,
                    NormalPatternNode::Dents => NormalKind::Dents,
                    NormalPatternNode::Wrinkles => NormalKind::Wrinkles,
                    NormalPatternNode::Ripples => NormalKind::Ripples,
                    NormalPatternNode::Waves => NormalKind::Waves,
                    NormalPatternNode::Quilted => NormalKind::Quilted { c0: 1.0, c1: 1.0 },
                    NormalPatternNode::Facets => NormalKind::Facets(Facets::default()),
                    NormalPatternNode::BumpMap(im) => {
                        if let Some(a) = im.bump_size {
                            normal.amount = single(a);
                        }
                        NormalKind::BumpMap {
                            image: Arc::new(build_image(ctx, im, true)?),
                            use_index: im.use_index,
                        }
                    }
                    NormalPatternNode::Value(v) => NormalKind::Pattern(pattern_kind(ctx, v)?),
                };
                // The pattern keyword resets the wave form to the pattern's own.
                normal.wave = None;
                // Quilted and the block patterns start with frequency 0 (their raw value).
                let starts_at_zero = match &normal.kind {
                    NormalKind::Quilted { .. } => true,
                    NormalKind::Pattern(k) => {
                        k.is_block()
                            || matches!(
                                k,
                                PatternKind::ImagePattern { .. } | PatternKind::Object(_)
                            )
                    }
                    _ => false,
                };
                if starts_at_zero {
                    normal.frequency = 0.0;
                }
                // A block pattern starts without normals (`Parse_Blend_List` gives none
                // unless a list follows).
                if matches!(&normal.kind, NormalKind::Pattern(k) if k.is_block()) {
                    normal.map.clear();
                }
                if let Some(a) = amount {
                    normal.amount = single(*a);
                }
                // The object pattern's normals (`Parse_Blend_List` inside its braces): none
                // makes it a height field of its inside value.
                if let NormalPatternNode::Value(PatternNode::Object { list, .. }) = k {
                    normal.map.clear();
                    match list {
                        BlendList::Normals(l) => {
                            for (i, sub) in l.iter().enumerate() {
                                normal.map.push((i as f32, build_entry_normal(ctx, sub)?));
                            }
                            if normal.map.len() == 1 {
                                let fill = match &n.default {
                                    Some(d) => build_texture(ctx, d)?.normal,
                                    None => None,
                                };
                                normal.map.push((
                                    1.0,
                                    fill.unwrap_or_else(|| Normal::new(NormalKind::Bumps)),
                                ));
                            }
                        }
                        BlendList::Colours(c) if c.is_empty() => {}
                        _ => {
                            return Err(syntax(
                                ctx,
                                item.span,
                                "the object pattern of a normal takes normals".into(),
                                "not a normal list",
                            ));
                        }
                    }
                }
            }
            NormalItem::NormalMap(entries) => {
                // `Not_With` in `Parse_Pattern`: the block patterns take a list instead,
                // facets has no value to index a map with.
                let allowed = match &normal.kind {
                    NormalKind::Pattern(k) => !k.is_block() && !matches!(k, PatternKind::Object(_)),
                    NormalKind::Facets(_) => false,
                    _ => true,
                };
                if !allowed {
                    return Err(syntax(
                        ctx,
                        item.span,
                        "Keyword 'normal_map' cannot be used with this normal type.".into(),
                        "not allowed here",
                    ));
                }
                normal.map = entries
                    .iter()
                    .map(|(v, sub)| Ok((*v as f32, build_entry_normal(ctx, sub)?)))
                    .collect::<Result<_, Box<SyntaxError>>>()?;
            }
            NormalItem::NormalList(list) => {
                // `Parse_Blend_List`: entries at 0, 1, 2, ….
                let count = match &normal.kind {
                    NormalKind::Pattern(PatternKind::Hexagon) => 3,
                    NormalKind::Pattern(PatternKind::Square) => 4,
                    NormalKind::Pattern(PatternKind::Triangular | PatternKind::Cubic) => 6,
                    _ => 2,
                };
                // POV-Ray fills a short list with the default texture's normal; without
                // one it crashes in `Post_Tnormal` on the empty entry: an error here.
                let fill = match &n.default {
                    Some(d) => build_texture(ctx, d)?.normal,
                    None => None,
                };
                if list.len() < count && fill.is_none() {
                    return Err(syntax(
                        ctx,
                        item.span,
                        format!(
                            "this pattern needs a list of {count} normals, found {}",
                            list.len()
                        ),
                        "too few normals",
                    ));
                }
                let mut map = Vec::with_capacity(count);
                for i in 0..count.max(list.len()) {
                    let sub = match (list.get(i), &fill) {
                        (Some(sub), _) => build_entry_normal(ctx, sub)?,
                        (None, Some(f)) => f.clone(),
                        (None, None) => unreachable!("a short list has a default normal"),
                    };
                    map.push((i as f32, sub));
                }
                normal.map = map;
            }
            NormalItem::BumpSize(a) => normal.amount = single(*a),
            NormalItem::NoBumpScale => normal.no_bump_scale = true,
            NormalItem::SlopeMap(m) => {
                if matches!(&normal.kind, NormalKind::Pattern(PatternKind::Object(_))) {
                    return Err(syntax(
                        ctx,
                        item.span,
                        "Keyword 'slope_map' cannot be used with this normal type.".into(),
                        "not allowed here",
                    ));
                }
                normal.slope_map = m.iter().map(|(v, ps)| (*v as f32, *ps)).collect()
            }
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
    if mods.wave.is_some() {
        normal.wave = mods.wave;
    }
    if let Some(d) = mods.accuracy {
        normal.delta = d;
    }
    let pattern_span = n
        .items
        .iter()
        .rev()
        .find(|i| matches!(i.value, NormalItem::Pattern(..)))
        .map(|i| i.span)
        .unwrap_or_default();
    if let NormalKind::Pattern(k) = &normal.kind {
        check_pattern(ctx, &mods, k, pattern_span)?;
    }
    normal.kind = match std::mem::replace(&mut normal.kind, NormalKind::Bumps) {
        NormalKind::Pattern(k) => NormalKind::Pattern(mods.specialise(k)),
        NormalKind::Quilted { c0, c1 } => NormalKind::Quilted {
            c0: mods.control0.unwrap_or(c0),
            c1: mods.control1.unwrap_or(c1),
        },
        NormalKind::Facets(mut f) => {
            f.size = mods.size.unwrap_or(f.size);
            f.coords = mods.coords.unwrap_or(f.coords);
            f.metric = mods.metric.unwrap_or(f.metric);
            NormalKind::Facets(f)
        }
        k => k,
    };
    if matches!(&normal.kind, NormalKind::Pattern(PatternKind::Average)) && normal.map.is_empty() {
        return Err(syntax(
            ctx,
            n.items
                .iter()
                .rev()
                .find(|i| matches!(i.value, NormalItem::Pattern(..)))
                .map(|i| i.span)
                .unwrap_or_default(),
            "Average must have map.".into(),
            "no normal_map",
        ));
    }
    // `Post_Tnormal`: the normals of the map share the outer `no_bump_scale`.
    if normal.no_bump_scale {
        for (_, sub) in &mut normal.map {
            set_no_bump_scale(sub);
        }
    }
    normal.transform = normal.transform.then(&own);
    Ok(normal)
}

/// A normal of a map or list: it starts from the `#default` texture's normal, if any
/// (`Parse_Blend_Map` and `Parse_Blend_List` copy `Default_Texture->Tnormal`).
fn build_entry_normal(ctx: &BuildContext, n: &NormalNode) -> Result<Normal, Box<SyntaxError>> {
    let prev = match &n.default {
        Some(d) => build_texture(ctx, d)?.normal,
        None => None,
    };
    build_normal(ctx, n, prev)
}

/// Sets `no_bump_scale` on a normal and the normals of its map.
fn set_no_bump_scale(n: &mut Normal) {
    n.no_bump_scale = true;
    for (_, sub) in &mut n.map {
        set_no_bump_scale(sub);
    }
}

/// Adds a warp as POV-Ray's `Parse_Warp` does: to the front of the pattern's list, so the
/// front transform (`front`, every transform so far) becomes the entry after it.
fn push_warp(warps: &mut Vec<Warp>, front: &mut Transform, w: &WarpNode) {
    if front.matrix != glam::DMat4::IDENTITY {
        warps.insert(0, Warp::Transform(*front));
    }
    *front = Transform::IDENTITY;
    warps.insert(0, build_warp(w));
}

/// The scene warp of a `warp { }` node.
fn build_warp(w: &WarpNode) -> Warp {
    match *w {
        WarpNode::Turbulence {
            amount,
            octaves,
            omega,
            lambda,
        } => {
            let mut t = Turbulence {
                amount,
                ..Turbulence::default()
            };
            if let Some(o) = octaves {
                t.octaves = (o as i64).clamp(1, 10) as u32;
            }
            if let Some(o) = omega {
                t.omega = o;
            }
            if let Some(l) = lambda {
                t.lambda = l;
            }
            Warp::Turbulence(t)
        }
        WarpNode::Repeat {
            vector,
            offset,
            flip,
        } => {
            let axis = if vector.x != 0.0 {
                0
            } else if vector.y != 0.0 {
                1
            } else {
                2
            };
            let sign = |c: f64| if c != 0.0 { -1.0 } else { 1.0 };
            Warp::Repeat {
                axis,
                width: vector[axis],
                offset,
                flip: DVec3::new(sign(flip.x), sign(flip.y), sign(flip.z)),
            }
        }
        WarpNode::BlackHole {
            centre,
            radius,
            strength,
            falloff,
            inverse,
            kind,
            repeat,
            turbulence,
        } => {
            let mut b = BlackHole {
                centre,
                radius,
                strength,
                falloff,
                inverted: inverse,
                kind: kind as i32,
                repeat: None,
                uncertainty: turbulence,
            };
            if let Some(mut rv) = repeat {
                // POV-Ray's `Check_BH_Parameters`: the centre at least a radius in, the
                // repeat at least the hole's extent; components below epsilon do not
                // repeat.
                let u = turbulence.unwrap_or(DVec3::ZERO);
                for i in 0..3 {
                    if rv[i] > 0.0 {
                        if b.centre[i] < radius {
                            b.centre[i] = radius;
                        }
                        if rv[i] < b.centre[i] + radius + u[i] {
                            rv[i] = b.centre[i] + radius + u[i];
                        }
                        if rv[i] < 1e-10 {
                            rv[i] = 0.0;
                        }
                    }
                }
                b.repeat = Some(rv);
            } else {
                // The jitter only moves repeated holes.
                b.uncertainty = None;
            }
            Warp::BlackHole(b)
        }
        WarpNode::Mapping {
            kind,
            orientation,
            dist_exp,
            major_radius,
        } => match kind {
            MappingWarp::Cylindrical => Warp::Cylindrical {
                orientation,
                dist_exp,
            },
            MappingWarp::Spherical => Warp::Spherical {
                orientation,
                dist_exp,
            },
            MappingWarp::Toroidal => Warp::Toroidal {
                orientation,
                dist_exp,
                major_radius,
            },
        },
        WarpNode::Planar {
            orientation,
            offset,
        } => Warp::Planar {
            orientation,
            offset,
        },
        WarpNode::Cubic => Warp::Cubic,
    }
}

/// What a pattern-specific modifier is applied to.
#[derive(Clone)]
enum Owner {
    Pattern(PatternKind),
    Quilted,
    Facets,
    Density,
    Fractal,
    Other,
}

/// POV-Ray's `Only_In` / `Not_With` errors of `Parse_Pattern`: a pattern-specific
/// modifier after another pattern (`solid` in a bozo, `control0` in a wood, …).
fn check_modifier(
    ctx: &BuildContext,
    owner: Owner,
    m: &PatternModifier,
    span: Span,
) -> Result<(), Box<SyntaxError>> {
    let kind = match &owner {
        Owner::Pattern(k) => Some(k),
        _ => None,
    };
    let crackle = matches!(kind, Some(PatternKind::Crackle(_)));
    let quilted =
        matches!(owner, Owner::Quilted) || matches!(kind, Some(PatternKind::Quilted { .. }));
    let facets = matches!(owner, Owner::Facets);
    let pavement = matches!(kind, Some(PatternKind::Pavement(_)));
    let fractal = matches!(owner, Owner::Fractal) || matches!(kind, Some(PatternKind::Fractal(_)));
    if let PatternModifier::PavementExterior(_) | PatternModifier::PavementInterior(_) = m
        && !pavement
    {
        let word = if matches!(m, PatternModifier::PavementExterior(_)) {
            "exterior"
        } else {
            "interior"
        };
        let message = if fractal {
            format!("a fractal pattern's `{word}` takes a type and a factor: `{word} TYPE, FACTOR`")
        } else {
            format!("`{word}` can only be used with mandel, julia, magnet or pavement")
        };
        return Err(syntax(ctx, span, message, "not for this pattern"));
    }
    let (word, ok, owners) = match m {
        PatternModifier::Form(_) => ("form", crackle || pavement, "crackle or pavement"),
        PatternModifier::NumberOfSides(_) => ("number_of_sides", pavement, "pavement"),
        PatternModifier::NumberOfTiles(_) => ("number_of_tiles", pavement, "pavement"),
        PatternModifier::PavementPattern(_) => ("pattern", pavement, "pavement"),
        PatternModifier::Offset(_) => ("offset", crackle, "crackle"),
        PatternModifier::Solid => ("solid", crackle, "crackle"),
        PatternModifier::Metric(_) => ("metric", crackle || facets, "facets or crackle"),
        PatternModifier::Control0(_) => ("control0", quilted, "quilted"),
        PatternModifier::Control1(_) => ("control1", quilted, "quilted"),
        PatternModifier::Size(_) => ("size", facets, "facets"),
        PatternModifier::Coords(_) => ("coords", facets, "facets"),
        PatternModifier::Interpolate(_) => (
            "interpolate",
            matches!(owner, Owner::Density)
                || matches!(kind, Some(PatternKind::DensityFile { .. })),
            "density_file",
        ),
        _ => return Ok(()),
    };
    if ok {
        return Ok(());
    }
    Err(syntax(
        ctx,
        span,
        format!("`{word}` can only be used with {owners}"),
        "not for this pattern",
    ))
}

/// POV-Ray's errors for a pavement's options out of range, at the pattern's `span`.
fn check_pattern(
    ctx: &BuildContext,
    mods: &Modifiers,
    kind: &PatternKind,
    span: Span,
) -> Result<(), Box<SyntaxError>> {
    if let PatternKind::Pavement(pv) = kind
        && let Err(message) = mods.pavement(*pv)
    {
        return Err(syntax(ctx, span, message.into(), "pavement options"));
    }
    Ok(())
}

/// The colours of POV-Ray's `Cubic_Entries`, the defaults of square, triangular and cubic.
const CUBIC_COLOURS: [[f32; 3]; 6] = [
    [1.0, 0.0, 0.0],
    [0.0, 1.0, 0.0],
    [0.0, 0.0, 1.0],
    [1.0, 1.0, 0.0],
    [0.0, 1.0, 1.0],
    [1.0, 0.0, 1.0],
];

/// A fractal's iteration count (`(int)Parse_Float()`; negative counts iterate none).
fn iterations(n: f64) -> u32 {
    n.max(0.0).min(u32::MAX as f64) as u32
}

/// [`value_kind`], with the pigment of a `pigment_pattern` built.
fn pattern_kind(ctx: &BuildContext, node: &PatternNode) -> Result<PatternKind, Box<SyntaxError>> {
    if let PatternNode::PigmentPattern(p) = node {
        let mut own = Transform::IDENTITY;
        let pig = build_pigment(ctx, p, Pigment::default(), &mut own)?;
        return Ok(PatternKind::PigmentPattern(Arc::new(pig)));
    }
    if let PatternNode::DensityFile { file, file_span } = node {
        let bytes = ctx.files.read(file).map_err(|e| {
            syntax(
                ctx,
                *file_span,
                format!("Cannot read media density file \"{file}\": {e}"),
                "density file",
            )
        })?;
        let data = DensityData::parse(&bytes)
            .map_err(|e| syntax(ctx, *file_span, format!("{e}: \"{file}\""), "density file"))?;
        return Ok(PatternKind::DensityFile {
            data: Arc::new(data),
            interpolation: 0,
        });
    }
    if let PatternNode::Object { object, .. } = node {
        let built = super::object::geometry(ctx, (**object).clone())?;
        return Ok(PatternKind::Object(ObjectPattern(Arc::new(built))));
    }
    if let PatternNode::ImagePattern(im) = node {
        return Ok(PatternKind::ImagePattern {
            image: Arc::new(build_image(ctx, im, true)?),
            alpha: im.use_alpha,
        });
    }
    Ok(value_kind(node))
}

/// The pattern of a value-pattern node (any but the block patterns, image maps and
/// facets), with its defaults.
fn value_kind(node: &PatternNode) -> PatternKind {
    match node {
        PatternNode::Bozo => PatternKind::Bozo,
        PatternNode::Spotted => PatternKind::Spotted,
        PatternNode::Granite => PatternKind::Granite,
        PatternNode::Marble => PatternKind::Marble,
        PatternNode::Agate => PatternKind::Agate { turb: 1.0 },
        // POV-Ray normalises the gradient vector.
        PatternNode::Gradient(v) => PatternKind::Gradient(*v / v.length()),
        PatternNode::Bumps => PatternKind::Bumps,
        PatternNode::Dents => PatternKind::Dents,
        PatternNode::Wrinkles => PatternKind::Wrinkles,
        PatternNode::Wood => PatternKind::Wood,
        PatternNode::Spiral1(arms) => PatternKind::Spiral1 { arms: *arms },
        PatternNode::Spiral2(arms) => PatternKind::Spiral2 { arms: *arms },
        PatternNode::Onion => PatternKind::Onion,
        PatternNode::Leopard => PatternKind::Leopard,
        PatternNode::Radial => PatternKind::Radial,
        PatternNode::Planar => PatternKind::Planar,
        PatternNode::Spherical => PatternKind::Spherical,
        PatternNode::Cylindrical => PatternKind::Cylindrical,
        PatternNode::Boxed => PatternKind::Boxed,
        PatternNode::Quilted => PatternKind::Quilted { c0: 1.0, c1: 1.0 },
        PatternNode::Crackle => PatternKind::Crackle(Crackle::default()),
        PatternNode::Cells => PatternKind::Cells,
        PatternNode::Ripples => PatternKind::Ripples,
        PatternNode::Waves => PatternKind::Waves,
        PatternNode::Tiling(n) => PatternKind::Tiling(*n),
        PatternNode::Pavement => PatternKind::Pavement(Pavement::default()),
        PatternNode::Average => PatternKind::Average,
        PatternNode::Slope(s) => PatternKind::Slope(*s),
        PatternNode::Aoi => PatternKind::Aoi,
        PatternNode::Function(f) => PatternKind::Function(f.clone()),
        PatternNode::PigmentPattern(_) => unreachable!("built by pattern_kind"),
        PatternNode::Mandel(n) => {
            PatternKind::Fractal(Fractal::new(FractalKind::Mandel, iterations(*n)))
        }
        PatternNode::Julia(c, n) => {
            PatternKind::Fractal(Fractal::new(FractalKind::Julia(*c), iterations(*n)))
        }
        PatternNode::Magnet {
            kind,
            julia,
            iterations: n,
        } => {
            let k = match (*kind == 2.0, julia) {
                (false, None) => FractalKind::Magnet1Mandel,
                (false, Some(c)) => FractalKind::Magnet1Julia(*c),
                (true, None) => FractalKind::Magnet2Mandel,
                (true, Some(c)) => FractalKind::Magnet2Julia(*c),
            };
            PatternKind::Fractal(Fractal::new(k, iterations(*n)))
        }
        PatternNode::Checker(_) => PatternKind::Checker,
        PatternNode::Square(_) => PatternKind::Square,
        PatternNode::Triangular(_) => PatternKind::Triangular,
        PatternNode::Cubic(_) => PatternKind::Cubic,
        PatternNode::Hexagon(_) => PatternKind::Hexagon,
        // POV-Ray's brick default mortar is 0.5 less twice its epsilon; the tolerance is
        // part of `brick`.
        PatternNode::Brick(_) => PatternKind::Brick {
            size: DVec3::new(8.0, 3.0, 4.5),
            mortar: 0.5,
        },
        PatternNode::ImageMap(_)
        | PatternNode::ImagePattern(_)
        | PatternNode::Object { .. }
        | PatternNode::DensityFile { .. }
        | PatternNode::Facets => {
            unreachable!("not a value pattern")
        }
    }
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
            FinishItem::Crand(v) => fin.crand = v as f32,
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
