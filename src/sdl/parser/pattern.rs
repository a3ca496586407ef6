//! Patterns: pigment patterns and their colour lists, `color_map`, `image_map`, pattern
//! modifiers (turbulence, frequency, ...) and `normal { }` blocks.

use super::*;

/// Words that start a pigment pattern.
pub(super) const PIGMENT_PATTERNS: &[&str] = &[
    "checker",
    "hexagon",
    "brick",
    "square",
    "triangular",
    "cubic",
    "bozo",
    "spotted",
    "granite",
    "marble",
    "agate",
    "gradient",
    "bumps",
    "dents",
    "wrinkles",
    "wood",
    "spiral1",
    "spiral2",
    "onion",
    "leopard",
    "radial",
    "planar",
    "spherical",
    "cylindrical",
    "boxed",
    "quilted",
    "crackle",
    "cells",
    "ripples",
    "waves",
    "tiling",
    "pavement",
    "facets",
    "average",
    "function",
    "pigment_pattern",
    "mandel",
    "julia",
    "magnet",
    "image_map",
    "image_pattern",
    "density_file",
    "slope",
    "aoi",
    "object",
];

/// Image file type keywords of `image_map`.
const IMAGE_FORMATS: &[&str] = &["gif", "png", "jpeg", "tga", "ppm", "pgm", "sys"];

impl<'a> Parser<'a> {
    /// True when the next token can start a colour (a colour keyword, a declared name, a
    /// vector).
    fn starts_colour(&mut self) -> PResult<bool> {
        Ok(match self.peek()?.kind {
            TokenKind::Ident(w) => COLOUR_WORDS.contains(&w) || self.is_numeric_symbol(w),
            TokenKind::Punct('<') => true,
            _ => false,
        })
    }

    /// Up to `max` colours separated by optional commas (the colour list of a block pattern).
    fn parse_colour_list(&mut self, max: usize) -> PResult<Vec<ColourValue>> {
        let mut out = Vec::new();
        while out.len() < max {
            if !out.is_empty() && self.peek()?.kind.is_punct(',') {
                self.next()?;
                if !self.starts_colour()? {
                    let t = *self.peek()?;
                    return Err(self.expected(t, "a colour after `,`"));
                }
            }
            if !self.starts_colour()? {
                break;
            }
            out.push(self.parse_colour()?);
        }
        Ok(out)
    }

    /// A pigment pattern starting with keyword `word`, or `None` if `word` is not one.
    pub(super) fn parse_pigment_pattern(&mut self, word: &str) -> PResult<Option<PatternNode>> {
        if !PIGMENT_PATTERNS.contains(&word) {
            return Ok(None);
        }
        let keyword = self.next()?;
        Ok(Some(match word {
            "checker" => PatternNode::Checker(self.parse_colour_list(2)?),
            "hexagon" => PatternNode::Hexagon(self.parse_colour_list(3)?),
            "brick" => PatternNode::Brick(self.parse_colour_list(2)?),
            "square" => PatternNode::Square(self.parse_colour_list(4)?),
            "triangular" => PatternNode::Triangular(self.parse_colour_list(6)?),
            "cubic" => PatternNode::Cubic(self.parse_colour_list(6)?),
            "bozo" => PatternNode::Bozo,
            "spotted" => PatternNode::Spotted,
            "granite" => PatternNode::Granite,
            "marble" => PatternNode::Marble,
            "agate" => PatternNode::Agate,
            "bumps" => PatternNode::Bumps,
            "dents" => PatternNode::Dents,
            "wrinkles" => PatternNode::Wrinkles,
            "wood" => PatternNode::Wood,
            // POV-Ray keeps the arm count as a `short`.
            "spiral1" => PatternNode::Spiral1((self.parse_float()?.trunc() as i16) as f64),
            "spiral2" => PatternNode::Spiral2((self.parse_float()?.trunc() as i16) as f64),
            "onion" => PatternNode::Onion,
            "leopard" => PatternNode::Leopard,
            "radial" => PatternNode::Radial,
            "planar" => PatternNode::Planar,
            "spherical" => PatternNode::Spherical,
            "cylindrical" => PatternNode::Cylindrical,
            "boxed" => PatternNode::Boxed,
            "quilted" => PatternNode::Quilted,
            "crackle" => PatternNode::Crackle,
            "cells" => PatternNode::Cells,
            "ripples" => PatternNode::Ripples,
            "waves" => PatternNode::Waves,
            "tiling" => {
                // POV-Ray stores the number in a byte (`(unsigned char)Parse_Float()`),
                // then checks it (`Parse_Pattern`).
                let start = self.peek()?.span;
                let n = (self.parse_float()? as i32) as u8;
                if !(1..=27).contains(&n) {
                    return Err(self.error(
                        start.to(self.last_span),
                        "Tiling number must be between 1 and 27.",
                        "1 to 27",
                    ));
                }
                PatternNode::Tiling(n)
            }
            "pavement" => PatternNode::Pavement,
            "facets" => PatternNode::Facets,
            "average" => PatternNode::Average,
            "pigment_pattern" => {
                self.expect_punct('{', "after `pigment_pattern`")?;
                PatternNode::PigmentPattern(Box::new(self.parse_pigment_body()?))
            }
            "function" => {
                let t = keyword;
                let f = self.parse_evaluable_function(t)?;
                if f.is_vector() {
                    return Err(self.error(
                        t.span.to(self.last_span),
                        "a function pattern needs a float function, not a pigment or transform function",
                        "vector function",
                    ));
                }
                PatternNode::Function(f)
            }
            "mandel" => PatternNode::Mandel(self.parse_float()?),
            "julia" => {
                let c = self.parse_uv()?;
                self.eat_punct(',')?;
                PatternNode::Julia([c.x, c.y], self.parse_float()?)
            }
            "magnet" => {
                let start = self.peek()?.span;
                let kind = self.parse_float()?.trunc();
                let kind_span = start.to(self.last_span);
                let t = self.next()?;
                let julia = match t.kind {
                    TokenKind::Ident("mandel") => None,
                    TokenKind::Ident("julia") => {
                        let c = self.parse_uv()?;
                        self.eat_punct(',')?;
                        Some([c.x, c.y])
                    }
                    _ => {
                        return Err(self.error(
                            t.span,
                            "Invalid magnet pattern found. Valid types are 'mandel' and 'julia'.",
                            "expected mandel or julia",
                        ));
                    }
                };
                if kind != 1.0 && kind != 2.0 {
                    return Err(self.error(
                        kind_span,
                        format!("Invalid magnet pattern type {kind}. Valid types are 1 and 2."),
                        "1 or 2",
                    ));
                }
                PatternNode::Magnet {
                    kind,
                    julia,
                    iterations: self.parse_float()?,
                }
            }
            "gradient" => {
                let start = self.peek()?.span;
                let v = self.parse_vector()?;
                if v == glam::DVec3::ZERO {
                    return Err(self.error(
                        start.to(self.last_span),
                        "the gradient vector must not be zero",
                        "zero vector",
                    ));
                }
                PatternNode::Gradient(v)
            }
            "image_pattern" => PatternNode::ImagePattern(self.parse_image_block("image_pattern")?),
            "slope" => PatternNode::Slope(self.parse_slope(keyword.span)?),
            "aoi" => PatternNode::Aoi,
            "object" => self.parse_object_pattern(keyword.span)?,
            "density_file" => {
                let t = self.next()?;
                if t.kind != TokenKind::Ident("df3") {
                    return Err(self.expected(t, "`df3` after `density_file`"));
                }
                let (file, file_span) = self.parse_string_spanned()?;
                PatternNode::DensityFile { file, file_span }
            }
            _ => PatternNode::ImageMap(self.parse_image_map()?),
        }))
    }

