//! `light_source { }` and `light_group { }`, with POV-Ray's defaults and order rules
//! (`Parse_Light_Source`, `Parse_Light_Group` in parse.cpp).

use super::*;
use glam::DVec3;

/// POV-Ray's `M_PI_180` (degrees to radians), as its headers spell it.
const M_PI_180: f64 = 0.017_453_292_519_943_295;

/// The most lights an area light may have (its grid is kept for each shadow test).
const MAX_AREA_LIGHTS: i64 = 1 << 20;

/// A point light at `location` with colour `colour` and POV-Ray's defaults
/// (`LightSource::LightSource` in point.cpp).
fn point_light(location: DVec3, colour: ColourValue) -> LightSourceNode {
    LightSourceNode {
        location,
        colour,
        kind: LightKind::Point,
        parallel: false,
        point_at: DVec3::Z,
        radius: 0.0,
        falloff: 0.0,
        tightness: 0.0,
        area: None,
        jitter: false,
        adaptive: 100,
        circular: false,
        orient: false,
        area_illumination: false,
        media_interaction: true,
        media_attenuation: false,
        fade_distance: None,
        fade_power: None,
        shadowless: false,
        looks_like: None,
        projected_through: None,
        transforms: Vec::new(),
    }
}

impl<'a> Parser<'a> {
    pub(super) fn parse_light(&mut self) -> PResult<LightSourceNode> {
        self.expect_punct('{', "after `light_source`")?;
        let mut light = match self.leading_identifier(|v| matches!(v, Value::Light(_)))? {
            Some(Value::Light(l)) => *l,
            _ => {
                let location = self.parse_vector()?;
                self.eat_punct(',')?;
                // POV-Ray reads the colour right after the location; any colour
                // expression (`1`, `<1, 0.5, 0>`, `White * 2`) is one.
                let colour = match self.peek()?.kind {
                    TokenKind::Number(_) | TokenKind::Punct('<' | '(' | '-' | '+') => {
                        self.parse_colour()?
                    }
                    _ => ColourValue::rgb(1.0, 1.0, 1.0),
                };
                point_light(location, colour)
            }
        };
        loop {
            let Some(word) = self.peek_ident()? else {
                self.close_or_expected("light_source", || expected(Role::LightItem))?;
                break;
            };
            let t = *self.peek()?;
            // `point_at`, `tightness`, `radius` and `falloff` only follow `spotlight`,
            // `cylinder` (or, for `point_at`, `parallel`): POV-Ray `Not_With`.
            let beam = matches!(light.kind, LightKind::Spot | LightKind::Cylinder);
            let not_with = |p: &Self, w: &str| {
                p.error(
                    t.span,
                    format!("keyword `{w}` cannot be used with a standard light source"),
                    "needs `spotlight` or `cylinder` first",
                )
            };
            match word {
                w if COLOUR_WORDS.contains(&w) || self.is_numeric_symbol(w) => {
                    light.colour = self.parse_colour()?
                }
                "fade_distance" => {
                    self.next()?;
                    light.fade_distance = Some(self.parse_float()?);
                }
                "fade_power" => {
                    self.next()?;
                    light.fade_power = Some(self.parse_float()?);
                }
                // `shadowless` is POV-Ray's fill light type: it replaces a spotlight or
                // cylinder before it, and one after it replaces it.
                "shadowless" => {
                    self.next()?;
                    light.shadowless = true;
                    light.kind = LightKind::Point;
                }
                "spotlight" => {
                    self.next()?;
                    light.shadowless = false;
                    light.kind = LightKind::Spot;
                    light.radius = (30.0 * M_PI_180).cos();
                    light.falloff = (45.0 * M_PI_180).cos();
                    light.tightness = 0.0;
                }
                "cylinder" => {
                    self.next()?;
                    light.shadowless = false;
                    light.kind = LightKind::Cylinder;
                    light.radius = 0.75;
                    light.falloff = 1.0;
                    light.tightness = 0.0;
                    light.parallel = true;
                }
                "parallel" => {
                    self.next()?;
                    light.parallel = true;
                }
                "point_at" => {
                    if !(beam || light.parallel) {
                        return Err(not_with(self, "point_at"));
                    }
                    self.next()?;
                    light.point_at = self.parse_vector()?;
                }
                "tightness" | "radius" | "falloff" => {
                    if !beam {
                        return Err(not_with(self, word));
                    }
                    self.next()?;
                    let v = self.parse_float()?;
                    // A spotlight keeps the cosines of its angles.
                    let angle = |v: f64| match light.kind {
                        LightKind::Spot => (v * M_PI_180).cos(),
                        _ => v,
                    };
                    match word {
                        "tightness" => light.tightness = v,
                        "radius" => light.radius = angle(v),
                        _ => light.falloff = angle(v),
                    }
                }
                "area_light" => {
                    self.next()?;
                    let axis1 = self.parse_vector()?;
                    self.eat_punct(',')?;
                    let axis2 = self.parse_vector()?;
                    self.eat_punct(',')?;
                    let size1 = self.area_size()?;
                    self.eat_punct(',')?;
                    let size2 = self.area_size()?;
                    // Each shadow test keeps the grid's colours: a grid past this many
                    // lights would exhaust memory rather than render.
                    if size1 as i64 * size2 as i64 > MAX_AREA_LIGHTS {
                        return Err(self.error(
                            t.span.to(self.last_span),
                            format!(
                                "an area light of {size1}×{size2} lights is more than povrs renders (at most {MAX_AREA_LIGHTS} lights)"
                            ),
                            "too many lights",
                        ));
                    }
                    light.area = Some(AreaLightNode {
                        axis1,
                        axis2,
                        size1,
                        size2,
                    });
                }
                "jitter" => {
                    self.next()?;
                    light.jitter = true;
                }
                "adaptive" => {
                    self.next()?;
                    light.adaptive =
                        self.parse_float()?.clamp(i32::MIN as f64, i32::MAX as f64) as i32;
                }
                "orient" | "circular" | "area_illumination" => {
                    self.next()?;
                    match word {
                        "orient" => light.orient = true,
                        "circular" => light.circular = true,
                        _ => light.area_illumination = self.allow_float(1.0)? > 0.0,
                    }
                    if light.area.is_none() {
                        self.warn(t.span, format!("`{word}` only affects area_light"));
                    }
                }
                "media_interaction" => {
                    self.next()?;
                    light.media_interaction = self.allow_float(1.0)? > 0.0;
                }
                "media_attenuation" => {
                    self.next()?;
                    light.media_attenuation = self.allow_float(1.0)? > 0.0;
                }
                "looks_like" | "projected_through" => {
                    self.next()?;
                    let taken = match word {
                        "looks_like" => light.looks_like.is_some(),
                        _ => light.projected_through.is_some(),
                    };
                    if taken {
                        return Err(self.error(
                            t.span,
                            format!("only one `{word}` is allowed per light_source"),
                            "a second one",
                        ));
                    }
                    self.expect_punct_with('{', || format!("after `{word}`"))?;
                    let (object, own) = self.parse_object_body_split(word)?;
                    let placed = LightObject {
                        object: Box::new(object),
                        own_modifiers: own,
                        after_transforms: light.transforms.len(),
                    };
                    match word {
                        "looks_like" => light.looks_like = Some(placed),
                        _ => light.projected_through = Some(placed),
                    }
                }
                w => match self.parse_transform(w)? {
                    Some(op) => light.transforms.push(op),
                    None => {
                        let t = *self.peek()?;
                        return Err(
                            self.expected(t, &format!("{} or `}}`", expected(Role::LightItem)))
                        );
                    }
                },
            }
        }
        // POV-Ray checks a circular area light once the block is read.
        if light.circular
            && let Some(a) = light.area
            && (a.size1 <= 1 || a.size2 <= 1)
        {
            return Err(self.error(
                self.last_span,
                "circular area light must have more than 1 point per axis",
                "in this light_source",
            ));
        }
        Ok(light)
    }

