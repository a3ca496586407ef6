//! `sky_sphere { }`, `fog { }` and `rainbow { }` (POV-Ray's `Parse_Skysphere`,
//! `Parse_Fog` and `Parse_Rainbow` in parstxtr.cpp).

use super::*;
use crate::scene::transform::Transform;

impl<'a> Parser<'a> {
    /// `sky_sphere { [S] pigment { } … emission C transforms }`: a declared sky sphere
    /// first is copied and added to; at least one pigment (`Parse_Skysphere`).
    pub(super) fn parse_sky_sphere(&mut self, start: Span) -> PResult<SkySphereNode> {
        self.expect_punct('{', "after `sky_sphere`")?;
        let mut sky = match self.leading_identifier(|v| matches!(v, Value::SkySphere(_)))? {
            Some(Value::SkySphere(s)) => s,
            _ => SkySphereNode::default(),
        };
        loop {
            let t = *self.peek()?;
            let Some(word) = self.peek_ident()? else {
                self.close_or_expected("sky_sphere", || expected(Role::SkySphereItem))?;
                break;
            };
            match word {
                "pigment" => {
                    self.next()?;
                    let p = self.parse_pigment()?;
                    sky.pigments
                        .push(Spanned::new(p, t.span.to(self.last_span)));
                }
                "emission" => {
                    self.next()?;
                    let c = self.parse_colour()?.0;
                    sky.emission = Some([c[0], c[1], c[2]]);
                }
                w => match self.parse_transform(w)? {
                    Some(op) => sky.transforms.push(op),
                    None => {
                        let t = *self.peek()?;
                        return Err(
                            self.expected(t, &format!("{} or `}}`", expected(Role::SkySphereItem)))
                        );
                    }
                },
            }
        }
        if sky.pigments.is_empty() {
            // POV-Ray: "Empty sky_sphere statement."
            return Err(self.error(
                start.to(self.last_span),
                "a sky_sphere needs at least one pigment",
                "empty sky_sphere",
            ));
        }
        Ok(sky)
    }

    /// `fog { [F] items }` (`Parse_Fog`): transforms turn the `up` vector as they come;
    /// a translation only warns; a bare float is the distance, with a warning.
    pub(super) fn parse_fog(&mut self) -> PResult<FogNode> {
        self.expect_punct('{', "after `fog`")?;
        let mut fog = match self.leading_identifier(|v| matches!(v, Value::Fog(_)))? {
            Some(Value::Fog(f)) => f,
            _ => FogNode::default(),
        };
        loop {
            let t = *self.peek()?;
            if let TokenKind::Number(_) | TokenKind::Punct('(' | '-' | '+') = t.kind {
                fog.distance = self.parse_float()?;
                self.warn(
                    t.span.to(self.last_span),
                    "should use the `distance` keyword",
                );
                continue;
            }
            let Some(word) = self.peek_ident()? else {
                self.close_or_expected("fog", || expected(Role::FogItem))?;
                return Ok(fog);
            };
            match word {
                w if COLOUR_WORDS.contains(&w)
                    || self.symbol_is(w, |v| matches!(v, Value::Num(n) if n.n > 1)) =>
                {
                    fog.colour = self.parse_colour()?
                }
                w if self.is_float_symbol(w) => {
                    fog.distance = self.parse_float()?;
                    self.warn(
                        t.span.to(self.last_span),
                        "should use the `distance` keyword",
                    );
                }
                "distance" => {
                    self.next()?;
                    fog.distance = self.parse_float()?;
                }
                "fog_type" => {
                    self.next()?;
                    let v = self.parse_float()?;
                    fog.fog_type = v.clamp(i32::MIN as f64, i32::MAX as f64) as i64;
                    if !(1..=2).contains(&fog.fog_type) {
                        self.warn(t.span.to(self.last_span), "unknown fog type");
                    }
                }
                "fog_alt" => {
                    self.next()?;
                    fog.alt = self.parse_float()?;
                }
                "fog_offset" => {
                    self.next()?;
                    fog.offset = self.parse_float()?;
                }
                "turb_depth" => {
                    self.next()?;
                    fog.turb_depth = self.parse_float()?;
                }
                "up" => {
                    self.next()?;
                    fog.up = self.parse_vector()?;
                }
                "turbulence" => {
                    self.next()?;
                    turb(&mut fog).amount = self.parse_vector()?;
                }
                "octaves" => {
                    self.next()?;
                    let v = self.parse_float()?;
                    turb(&mut fog).octaves = (v.clamp(-1e9, 1e9) as i64).clamp(1, 10);
                }
                "omega" => {
                    self.next()?;
                    turb(&mut fog).omega = self.parse_float()?;
                }
                "lambda" => {
                    self.next()?;
                    turb(&mut fog).lambda = self.parse_float()?;
                }
                "translate" => {
                    self.next()?;
                    self.parse_vector()?;
                    self.warn(
                        t.span.to(self.last_span),
                        "a fog's up vector can't be translated",
                    );
                }
                w => match self.parse_transform(w)? {
                    // The up vector is turned as a direction (`MTransDirection`).
                    Some(op) => fog.up = Transform::from_op(&op).vector(fog.up),
                    None => {
                        let t = *self.peek()?;
                        return Err(
                            self.expected(t, &format!("{} or `}}`", expected(Role::FogItem)))
                        );
                    }
                },
            }
        }
    }