    /// `slope <v>` or `slope { [point_at] <v> [, lo [, hi]] [altitude <a> [, lo [, hi]]] }`
    /// after the keyword (the `SLOPE_TOKEN` case of POV-Ray's `Parse_Pattern`).
    fn parse_slope(&mut self, keyword: Span) -> PResult<crate::scene::pattern::Slope> {
        let mut point_at = false;
        let mut direction = glam::DVec3::ZERO;
        let mut range = [0.0; 2];
        let mut altitude = glam::DVec3::ZERO;
        let mut altitude_range = [0.0; 2];
        let start = self.peek()?.span;
        if self.peek()?.kind.is_punct('{') {
            self.next()?;
            if self.peek_ident()? == Some("point_at") {
                self.next()?;
                point_at = true;
            }
            direction = self.parse_vector()?;
            range = self.parse_slope_range("Zero slope range, ignoring.")?;
            if self.peek_ident()? == Some("altitude") {
                let t = self.next()?;
                if point_at {
                    return Err(self.error(
                        t.span,
                        "Keyword 'altitude' cannot be used with 'point_at' in slope pattern.",
                        "with point_at",
                    ));
                }
                altitude = self.parse_vector()?;
                altitude_range = self.parse_slope_range("Zero gradient range, ignoring.")?;
                if !self.warned_slope_altitude {
                    self.warned_slope_altitude = true;
                    self.warn(
                        t.span,
                        "this scene uses an experimental feature of POV-Ray 3.7: the slope pattern's altitude (its design may change in later versions)",
                    );
                }
            }
            self.expect_punct('}', "to close `slope`")?;
        } else if self.starts_vector()? {
            direction = self.parse_vector()?;
        }
        crate::scene::pattern::Slope::new(point_at, direction, range, altitude, altitude_range)
            .ok_or_else(|| {
                self.error(
                    keyword.to(start.to(self.last_span)),
                    "Zero length for both slope and gradient.",
                    "zero vectors",
                )
            })
    }

    /// True when the next token can start a vector expression (POV-Ray's
    /// `CASE_EXPRESS`): a number, a sign, a parenthesis, `<`, or a word that starts an
    /// expression (a declared name, a function, a constant such as `x`).
    fn starts_vector(&mut self) -> PResult<bool> {
        Ok(match self.peek()?.kind {
            TokenKind::Number(_) | TokenKind::Punct('-' | '+' | '(' | '<') => true,
            TokenKind::Ident(w) => super::expr::starts_component_word(w),
            _ => false,
        })
    }