    /// One of an area light's sizes: `(int)` of a float, which must be at least 1
    /// (POV-Ray stops at 0 with "Area size must be greater than zero.").
    fn area_size(&mut self) -> PResult<i32> {
        let start = self.peek()?.span;
        let v = self.parse_float()?;
        let n = v.trunc();
        if n < 1.0 {
            return Err(self.error(
                start.to(self.last_span),
                format!("area light size must be greater than zero, not {n}"),
                "at least 1",
            ));
        }
        Ok(n.min(i32::MAX as f64) as i32)
    }

    /// `light_group { objects and light sources… modifiers }` (POV-Ray
    /// `Parse_Light_Group`): only transforms and `global_lights` follow the contents.
    pub(super) fn parse_light_group(&mut self) -> PResult<ObjectNode> {
        self.expect_punct('{', "after `light_group`")?;
        let mut children = Vec::new();
        let mut lights = Vec::new();
        while let Some(w) = self.peek_ident()? {
            if w == "light_source" {
                self.next()?;
                lights.push(self.parse_light()?);
            } else if object_word(w) {
                let t = self.next()?;
                children.push(self.parse_object_after(t)?);
            } else {
                break;
            }
        }
        let mut global_lights = false;
        let mut modifiers = Vec::new();
        loop {
            let Some(word) = self.peek_ident()? else {
                self.close_or_expected("light_group", || {
                    "an object, a light_source, a transform or `global_lights`".to_string()
                })?;
                break;
            };
            let start = self.peek()?.span;
            if word == "global_lights" {
                self.next()?;
                global_lights = self.allow_float(1.0)? > 0.5;
                continue;
            }
            match self.parse_transform(word)? {
                Some(op) => modifiers.push(Spanned::new(
                    ObjectModifier::Transform(op),
                    start.to(self.last_span),
                )),
                None => {
                    // POV-Ray stops with "No matching } in light_group".
                    let t = *self.peek()?;
                    return Err(self.error(
                        t.span,
                        format!(
                            "`{word}` cannot follow the contents of a light_group: only \
                             transforms and `global_lights` can (expected `}}`)"
                        ),
                        "not a light_group modifier",
                    ));
                }
            }
        }
        Ok(ObjectNode {
            shape: ShapeNode::LightGroup(std::sync::Arc::new(LightGroupNode {
                children,
                lights,
                global_lights,
            })),
            modifiers,
            default_texture: None,
            linked_default: None,
        })
    }
}
