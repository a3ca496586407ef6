//! `texture`, `pigment` and `finish` blocks.

use super::*;

/// One texture from layers written bottom first (`texture { A } texture { B }`): the top
/// layer, holding the others under it, top down.
pub(super) fn stack_layers(mut layers: Vec<TextureNode>) -> TextureNode {
    let mut top = layers.pop().unwrap_or_default();
    layers.reverse();
    top.under.extend(layers);
    top
}

/// Appends the transform `item` to `layer` and to every layer under it.
fn transform_every_layer(layer: &mut TextureNode, item: &Spanned<TextureItem>) {
    layer.items.push(item.clone());
    for below in &mut layer.under {
        transform_every_layer(below, item);
    }
}

impl<'a> Parser<'a> {
    pub(super) fn parse_texture(&mut self) -> PResult<TextureNode> {
        self.expect_punct('{', "after `texture`")?;
        self.parse_texture_items('}')
    }

    /// Texture items up to and with `close` (`}` for a block, `]` for a texture map
    /// entry, which holds a texture's body without braces).
    fn parse_texture_items(&mut self, close: char) -> PResult<TextureNode> {
        let mut tex = TextureNode {
            default: self.default_texture.clone(),
            ..TextureNode::default()
        };
        if let Some(Value::Texture(layers)) =
            self.leading_identifier(|v| matches!(v, Value::Texture(_)))?
        {
            tex = stack_layers(layers);
        }
        loop {
            let t = *self.peek()?;
            if close != '}' && t.kind.is_punct(close) {
                self.next()?;
                return Ok(tex);
            }
            let Some(word) = self.peek_ident()? else {
                if close == '}' {
                    self.close_or_expected("texture", || expected(Role::TextureItem))?;
                    return Ok(tex);
                }
                return Err(
                    self.expected(t, &format!("{} or `{close}`", expected(Role::TextureItem)))
                );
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
                "texture_map" => {
                    self.next()?;
                    let average = tex
                        .items
                        .iter()
                        .rev()
                        .find_map(|i| match &i.value {
                            TextureItem::Pattern(p) => Some(*p == PatternNode::Average),
                            _ => None,
                        })
                        .unwrap_or(false);
                    TextureItem::TextureMap(self.parse_texture_map(average)?)
                }
                "tiles" => {
                    self.next()?;
                    self.parse_tiles()?
                }
                "material_map" => {
                    if !tex.items.is_empty() || !tex.under.is_empty() {
                        return Err(self.error(
                            t.span,
                            "a material_map must be the first thing in its texture",
                            "after other items",
                        ));
                    }
                    self.next()?;
                    let image = self.parse_image_block("material_map")?;
                    // `Parse_Material_Map`: at least one texture, then the closing brace.
                    let first = *self.peek()?;
                    if self.peek_ident()? != Some("texture") {
                        return Err(self.expected(
                            first,
                            "`texture` (the first material of the material_map)",
                        ));
                    }
                    let mut textures = Vec::new();
                    while self.peek_ident()? == Some("texture") {
                        self.next()?;
                        textures.push(self.parse_texture()?);
                    }
                    self.close_or_expected("material_map", || "`texture`".to_string())?;
                    tex.items.push(Spanned::new(
                        TextureItem::MaterialMap(Box::new((image, textures))),
                        t.span.to(self.last_span),
                    ));
                    // `Parse_Texture_Transform`: only transforms follow, then the end of
                    // the texture.
                    loop {
                        let t = *self.peek()?;
                        let op = match self.peek_ident()? {
                            Some(w) => self.parse_transform(w)?,
                            None => None,
                        };
                        match op {
                            Some(op) => tex.items.push(Spanned::new(
                                TextureItem::Transform(op),
                                t.span.to(self.last_span),
                            )),
                            None if t.kind.is_punct(close) => {
                                self.next()?;
                                return Ok(tex);
                            }
                            None => {
                                return Err(self.error(
                                    t.span,
                                    format!("only transforms can follow a material_map: expected a transform or `{close}`"),
                                    "after the material_map",
                                ));
                            }
                        }
                    }
                }
                w => {
                    if let Some(op) = self.parse_transform(w)? {
                        TextureItem::Transform(op)
                    } else if let Some(pat) = self.parse_pigment_pattern(w)? {
                        let count = pat.list_len();
                        tex.items.push(Spanned::new(
                            TextureItem::Pattern(pat),
                            t.span.to(self.last_span),
                        ));
                        if count > 0 && self.peek_ident()? == Some("texture") {
                            // A list of textures (`Parse_Blend_List`); missing ones are
                            // the default texture.
                            let (list, span) =
                                self.parse_blend_list("texture", count, |p| p.parse_texture())?;
                            tex.items
                                .push(Spanned::new(TextureItem::TextureList(list), span));
                        }
                        continue;
                    } else if let Some(m) = self.parse_pattern_modifier(w)? {
                        TextureItem::Modifier(m)
                    } else {
                        return Err(self.expected(
                            t,
                            &format!("{} or `{close}`", expected(Role::TextureItem)),
                        ));
                    }
                }
            };
            let item = Spanned::new(item, t.span.to(self.last_span));
            // A transform moves every layer (POV-Ray `Transform_Textures`); the layers
            // under this one take a copy.
            if matches!(item.value, TextureItem::Transform(_)) {
                for layer in &mut tex.under {
                    transform_every_layer(layer, &item);
                }
            }
            tex.items.push(item);
        }
    }