    /// The optional `, lo [, hi]` of a slope or altitude (`Parse_Comma`, `Allow_Float`):
    /// a range of zero width other than `0, 0` is dropped with `warning`.
    fn parse_slope_range(&mut self, warning: &str) -> PResult<[f64; 2]> {
        let mut out = [0.0; 2];
        let start = self.peek()?.span;
        for v in &mut out {
            self.eat_punct(',')?;
            if self.starts_float()? {
                *v = self.parse_float()?;
            }
        }
        if out[1] != 0.0 && out[1] == out[0] {
            let span = start.to(self.last_span);
            self.warn(span, warning);
            out = [0.0; 2];
        }
        Ok(out)
    }

    /// `object { OBJECT [LIST_A [, LIST_B]] }` after the keyword (the `OBJECT_TOKEN` case
    /// of `Parse_Pattern`): one object, then up to two colours, pigments, normals or
    /// textures (`Parse_Blend_List`).
    fn parse_object_pattern(&mut self, keyword: Span) -> PResult<PatternNode> {
        self.expect_punct('{', "after `object`")?;
        // `Parse_Object` takes a declared object by its bare name too (a copy).
        let mut objects = Vec::new();
        if let Some(Value::Object(o)) =
            self.leading_identifier(|v| matches!(v, Value::Object(_)))?
        {
            objects.push(std::sync::Arc::unwrap_or_clone(o));
        }
        objects.extend(self.parse_objects()?);
        let Ok([object]) = <[ObjectNode; 1]>::try_from(objects) else {
            let t = *self.peek()?;
            return Err(self.error(
                keyword.to(t.span),
                "object or object identifier expected.",
                "one object",
            ));
        };
        let list = match self.peek_ident()? {
            Some("pigment") => BlendList::Pigments(
                self.parse_blend_list("pigment", 2, |p| p.parse_pigment())?
                    .0,
            ),
            Some("normal") => {
                BlendList::Normals(self.parse_blend_list("normal", 2, |p| p.parse_normal())?.0)
            }
            Some("texture") => BlendList::Textures(
                self.parse_blend_list("texture", 2, |p| p.parse_texture())?
                    .0,
            ),
            _ => BlendList::Colours(self.parse_colour_list(2)?),
        };
        self.eat_punct(',')?;
        self.close_or_expected("object", || {
            "a colour, `pigment`, `normal` or `texture` of the object pattern".to_string()
        })?;
        Ok(PatternNode::Object {
            object: Box::new(object),
            list,
        })
    }

