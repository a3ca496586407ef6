//! `texture`, `pigment` and `finish` blocks.

use super::*;

impl<'a> Parser<'a> {
    pub(super) fn parse_texture(&mut self) -> PResult<TextureNode> {
        self.expect_punct('{', "after `texture`")?;
        let mut tex = TextureNode::default();
        let start = self.peek()?.span;
        if let Some(Value::Texture(layers)) =
            self.leading_identifier(|v| matches!(v, Value::Texture(_)))?
        {
            if layers.len() > 1 {
                return Err(self.error(
                    start.to(self.last_span),
                    format!(
                        "this texture has {} layers: layered `texture` is a POV-Ray feature that povrs does not support yet",
                        layers.len()
                    ),
                    "layered texture",
                ));
            }
            tex = layers.into_iter().next().unwrap_or_default();
        }
        loop {
            let t = self.peek()?;
            let Some(word) = self.peek_ident()? else {
                self.close_or_expected("texture", || expected(Role::TextureItem))?;
                return Ok(tex);
            };
            let item = match word {
                "pigment" => {
                    self.next()?;
                    TextureItem::Pigment(self.parse_pigment()?)
                }
                "finish" => {
                    self.next()?;
                    TextureItem::Finish(self.parse_finish()?)
                }
                "normal" => {
                    self.next()?;
                    TextureItem::Normal(self.parse_normal()?)
                }
                "uv_mapping" => {
                    self.next()?;
                    TextureItem::UvMapping
                }
                w => match self.parse_transform(w)? {
                    Some(op) => TextureItem::Transform(op),
                    None => {
                        return Err(
                            self.expected(t, &format!("{} or `}}`", expected(Role::TextureItem)))
                        );
                    }
                },
            };
            tex.items
                .push(Spanned::new(item, t.span.to(self.last_span)));
        }
    }

    pub(super) fn parse_pigment(&mut self) -> PResult<PigmentNode> {
        self.expect_punct('{', "after `pigment`")?;
        self.parse_pigment_body()
    }

    /// The inside of `pigment { … }` after its `{`, up to and with its `}`.
    pub(super) fn parse_pigment_body(&mut self) -> PResult<PigmentNode> {
        self.parse_pigment_items('}')
    }

    /// Pigment items up to and with `close` (`}` for a block, `]` for a pigment map
    /// entry, which holds a pigment's body without braces).
    fn parse_pigment_items(&mut self, close: char) -> PResult<PigmentNode> {
        let mut pig = PigmentNode::default();
        if let Some(Value::Pigment(p)) =
            self.leading_identifier(|v| matches!(v, Value::Pigment(_)))?
        {
            pig = p;
        }
        loop {
            let t = self.peek()?;
            let item = match t.kind {
                TokenKind::Punct(c) if c == close => {
                    self.next()?;
                    return Ok(pig);
                }
                TokenKind::Ident(w) if COLOUR_WORDS.contains(&w) || self.is_numeric_symbol(w) => {
                    PigmentItem::Colour(self.parse_colour()?)
                }
                TokenKind::Punct('<') | TokenKind::Number(_) => {
                    PigmentItem::Colour(self.parse_colour()?)
                }
                TokenKind::Ident("color_map" | "colour_map") => {
                    self.next()?;
                    PigmentItem::ColourMap(self.parse_colour_map()?)
                }
                TokenKind::Ident("uv_mapping") => {
                    self.next()?;
                    PigmentItem::UvMapping
                }
                TokenKind::Ident("pigment_map") => {
                    self.next()?;
                    let average = pig
                        .items
                        .iter()
                        .rev()
                        .find_map(|i| match &i.value {
                            PigmentItem::Pattern(p) => Some(*p == PatternNode::Average),
                            _ => None,
                        })
                        .unwrap_or(false);
                    PigmentItem::PigmentMap(self.parse_pigment_map(average)?)
                }
                TokenKind::Ident(w) => {
                    if let Some(pat) = self.parse_pigment_pattern(w)? {
                        let count = match pat {
                            PatternNode::Checker(_) | PatternNode::Brick(_) => 2,
                            PatternNode::Hexagon(_) => 3,
                            PatternNode::Square(_) => 4,
                            PatternNode::Triangular(_) | PatternNode::Cubic(_) => 6,
                            _ => 0,
                        };
                        if count > 0 && self.peek_ident()? == Some("pigment") {
                            // A list of pigments instead of colours (`Parse_Blend_List`).
                            pig.items.push(Spanned::new(
                                PigmentItem::Pattern(pat),
                                t.span.to(self.last_span),
                            ));
                            let start = self.peek()?.span;
                            let mut list = Vec::new();
                            while list.len() < count && self.peek_ident()? == Some("pigment") {
                                self.next()?;
                                list.push(self.parse_pigment()?);
                                self.eat_punct(',')?;
                            }
                            pig.items.push(Spanned::new(
                                PigmentItem::PigmentList(list),
                                start.to(self.last_span),
                            ));
                            continue;
                        }
                        PigmentItem::Pattern(pat)
                    } else if let Some(m) = self.parse_pattern_modifier(w)? {
                        PigmentItem::Modifier(m)
                    } else if let Some(op) = self.parse_transform(w)? {
                        PigmentItem::Transform(op)
                    } else {
                        return Err(
                            self.expected(t, &format!("{} or `}}`", expected(Role::PigmentItem)))
                        );
                    }
                }
                TokenKind::Eof => {
                    return Err(self.error(
                        t.span,
                        "unexpected end of file inside `pigment`: missing `}`",
                        "missing `}`",
                    ));
                }
                _ => {
                    return Err(
                        self.expected(t, &format!("{} or `}}`", expected(Role::PigmentItem)))
                    );
                }
            };
            pig.items
                .push(Spanned::new(item, t.span.to(self.last_span)));
        }
    }