    /// `texture_map { [v TEXTURE_BODY] … }` after the keyword; in an `average` the
    /// weight `v` may be left out (1).
    fn parse_texture_map(&mut self, average: bool) -> PResult<Vec<(f64, TextureNode)>> {
        self.parse_blend_map(
            "texture_map",
            "a texture map entry `[value texture body]`",
            average,
            Self::parse_texture_items,
        )
    }

    /// `tiles { texture { … } … tile2 texture { … } … }` after the keyword (POV-Ray
    /// `Parse_Tiles`): several textures on one side are layers.
    fn parse_tiles(&mut self) -> PResult<TextureItem> {
        self.expect_punct('{', "after `tiles`")?;
        let mut first = Vec::new();
        while self.peek_ident()? == Some("texture") {
            self.next()?;
            first.push(self.parse_texture()?);
        }
        let t = self.next()?;
        if t.kind != TokenKind::Ident("tile2") {
            return Err(self.expected(t, "`texture` or `tile2` in `tiles`"));
        }
        let mut second = Vec::new();
        while self.peek_ident()? == Some("texture") {
            self.next()?;
            second.push(self.parse_texture()?);
        }
        self.expect_punct('}', "to close `tiles`")?;
        if first.is_empty() {
            // POV-Ray: "First texture missing from tiles".
            return Err(self.error(
                t.span,
                "the first texture is missing from `tiles`",
                "no texture before",
            ));
        }
        let default = || TextureNode {
            default: self.default_texture.clone(),
            ..TextureNode::default()
        };
        let second = if second.is_empty() {
            default()
        } else {
            stack_layers(second)
        };
        Ok(TextureItem::Tiles(Box::new((stack_layers(first), second))))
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
            let t = *self.peek()?;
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
                TokenKind::Ident("quick_color" | "quick_colour") => {
                    // The colour POV-Ray shows at render quality 5 and below (`+Q5`);
                    // povrs renders at POV-Ray's default quality 9, which ignores it.
                    self.next()?;
                    self.parse_colour()?;
                    continue;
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
                TokenKind::Ident("pigment")
                    if pig.items.last().is_some_and(
                        |i| matches!(&i.value, PigmentItem::Pattern(p) if p.has_colour_list()),
                    ) =>
                {
                    return Err(self.error(
                        t.span,
                        "a block pattern's list holds colours or pigments, not both: \
                         this `pigment` follows the pattern's colours",
                        "after colours",
                    ));
                }
                TokenKind::Ident(w) => {
                    if let Some(pat) = self.parse_pigment_pattern(w)? {
                        let count = pat.list_len();
                        if count > 0
                            && !pat.has_colour_list()
                            && self.peek_ident()? == Some("pigment")
                        {
                            // A list of pigments instead of colours (`Parse_Blend_List`:
                            // the first entry decides, so colours and pigments never mix).
                            pig.items.push(Spanned::new(
                                PigmentItem::Pattern(pat),
                                t.span.to(self.last_span),
                            ));
                            let (list, span) =
                                self.parse_blend_list("pigment", count, |p| p.parse_pigment())?;
                            pig.items
                                .push(Spanned::new(PigmentItem::PigmentList(list), span));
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
        self.parse_blend_map(
            "pigment_map",
            "a pigment map entry `[value pigment body]`",
            average,
            Self::parse_pigment_items,
        )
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
            let t = *self.peek()?;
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
                "diffuse" => {
                    self.next()?;
                    let front = self.parse_float()?;
                    // POV-Ray `Parse_Comma` then `Allow_Float(0.0)`: an optional comma and
                    // an optional backside amount, which resets to 0 when left out.
                    if self.peek()?.kind.is_punct(',') {
                        self.next()?;
                    }
                    FinishItem::Diffuse(front, self.allow_float(0.0)?)
                }
                "brilliance" | "crand" | "phong" | "phong_size" | "specular" | "roughness" => {
                    self.next()?;
                    let v_start = self.peek()?.span;
                    let v = self.parse_float()?;
                    match word {
                        "brilliance" => FinishItem::Brilliance(v),
                        "crand" => FinishItem::Crand(v),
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
                "reflection" => {
                    self.next()?;
                    if self.peek()?.kind.is_punct('{') {
                        FinishItem::ReflectionBlock(self.parse_reflection_block()?)
                    } else {
                        FinishItem::Reflection(self.parse_rgb_or_float()?)
                    }
                }
                "reflection_exponent" => {
                    self.next()?;
                    FinishItem::ReflectionExponent(self.parse_float()?)
                }
                "conserve_energy" => {
                    self.next()?;
                    FinishItem::ConserveEnergy
                }
                "ior" => {
                    self.next()?;
                    FinishItem::Ior(self.parse_float()?)
                }
                "caustics" => {
                    self.next()?;
                    FinishItem::Caustics(self.parse_float()?)
                }
                "refraction" => {
                    self.next()?;
                    FinishItem::Refraction(self.parse_float()?)
                }
                "irid" => {
                    self.next()?;
                    self.expect_punct('{', "after `irid`")?;
                    let amount = self.parse_float()?;
                    let (mut thickness, mut turbulence) = (None, None);
                    loop {
                        let t = *self.peek()?;
                        match self.peek_ident()? {
                            Some("thickness") => {
                                self.next()?;
                                thickness = Some(self.parse_float()?);
                            }
                            Some("turbulence") => {
                                self.next()?;
                                turbulence = Some(self.parse_vector()?.x);
                            }
                            _ if t.kind.is_punct('}') => {
                                self.next()?;
                                break;
                            }
                            _ => {
                                return Err(
                                    self.expected(t, "`thickness`, `turbulence` or `}` in `irid`")
                                );
                            }
                        }
                    }
                    FinishItem::Irid {
                        amount,
                        thickness,
                        turbulence,
                    }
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

    /// `{ C1 [, C2] modifiers }` after `reflection` (POV-Ray `Parse_Finish`,
    /// `REFLECTION_TOKEN`).
    fn parse_reflection_block(&mut self) -> PResult<ReflectionBlock> {
        self.expect_punct('{', "after `reflection`")?;
        let min = self.parse_rgb_or_float()?;
        if self.peek()?.kind.is_punct(',') {
            self.next()?;
        }
        let mut r = ReflectionBlock {
            min,
            max: None,
            fresnel: None,
            clears_min: false,
            falloff: None,
            exponent: None,
            metallic: None,
        };
        // Anything but a modifier or the closing brace starts the second colour.
        let t = *self.peek()?;
        let starts_colour = !t.kind.is_punct('}')
            && !matches!(
                self.peek_ident()?,
                Some("fresnel" | "falloff" | "exponent" | "metallic")
            );
        if starts_colour {
            r.max = Some(self.parse_rgb_or_float()?);
        }
        loop {
            let t = *self.peek()?;
            match self.peek_ident()? {
                Some("fresnel") => {
                    self.next()?;
                    let v_start = self.peek()?.span;
                    let v = self.allow_float(1.0)? as i64;
                    if !(0..=1).contains(&v) {
                        return Err(self.error(
                            v_start.to(self.last_span),
                            "fresnel must be true or false",
                            "not 0 or 1",
                        ));
                    }
                    r.fresnel = Some(v == 1);
                    if r.max.is_none() && v == 1 {
                        r.clears_min = true;
                    }
                }
                Some("falloff") => {
                    self.next()?;
                    r.falloff = Some(self.parse_float()?);
                }
                Some("exponent") => {
                    self.next()?;
                    r.exponent = Some(self.parse_float()?);
                }
                Some("metallic") => {
                    self.next()?;
                    r.metallic = Some(self.allow_float(1.0)?);
                }
                _ => {
                    if t.kind.is_punct('}') {
                        self.next()?;
                        return Ok(r);
                    }
                    return Err(self.expected(
                        t,
                        "`fresnel`, `falloff`, `exponent`, `metallic` or `}` in `reflection`",
                    ));
                }
            }
        }
    }

    /// `interior { [INTERIOR_ID] items }` after the word (POV-Ray `Parse_Interior`).
    pub(super) fn parse_interior(&mut self) -> PResult<InteriorNode> {
        self.expect_punct('{', "after `interior`")?;
        let mut node = InteriorNode::default();
        if let Some(Value::Interior(i)) =
            self.leading_identifier(|v| matches!(v, Value::Interior(_)))?
        {
            node = i;
            node.declared = true;
        }
        loop {
            let t = *self.peek()?;
            let Some(word) = self.peek_ident()? else {
                self.close_or_expected("interior", || expected(Role::InteriorItem))?;
                return Ok(node);
            };
            let item = match word {
                "ior" | "dispersion" | "caustics" | "fade_distance" | "fade_power"
                | "refraction" => {
                    self.next()?;
                    let v = self.parse_float()?;
                    match word {
                        "ior" => InteriorItem::Ior(v),
                        "dispersion" => InteriorItem::Dispersion(v),
                        "caustics" => InteriorItem::Caustics(v),
                        "fade_distance" => InteriorItem::FadeDistance(v),
                        "fade_power" => InteriorItem::FadePower(v),
                        _ => InteriorItem::Refraction(v),
                    }
                }
                "dispersion_samples" => {
                    self.next()?;
                    let v_start = self.peek()?.span;
                    let v = self.parse_float()?;
                    if (v as i64) < 2 {
                        return Err(self.error(
                            v_start.to(self.last_span),
                            "Dispersion samples minimum is 2.",
                            "fewer than 2",
                        ));
                    }
                    InteriorItem::DispersionSamples(v)
                }
                "fade_color" | "fade_colour" => {
                    self.next()?;
                    InteriorItem::FadeColour(self.parse_rgb_or_float()?)
                }
                _ => {
                    return Err(
                        self.expected(t, &format!("{} or `}}`", expected(Role::InteriorItem)))
                    );
                }
            };
            node.items
                .push(Spanned::new(item, t.span.to(self.last_span)));
        }
    }

    /// `material { [MATERIAL_ID] texture interior_texture interior transforms }` after
    /// the word (POV-Ray `Parse_Material`).
    pub(super) fn parse_material(&mut self) -> PResult<MaterialNode> {
        self.expect_punct('{', "after `material`")?;
        let mut node = MaterialNode::default();
        if let Some(Value::Material(m)) =
            self.leading_identifier(|v| matches!(v, Value::Material(_)))?
        {
            node = m;
            node.declared = true;
        }
        loop {
            let t = *self.peek()?;
            let Some(word) = self.peek_ident()? else {
                self.close_or_expected("material", || {
                    "`texture`, `interior_texture`, `interior` or a transform".to_string()
                })?;
                return Ok(node);
            };
            let item = match word {
                "texture" => {
                    self.next()?;
                    MaterialItem::Texture(self.parse_texture()?)
                }
                "interior_texture" => {
                    self.next()?;
                    MaterialItem::InteriorTexture(self.parse_texture()?)
                }
                "interior" => {
                    self.next()?;
                    MaterialItem::Interior(self.parse_interior()?)
                }
                w => match self.parse_transform(w)? {
                    Some(op) => MaterialItem::Transform(op),
                    None => {
                        return Err(self.expected(
                            t,
                            "`texture`, `interior_texture`, `interior`, a transform or `}` in `material`",
                        ));
                    }
                },
            };
            node.items
                .push(Spanned::new(item, t.span.to(self.last_span)));
        }
    }
}