    /// A pattern modifier starting with keyword `word`, or `None` if `word` is not one.
    pub(super) fn parse_pattern_modifier(
        &mut self,
        word: &str,
    ) -> PResult<Option<PatternModifier>> {
        let wave = match word {
            "ramp_wave" => Some(WaveNode::Ramp),
            "triangle_wave" => Some(WaveNode::Triangle),
            "sine_wave" => Some(WaveNode::Sine),
            "scallop_wave" => Some(WaveNode::Scallop),
            "cubic_wave" => Some(WaveNode::Cubic),
            _ => None,
        };
        if let Some(w) = wave {
            self.next()?;
            return Ok(Some(PatternModifier::Wave(w)));
        }
        if word == "poly_wave" {
            self.next()?;
            let e = if self.starts_float()? {
                Some(self.parse_float()?)
            } else {
                None
            };
            return Ok(Some(PatternModifier::Wave(WaveNode::Poly(e))));
        }
        if word == "solid" {
            self.next()?;
            return Ok(Some(PatternModifier::Solid));
        }
        if word == "exterior" || word == "interior" {
            self.next()?;
            let start = self.peek()?.span;
            let kind = self.parse_float()?;
            let span = start.to(self.last_span);
            // A pavement's `exterior N` / `interior N` has no factor after it; a
            // fractal's always has one.
            if !self.peek()?.kind.is_punct(',') && !self.starts_float()? {
                return Ok(Some(if word == "exterior" {
                    PatternModifier::PavementExterior(kind)
                } else {
                    PatternModifier::PavementInterior(kind)
                }));
            }
            let kind = kind.trunc();
            let max = if word == "exterior" { 8.0 } else { 6.0 };
            if !(0.0..=max).contains(&kind) {
                return Err(self.error(
                    span,
                    format!("Invalid fractal pattern {word} type. Valid types are 0 to {max}."),
                    "out of range",
                ));
            }
            self.eat_punct(',')?;
            let factor = self.parse_float()?;
            return Ok(Some(if word == "exterior" {
                PatternModifier::Exterior(kind, factor)
            } else {
                PatternModifier::Interior(kind, factor)
            }));
        }
        if word == "exponent" {
            self.next()?;
            return Ok(Some(PatternModifier::Exponent(self.parse_float()?)));
        }
        if word == "warp" {
            self.next()?;
            return Ok(Some(PatternModifier::Warp(self.parse_warp()?)));
        }
        let m = match word {
            "turbulence" => {
                self.next()?;
                PatternModifier::Turbulence(self.parse_vector()?)
            }
            "brick_size" => {
                self.next()?;
                PatternModifier::BrickSize(self.parse_vector()?)
            }
            "form" => {
                self.next()?;
                PatternModifier::Form(self.parse_vector()?)
            }
            "metric" => {
                // A vector for compatibility; only its x is used.
                self.next()?;
                PatternModifier::Metric(self.parse_vector()?.x)
            }
            "octaves" | "omega" | "lambda" | "frequency" | "phase" | "noise_generator"
            | "mortar" | "agate_turb" | "offset" | "control0" | "control1" | "size" | "coords"
            | "accuracy" | "interpolate" | "number_of_sides" | "number_of_tiles" | "pattern" => {
                self.next()?;
                let start = self.peek()?.span;
                let v = self.parse_float()?;
                let span = start.to(self.last_span);
                match word {
                    "octaves" => {
                        if !(1.0..=10.0).contains(&v.floor()) {
                            self.warn(span, "octaves is clamped to 1..10");
                        }
                        PatternModifier::Octaves(v)
                    }
                    "omega" => PatternModifier::Omega(v),
                    "lambda" => PatternModifier::Lambda(v),
                    "frequency" => PatternModifier::Frequency(v),
                    "phase" => PatternModifier::Phase(v),
                    "mortar" => PatternModifier::Mortar(v),
                    "agate_turb" => PatternModifier::AgateTurb(v),
                    "offset" => PatternModifier::Offset(v),
                    "control0" => PatternModifier::Control0(v),
                    "control1" => PatternModifier::Control1(v),
                    "size" => PatternModifier::Size(v),
                    "coords" => PatternModifier::Coords(v),
                    "accuracy" => PatternModifier::Accuracy(v),
                    "interpolate" => PatternModifier::Interpolate(v.trunc()),
                    "number_of_sides" => PatternModifier::NumberOfSides(v),
                    "number_of_tiles" => PatternModifier::NumberOfTiles(v),
                    "pattern" => PatternModifier::PavementPattern(v),
                    _ => {
                        if !(1.0..=3.0).contains(&v.trunc()) {
                            return Err(self.error(
                                span,
                                format!("noise_generator must be 1, 2 or 3, found {v}"),
                                "1, 2 or 3",
                            ));
                        }
                        PatternModifier::NoiseGenerator(v.trunc())
                    }
                }
            }
            _ => return Ok(None),
        };
        Ok(Some(m))
    }

    /// `color_map { [v colour] ... }` after the keyword.
    pub(super) fn parse_colour_map(&mut self) -> PResult<Vec<(f64, ColourValue)>> {
        self.expect_punct('{', "after `color_map`")?;
        let mut out: Vec<(f64, ColourValue)> = Vec::new();
        if let Some(Value::ColourMap(m)) =
            self.leading_identifier(|v| matches!(v, Value::ColourMap(_)))?
        {
            out = m;
        }
        loop {
            let t = *self.peek()?;
            match t.kind {
                TokenKind::Punct('}') => {
                    self.next()?;
                    if out.is_empty() {
                        return Err(self.error(
                            t.span,
                            "a color_map needs at least one entry",
                            "empty map",
                        ));
                    }
                    return Ok(out);
                }
                TokenKind::Punct('[') => {
                    self.next()?;
                    let v_start = self.peek()?.span;
                    let v = self.parse_float()?;
                    let v_span = v_start.to(self.last_span);
                    self.eat_punct(',')?;
                    let t2 = *self.peek()?;
                    let second_value = match t2.kind {
                        TokenKind::Number(_) | TokenKind::Punct('(' | '-' | '+') => true,
                        TokenKind::Ident(w) => self.is_float_symbol(w),
                        _ => false,
                    };
                    if second_value {
                        // POV-Ray's older form `[v1, v2 colour C1 colour C2]`: two entries.
                        let v2 = self.parse_float()?;
                        let c1 = self.parse_colour()?;
                        self.eat_punct(',')?;
                        let c2 = self.parse_colour()?;
                        self.expect_punct(']', "to close the colour map entry")?;
                        if let Some(&(prev, _)) = out.last()
                            && v < prev
                        {
                            self.warn(v_span, "colour map entries should be in ascending order");
                        }
                        out.push((v, c1));
                        out.push((v2, c2));
                        continue;
                    }
                    let c = self.parse_colour()?;
                    self.expect_punct(']', "to close the colour map entry")?;
                    if let Some(&(prev, _)) = out.last()
                        && v < prev
                    {
                        self.warn(v_span, "colour map entries should be in ascending order");
                    }
                    out.push((v, c));
                }
                _ => {
                    return Err(self.expected(t, "a colour map entry `[value colour]` or `}`"));
                }
            }
        }
    }

    /// `image_map { ... }` after the keyword.
    fn parse_image_map(&mut self) -> PResult<ImageMapNode> {
        self.parse_image_block("image_map")
    }