    /// `pigment_map { [v PIGMENT_BODY] … }` after the keyword; in an `average` the weight
    /// `v` may be left out (1).
    fn parse_pigment_map(&mut self, average: bool) -> PResult<Vec<(f64, PigmentNode)>> {
        self.expect_punct('{', "after `pigment_map`")?;
        let mut out = Vec::new();
        loop {
            let t = self.next()?;
            match t.kind {
                TokenKind::Punct('}') => {
                    if out.is_empty() {
                        return Err(self.error(
                            t.span,
                            "Must have at least one entry in map.",
                            "empty map",
                        ));
                    }
                    return Ok(out);
                }
                TokenKind::Punct('[') => {
                    let v = if average && !self.starts_float()? {
                        1.0
                    } else {
                        self.parse_float()?
                    };
                    self.eat_punct(',')?;
                    out.push((v, self.parse_pigment_items(']')?));
                }
                _ => {
                    return Err(
                        self.expected(t, "a pigment map entry `[value pigment body]` or `}`")
                    );
                }
            }
        }
    }

    pub(super) fn parse_finish(&mut self) -> PResult<FinishNode> {
        self.expect_punct('{', "after `finish`")?;
        let mut fin = FinishNode::default();
        if let Some(Value::Finish(f)) =
            self.leading_identifier(|v| matches!(v, Value::Finish(_)))?
        {
            fin = f;
        }
        loop {
            let t = self.peek()?;
            let Some(word) = self.peek_ident()? else {
                self.close_or_expected("finish", || expected(Role::FinishItem))?;
                return Ok(fin);
            };
            let item = match word {
                "ambient" => {
                    self.next()?;
                    FinishItem::Ambient(self.parse_rgb_or_float()?)
                }
                "emission" => {
                    self.next()?;
                    FinishItem::Emission(self.parse_rgb_or_float()?)
                }
                "diffuse" | "brilliance" | "phong" | "phong_size" | "specular" | "roughness" => {
                    self.next()?;
                    let v_start = self.peek()?.span;
                    let v = self.parse_float()?;
                    match word {
                        "diffuse" => FinishItem::Diffuse(v),
                        "brilliance" => FinishItem::Brilliance(v),
                        "phong" => FinishItem::Phong(v),
                        "phong_size" => FinishItem::PhongSize(v),
                        "specular" => FinishItem::Specular(v),
                        _ => {
                            if v <= 0.0 {
                                return Err(self.error(
                                    v_start.to(self.last_span),
                                    format!("roughness must be greater than 0, found {v}"),
                                    "must be > 0",
                                ));
                            }
                            FinishItem::Roughness(v)
                        }
                    }
                }
                "metallic" => {
                    self.next()?;
                    // `metallic` alone means 1; a following number sets the amount.
                    FinishItem::Metallic(self.allow_float(1.0)?)
                }
                _ => {
                    return Err(
                        self.expected(t, &format!("{} or `}}`", expected(Role::FinishItem)))
                    );
                }
            };
            fin.items
                .push(Spanned::new(item, t.span.to(self.last_span)));
        }
    }
}