    /// `rainbow { [R] items }` (`Parse_Rainbow`): the angles are checked as they are read,
    /// the vectors once the block is closed.
    pub(super) fn parse_rainbow(&mut self, start: Span) -> PResult<RainbowNode> {
        self.expect_punct('{', "after `rainbow`")?;
        let mut rainbow = match self.leading_identifier(|v| matches!(v, Value::Rainbow(_)))? {
            Some(Value::Rainbow(r)) => r,
            _ => RainbowNode::default(),
        };
        loop {
            let Some(word) = self.peek_ident()? else {
                self.close_or_expected("rainbow", || expected(Role::RainbowItem))?;
                break;
            };
            match word {
                "angle" | "width" | "distance" | "jitter" => {
                    self.next()?;
                    let v = self.parse_float()?;
                    match word {
                        "angle" => rainbow.angle = v,
                        "width" => rainbow.width = v,
                        "distance" => rainbow.distance = v,
                        _ => rainbow.jitter = v,
                    }
                }
                "direction" | "up" => {
                    self.next()?;
                    let v = self.parse_vector()?;
                    if word == "up" {
                        rainbow.up = v;
                    } else {
                        rainbow.direction = v;
                    }
                }
                "color_map" | "colour_map" => {
                    self.next()?;
                    rainbow.colour_map = Some(self.parse_colour_map()?);
                }
                "falloff_angle" | "arc_angle" => {
                    self.next()?;
                    let at = self.peek()?.span;
                    let v = self.parse_float()?;
                    if !(0.0..=360.0).contains(&v) {
                        let name = word.trim_end_matches("_angle");
                        return Err(self.error(
                            at.to(self.last_span),
                            format!(
                                "a rainbow's {name} angle must be from 0 to 360 degrees, found {v}"
                            ),
                            "out of range",
                        ));
                    }
                    if word == "arc_angle" {
                        rainbow.arc_angle = Some(v);
                    } else {
                        rainbow.falloff_angle = Some(v);
                    }
                }
                _ => {
                    let t = *self.peek()?;
                    return Err(
                        self.expected(t, &format!("{} or `}}`", expected(Role::RainbowItem)))
                    );
                }
            }
        }
        let span = start.to(self.last_span);
        // The checks POV-Ray makes once the block is read: the angles as it stores them
        // (half angles in radians; an angle not given keeps the raw default 180).
        let (arc, falloff) = rainbow.arc_and_falloff();
        if arc < falloff {
            return Err(self.error(
                span,
                format!(
                    "a rainbow's arc_angle ({}) is smaller than its falloff_angle ({})",
                    rainbow.arc_angle.unwrap_or(360.0),
                    rainbow.falloff_angle.unwrap_or(360.0)
                ),
                "arc smaller than falloff",
            ));
        }
        let d = rainbow.direction;
        if d.dot(d).abs() < 1e-10 {
            return Err(self.error(
                span,
                "a rainbow needs a nonzero `direction` vector",
                "zero direction",
            ));
        }
        let u = rainbow.up;
        if u.dot(u).abs() < 1e-10 {
            return Err(self.error(span, "a rainbow's `up` vector is zero", "zero up vector"));
        }
        if (1.0 - u.normalize().dot(d.normalize()).abs()).abs() < 1e-10 {
            return Err(self.error(
                span,
                "a rainbow's `up` and `direction` vectors are parallel",
                "parallel vectors",
            ));
        }
        Ok(rainbow)
    }
}

/// The turbulence of `fog`, created with its defaults when first needed.
fn turb(fog: &mut FogNode) -> &mut FogTurbulence {
    fog.turbulence.get_or_insert_with(FogTurbulence::default)
}