    /// `image_map { … }` or `bump_map { … }` after the keyword `keyword` (`Parse_Image`,
    /// then `Parse_Image_Map` or `Parse_Bump_Map`).
    pub(super) fn parse_image_block(&mut self, keyword: &str) -> PResult<ImageMapNode> {
        let bump = keyword == "bump_map";
        let pattern = keyword == "image_pattern";
        // A material map's options end where its textures begin.
        let material = keyword == "material_map";
        self.expect_punct_with('{', || format!("after `{keyword}`"))?;
        let t = *self.peek()?;
        let format = match t.kind {
            TokenKind::Ident(w) if IMAGE_FORMATS.contains(&w) => {
                self.next()?;
                Some(w.to_string())
            }
            TokenKind::Str(_) => None,
            TokenKind::Ident("concat" | "str" | "substr" | "chr" | "strupr" | "strlwr") => None,
            TokenKind::Ident(w) if self.symbol_is(w, |v| matches!(v, Value::Str(_))) => None,
            _ => {
                return Err(self.expected(
                    t,
                    "an image file type (gif, png, jpeg, tga, ppm, sys) and a file name",
                ));
            }
        };
        // The name is any string expression (a literal, a declared string, `concat(…)`).
        let (file, file_span) = self.parse_string_spanned()?;
        let format = format.unwrap_or_else(|| {
            let ext = file.rsplit('.').next().unwrap_or("").to_ascii_lowercase();
            match ext.as_str() {
                "jpg" => "jpeg".to_string(),
                e => e.to_string(),
            }
        });
        let mut node = ImageMapNode {
            format,
            file,
            file_span,
            map_type: None,
            interpolate: None,
            once: false,
            filter_all: None,
            transmit_all: None,
            palette_ops: Vec::new(),
            gamma: None,
            use_index: false,
            use_alpha: false,
            bump_size: None,
            repeat: None,
            offset: None,
        };
        // `Parse_Image`: `gamma` (and `premultiplied`) right after the file name.
        if self.peek_ident()? == Some("gamma") {
            self.next()?;
            if self.peek_ident()? == Some("srgb") {
                self.next()?;
                node.gamma = Some(None);
            } else {
                let start = self.peek()?.span;
                let g = self.parse_float()?;
                if g <= 0.0 {
                    return Err(self.error(
                        start.to(self.last_span),
                        "gamma value must be positive.",
                        "not positive",
                    ));
                }
                node.gamma = Some(Some(g));
            }
        }
        let items = if material {
            "a material_map item (map_type, interpolate, once, repeat, offset) or `texture`"
        } else if pattern {
            "an image_pattern item (map_type, interpolate, once, repeat, offset, use_colour, use_index, use_alpha)"
        } else if bump {
            "a bump_map item (map_type, interpolate, once, repeat, offset, bump_size, use_colour, use_index)"
        } else {
            "an image_map item (map_type, interpolate, once, repeat, offset, filter all, transmit all)"
        };
        loop {
            let t = *self.peek()?;
            let Some(word) = self.peek_ident()? else {
                self.close_or_expected(keyword, || items.to_string())?;
                return Ok(node);
            };
            if material && word == "texture" {
                return Ok(node);
            }
            match word {
                "bump_size" if bump => {
                    self.next()?;
                    node.bump_size = Some(self.parse_float()?);
                }
                "use_index" | "use_colour" | "use_color" if bump || pattern => {
                    self.next()?;
                    node.use_index = word == "use_index";
                    node.use_alpha = false;
                }
                "use_alpha" if pattern => {
                    self.next()?;
                    node.use_alpha = true;
                    node.use_index = false;
                }
                "map_type" | "interpolate" => {
                    self.next()?;
                    let start = self.peek()?.span;
                    let v = self.parse_float()?.trunc();
                    let span = start.to(self.last_span);
                    if word == "map_type" {
                        if ![0.0, 1.0, 2.0, 5.0].contains(&v) {
                            return Err(self.error(
                                span,
                                format!("map_type {v} is not supported (0 planar, 1 spherical, 2 cylindrical, 5 torus)"),
                                "0, 1, 2 or 5",
                            ));
                        }
                        node.map_type = Some(v);
                    } else {
                        if ![0.0, 2.0, 4.0].contains(&v) {
                            return Err(self.error(
                                span,
                                format!("interpolate {v} is not supported (2 bilinear, 4 normalised distance)"),
                                "2 or 4",
                            ));
                        }
                        node.interpolate = Some(v);
                    }
                }
                "once" => {
                    self.next()?;
                    node.once = true;
                }
                "repeat" => {
                    self.next()?;
                    let start = self.peek()?.span;
                    let r = self.parse_uv()?;
                    if r.x <= 0.0 || r.y <= 0.0 {
                        return Err(self.error(
                            start.to(self.last_span),
                            "Zero or Negative Image Repeat Vector.",
                            "both above 0",
                        ));
                    }
                    node.repeat = Some([r.x, r.y]);
                }
                "offset" => {
                    self.next()?;
                    let o = self.parse_uv()?;
                    node.offset = Some([o.x, o.y]);
                }
                "filter" | "transmit" if !bump && !pattern && !material => {
                    self.next()?;
                    let transmit = word == "transmit";
                    if self.peek_ident()? != Some("all") {
                        // One palette entry (`Parse_Image_Map`): its register, a comma,
                        // the value.
                        let index = (self.parse_float()? + 0.01) as i64;
                        self.eat_punct(',')?;
                        let value = self.parse_float()?;
                        node.palette_ops.push(crate::sdl::ast::PaletteOp {
                            transmit,
                            index,
                            value,
                            span: t.span.to(self.last_span),
                        });
                        continue;
                    }
                    self.next()?;
                    let v = self.parse_float()?;
                    // An `all` sets every entry: the entries set before it are overridden.
                    node.palette_ops.retain(|op| op.transmit != transmit);
                    if transmit {
                        node.transmit_all = Some(v);
                    } else {
                        node.filter_all = Some(v);
                    }
                }
                _ => {
                    return Err(self.expected(t, &format!("{items} or `}}`")));
                }
            }
        }
    }

    /// `normal { ... }` after the keyword.
    pub(super) fn parse_normal(&mut self) -> PResult<NormalNode> {
        self.expect_punct('{', "after `normal`")?;
        self.parse_normal_items('}')
    }

    /// Normal items up to and with `close` (`}` for a block, `]` for a normal map entry,
    /// which holds a normal's body without braces; POV-Ray's `Parse_Tnormal`).
    fn parse_normal_items(&mut self, close: char) -> PResult<NormalNode> {
        let mut node = NormalNode {
            default: self.default_texture.clone(),
            ..NormalNode::default()
        };
        if let Some(Value::Normal(n)) =
            self.leading_identifier(|v| matches!(v, Value::Normal(_)))?
        {
            node = n;
        }
        loop {
            let t = *self.peek()?;
            let Some(word) = self.peek_ident()? else {
                if close == ']' {
                    self.expect_punct(']', "to close the normal map entry")?;
                } else {
                    self.close_or_expected("normal", || expected(Role::NormalItem))?;
                }
                return Ok(node);
            };
            let special = match word {
                "bumps" => Some(NormalPatternNode::Bumps),
                "dents" => Some(NormalPatternNode::Dents),
                "wrinkles" => Some(NormalPatternNode::Wrinkles),
                "ripples" => Some(NormalPatternNode::Ripples),
                "waves" => Some(NormalPatternNode::Waves),
                "quilted" => Some(NormalPatternNode::Quilted),
                "facets" => Some(NormalPatternNode::Facets),
                _ => None,
            };
            if word == "bump_map" {
                self.next()?;
                let image = self.parse_image_block("bump_map")?;
                let item = NormalItem::Pattern(
                    NormalPatternNode::BumpMap(image),
                    self.parse_normal_amount()?,
                );
                node.items
                    .push(Spanned::new(item, t.span.to(self.last_span)));
                continue;
            }
            // image_map is a pigment.
            let block = matches!(
                word,
                "checker" | "hexagon" | "brick" | "square" | "triangular" | "cubic"
            );
            let generic = !block && word != "image_map" && PIGMENT_PATTERNS.contains(&word);
            let item = if let Some(k) = special {
                self.next()?;
                NormalItem::Pattern(k, self.parse_normal_amount()?)
            } else if block {
                // Without a list of normals a block pattern is a height field of its colour
                // index (`Parse_Blend_List` gives no map); with one it is a normal map.
                self.next()?;
                let pattern = match word {
                    "checker" => PatternNode::Checker(Vec::new()),
                    "hexagon" => PatternNode::Hexagon(Vec::new()),
                    "square" => PatternNode::Square(Vec::new()),
                    "triangular" => PatternNode::Triangular(Vec::new()),
                    "cubic" => PatternNode::Cubic(Vec::new()),
                    _ => PatternNode::Brick(Vec::new()),
                };
                let count = match word {
                    "hexagon" => 3,
                    "square" => 4,
                    "triangular" | "cubic" => 6,
                    _ => 2,
                };
                if self.peek_ident()? == Some("normal") {
                    // A list of normals (`Parse_Blend_List` of `NORMAL_TYPE`): each
                    // `normal { … }` and an optional comma, at most `count`.
                    node.items.push(Spanned::new(
                        NormalItem::Pattern(NormalPatternNode::Value(pattern), None),
                        t.span.to(self.last_span),
                    ));
                    let (list, span) =
                        self.parse_blend_list("normal", count, |p| p.parse_normal())?;
                    node.items
                        .push(Spanned::new(NormalItem::NormalList(list), span));
                    // The bump amount may still follow the list.
                    let s = self.peek()?.span;
                    if let Some(a) = self.parse_normal_amount()? {
                        node.items
                            .push(Spanned::new(NormalItem::BumpSize(a), s.to(self.last_span)));
                    }
                    continue;
                }
                NormalItem::Pattern(
                    NormalPatternNode::Value(pattern),
                    self.parse_normal_amount()?,
                )
            } else if generic {
                let Some(pattern) = self.parse_pigment_pattern(word)? else {
                    unreachable!("a pigment pattern word")
                };
                NormalItem::Pattern(
                    NormalPatternNode::Value(pattern),
                    self.parse_normal_amount()?,
                )
            } else if word == "normal_map" {
                self.next()?;
                let average = node
                    .items
                    .iter()
                    .rev()
                    .find_map(|i| match &i.value {
                        NormalItem::Pattern(p, _) => {
                            Some(*p == NormalPatternNode::Value(PatternNode::Average))
                        }
                        _ => None,
                    })
                    .unwrap_or(false);
                NormalItem::NormalMap(self.parse_normal_map(average)?)
            } else if word == "slope_map" {
                self.next()?;
                NormalItem::SlopeMap(self.parse_slope_map()?)
            } else if word == "no_bump_scale" {
                self.next()?;
                NormalItem::NoBumpScale
            } else if word == "bump_size" {
                self.next()?;
                NormalItem::BumpSize(self.parse_float()?)
            } else if let Some(m) = self.parse_pattern_modifier(word)? {
                NormalItem::Modifier(m)
            } else if let Some(op) = self.parse_transform(word)? {
                NormalItem::Transform(op)
            } else {
                return Err(self.expected(t, &format!("{} or `}}`", expected(Role::NormalItem))));
            };
            node.items
                .push(Spanned::new(item, t.span.to(self.last_span)));
        }
    }

    /// The optional bump amount after a normal pattern (`Parse_Comma` then `Allow_Float`:
    /// `bumps 0.3`, `gradient x, 5.6`).
    fn parse_normal_amount(&mut self) -> PResult<Option<f64>> {
        if self.peek()?.kind.is_punct(',') {
            self.next()?;
        }
        Ok(if self.starts_float()? {
            Some(self.parse_float()?)
        } else {
            None
        })
    }

    /// `warp { … }` after the keyword (POV-Ray's `Parse_Warp`).
    fn parse_warp(&mut self) -> PResult<WarpNode> {
        self.expect_punct('{', "after `warp`")?;
        let t = self.next()?;
        let word = match t.kind {
            TokenKind::Ident(w) => w,
            _ => return Err(self.expected(t, "a warp type (turbulence, repeat, black_hole, cylindrical, spherical, toroidal, planar, cubic)")),
        };
        let node = match word {
            "turbulence" => {
                let amount = self.parse_vector()?;
                let (mut octaves, mut omega, mut lambda) = (None, None, None);
                loop {
                    match self.peek_ident()? {
                        Some("octaves") => {
                            self.next()?;
                            octaves = Some(self.parse_float()?);
                        }
                        Some("omega") => {
                            self.next()?;
                            omega = Some(self.parse_float()?);
                        }
                        Some("lambda") => {
                            self.next()?;
                            lambda = Some(self.parse_float()?);
                        }
                        _ => break,
                    }
                }
                WarpNode::Turbulence {
                    amount,
                    octaves,
                    omega,
                    lambda,
                }
            }
            "repeat" => {
                let start = self.peek()?.span;
                let vector = self.parse_vector()?;
                let span = start.to(self.last_span);
                let axes = [vector.x, vector.y, vector.z]
                    .iter()
                    .filter(|c| **c != 0.0)
                    .count();
                if axes == 0 {
                    return Err(self.error(span, "No axis specified in repeat.", "zero vector"));
                }
                if axes > 1 {
                    return Err(self.error(
                        span,
                        "Can only repeat along 1 axis.",
                        "more than one axis",
                    ));
                }
                let (mut offset, mut flip) = (glam::DVec3::ZERO, glam::DVec3::ZERO);
                loop {
                    match self.peek_ident()? {
                        Some("offset") => {
                            self.next()?;
                            offset = self.parse_vector()?;
                        }
                        Some("flip") => {
                            self.next()?;
                            flip = self.parse_vector()?;
                        }
                        _ => break,
                    }
                }
                WarpNode::Repeat {
                    vector,
                    offset,
                    flip,
                }
            }
            "black_hole" => {
                let centre = self.parse_vector()?;
                self.eat_punct(',')?;
                let radius = self.parse_float()?;
                let mut node = WarpNode::BlackHole {
                    centre,
                    radius,
                    strength: 1.0,
                    falloff: 2.0,
                    inverse: false,
                    kind: 0.0,
                    repeat: None,
                    turbulence: None,
                };
                let WarpNode::BlackHole {
                    strength,
                    falloff,
                    inverse,
                    kind,
                    repeat,
                    turbulence,
                    ..
                } = &mut node
                else {
                    unreachable!()
                };
                loop {
                    match self.peek_ident()? {
                        Some("strength") => {
                            self.next()?;
                            *strength = self.parse_float()?;
                        }
                        Some("falloff") => {
                            self.next()?;
                            *falloff = self.parse_float()?;
                        }
                        Some("inverse") => {
                            self.next()?;
                            *inverse = true;
                        }
                        Some("type") => {
                            self.next()?;
                            *kind = self.parse_float()?;
                        }
                        Some("repeat") => {
                            self.next()?;
                            *repeat = Some(self.parse_vector()?);
                        }
                        Some("turbulence") => {
                            self.next()?;
                            *turbulence = Some(self.parse_vector()?);
                        }
                        _ => break,
                    }
                }
                node
            }
            "cylindrical" | "spherical" | "toroidal" => {
                let kind = match word {
                    "cylindrical" => MappingWarp::Cylindrical,
                    "spherical" => MappingWarp::Spherical,
                    _ => MappingWarp::Toroidal,
                };
                let (mut orientation, mut dist_exp, mut major_radius) = (glam::DVec3::Z, 0.0, 1.0);
                loop {
                    match self.peek_ident()? {
                        Some("orientation") => {
                            self.next()?;
                            orientation = self.parse_vector()?.normalize();
                        }
                        Some("dist_exp") => {
                            self.next()?;
                            dist_exp = self.parse_float()?;
                        }
                        Some("major_radius") if kind == MappingWarp::Toroidal => {
                            self.next()?;
                            major_radius = self.parse_float()?;
                        }
                        _ => break,
                    }
                }
                WarpNode::Mapping {
                    kind,
                    orientation,
                    dist_exp,
                    major_radius,
                }
            }
            "planar" => {
                let (mut orientation, mut offset) = (glam::DVec3::Z, 0.0);
                if !self.peek()?.kind.is_punct('}') {
                    orientation = self.parse_vector()?.normalize();
                    self.eat_punct(',')?;
                    offset = self.parse_float()?;
                }
                WarpNode::Planar {
                    orientation,
                    offset,
                }
            }
            "cubic" => WarpNode::Cubic,
            _ => {
                return Err(self.expected(
                    t,
                    "a warp type (turbulence, repeat, black_hole, cylindrical, spherical, toroidal, planar, cubic)",
                ));
            }
        };
        self.expect_punct('}', "to close `warp`")?;
        Ok(node)
    }

    /// `normal_map { [v NORMAL_BODY] … }` after the keyword (`Parse_Blend_Map` of
    /// `NORMAL_TYPE`); in an `average` the weight `v` may be left out (1).
    fn parse_normal_map(&mut self, average: bool) -> PResult<Vec<(f64, NormalNode)>> {
        self.parse_blend_map(
            "normal_map",
            "a normal map entry `[value normal body]`",
            average,
            Self::parse_normal_items,
        )
    }

    /// `slope_map { [v <height, slope>] … }` after the keyword (`Parse_Blend_Map` of
    /// `SLOPE_TYPE`).
    fn parse_slope_map(&mut self) -> PResult<Vec<(f64, [f64; 2])>> {
        self.parse_map_entries(
            "slope_map",
            "a slope map entry `[value <height, slope>]`",
            |p| {
                let v = p.parse_float()?;
                p.eat_punct(',')?;
                let ps = p.parse_uv()?;
                p.expect_punct(']', "to close the slope map entry")?;
                Ok((v, [ps.x, ps.y]))
            },
        )
    }

    /// The `{ [ … ] … }` of a map after its keyword `keyword` (POV-Ray's `Parse_Blend_Map`):
    /// `entry` reads what follows each `[`, its `]` included; at least one entry.
    /// The list of a block pattern (POV-Ray `Parse_Blend_List`): up to `count` blocks
    /// introduced by `keyword` (`pigment`, `normal`, `texture`), each read by `item` after
    /// the keyword and followed by an optional comma; with the span they cover.
    pub(super) fn parse_blend_list<T>(
        &mut self,
        keyword: &str,
        count: usize,
        mut item: impl FnMut(&mut Self) -> PResult<T>,
    ) -> PResult<(Vec<T>, Span)> {
        let start = self.peek()?.span;
        let mut list = Vec::new();
        while list.len() < count && self.peek_ident()? == Some(keyword) {
            self.next()?;
            list.push(item(self)?);
            self.eat_punct(',')?;
        }
        Ok((list, start.to(self.last_span)))
    }

    /// A map of bodies (POV-Ray `Parse_Blend_Map`): `[v BODY] …` after `keyword`, each
    /// body read by `body` up to its `]`; in an `average` the value `v` may be left out
    /// (1). `what` names an entry in messages.
    pub(super) fn parse_blend_map<T>(
        &mut self,
        keyword: &str,
        what: &str,
        average: bool,
        body: fn(&mut Self, char) -> PResult<T>,
    ) -> PResult<Vec<(f64, T)>> {
        self.parse_map_entries(keyword, what, |p| {
            let v = if average && !p.starts_float()? {
                1.0
            } else {
                p.parse_float()?
            };
            p.eat_punct(',')?;
            Ok((v, body(p, ']')?))
        })
    }

    pub(super) fn parse_map_entries<T>(
        &mut self,
        keyword: &str,
        what: &str,
        mut entry: impl FnMut(&mut Self) -> PResult<T>,
    ) -> PResult<Vec<T>> {
        self.expect_punct_with('{', || format!("after `{keyword}`"))?;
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
                TokenKind::Punct('[') => out.push(entry(self)?),
                _ => return Err(self.expected(t, &format!("{what} or `}}`"))),
            }
        }
    }
}
