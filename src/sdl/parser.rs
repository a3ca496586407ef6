//! The evaluating parser: pulls tokens from the lexer, evaluates expressions and `#declare`
//! as it goes (as POV-Ray does) and builds the syntax tree.

use std::collections::HashMap;

use glam::DVec3;

use super::ast::*;
use super::diagnostic::{SourceFile, SyntaxError};
use super::expr::{BinOp, Value};
use super::keywords::{is_unsupported_directive, is_unsupported_keyword};
use super::lexer::Lexer;
use super::token::{Span, Token, TokenKind};

/// What the scene text can ask of its surroundings while parsing.
#[derive(Debug, Clone, Copy)]
pub struct ParseContext {
    /// Value of the `image_width` keyword (the `+W` size).
    pub image_width: f64,
    /// Value of the `image_height` keyword (the `+H` size).
    pub image_height: f64,
}

impl Default for ParseContext {
    fn default() -> Self {
        ParseContext {
            image_width: 800.0,
            image_height: 600.0,
        }
    }
}

type PResult<T> = Result<T, Box<SyntaxError>>;

/// Parses a whole scene file into its syntax tree.
pub fn parse_scene(file: &SourceFile, ctx: ParseContext) -> Result<SceneFile, Box<SyntaxError>> {
    let text = file.text.clone();
    let mut p = Parser {
        file,
        lexer: Lexer::new(&text),
        peeked: None,
        last_span: Span::default(),
        symbols: HashMap::new(),
        ctx,
        scene: SceneFile::default(),
    };
    p.parse_file()?;
    Ok(p.scene)
}

/// Parser state over one file.
struct Parser<'f, 'a> {
    file: &'f SourceFile,
    lexer: Lexer<'a>,
    peeked: Option<Token<'a>>,
    last_span: Span,
    symbols: HashMap<String, Value>,
    ctx: ParseContext,
    scene: SceneFile,
}

/// Words that start or modify a colour.
const COLOUR_WORDS: &[&str] = &[
    "color", "colour", "rgb", "rgbf", "rgbt", "rgbft", "red", "green", "blue", "filter", "transmit",
];

impl<'a> Parser<'_, 'a> {
    // ----- token plumbing -------------------------------------------------------------

    fn peek(&mut self) -> PResult<Token<'a>> {
        if let Some(t) = self.peeked {
            return Ok(t);
        }
        let t = self
            .lexer
            .next_token()
            .map_err(|e| Box::new(SyntaxError::new(self.file, e.span, e.message, "here")))?;
        self.peeked = Some(t);
        Ok(t)
    }

    fn next(&mut self) -> PResult<Token<'a>> {
        let t = self.peek()?;
        self.peeked = None;
        self.last_span = t.span;
        Ok(t)
    }

    fn error(
        &self,
        span: Span,
        message: impl Into<String>,
        label: impl Into<String>,
    ) -> Box<SyntaxError> {
        Box::new(SyntaxError::new(self.file, span, message, label))
    }

    /// "expected X, found Y" at token `t`, naming unsupported POV-Ray keywords as such.
    fn expected(&self, t: Token<'a>, what: &str) -> Box<SyntaxError> {
        if let TokenKind::Ident(word) = t.kind
            && is_unsupported_keyword(word)
        {
            return self
                .error(
                    t.span,
                    format!(
                        "`{word}` is a POV-Ray keyword that povrs does not support yet (expected {what})"
                    ),
                    "not supported yet",
                );
        }
        self.error(
            t.span,
            format!("expected {what}, found {}", t.kind.describe()),
            format!("unexpected {}", t.kind.describe()),
        )
    }

    fn expect_punct(&mut self, c: char, context: &str) -> PResult<Span> {
        let t = self.next()?;
        if t.kind == TokenKind::Punct(c) {
            Ok(t.span)
        } else {
            Err(self.expected(t, &format!("`{c}` {context}")))
        }
    }

    fn eat_punct(&mut self, c: char) -> PResult<bool> {
        if self.peek()?.kind == TokenKind::Punct(c) {
            self.next()?;
            Ok(true)
        } else {
            Ok(false)
        }
    }

    fn peek_ident(&mut self) -> PResult<Option<&'a str>> {
        Ok(match self.peek()?.kind {
            TokenKind::Ident(s) => Some(s),
            _ => None,
        })
    }

    // ----- top level -------------------------------------------------------------------

    fn parse_file(&mut self) -> PResult<()> {
        loop {
            let t = self.next()?;
            let start = t.span;
            let item = match t.kind {
                TokenKind::Eof => return Ok(()),
                TokenKind::Directive(d) => {
                    self.parse_directive(d, t)?;
                    continue;
                }
                TokenKind::Ident("camera") => Item::Camera(self.parse_camera()?),
                TokenKind::Ident("light_source") => Item::LightSource(self.parse_light()?),
                TokenKind::Ident("sphere") => Item::Object(self.parse_sphere()?),
                TokenKind::Ident("global_settings") => {
                    Item::GlobalSettings(self.parse_global_settings()?)
                }
                TokenKind::Ident("background") => {
                    self.expect_punct('{', "after `background`")?;
                    let c = self.parse_colour()?;
                    self.expect_punct('}', "to close `background`")?;
                    Item::Background(c)
                }
                TokenKind::Ident(word) if self.symbols.contains_key(word) => {
                    return Err(self.error(
                        t.span,
                        format!(
                            "`{word}` is {} identifier and cannot stand alone as a scene statement",
                            self.symbols[word].kind_name()
                        ),
                        "not an object",
                    ));
                }
                _ => {
                    return Err(self.expected(
                        t,
                        "a scene statement (camera, light_source, sphere, background, global_settings, #declare, #version)",
                    ));
                }
            };
            let span = start.to(self.last_span);
            self.scene.items.push(Spanned::new(item, span));
        }
    }

    fn parse_directive(&mut self, name: &str, t: Token<'a>) -> PResult<()> {
        match name {
            "version" => {
                let v = self.parse_float()?;
                self.expect_punct(';', "after the `#version` number")?;
                self.scene.version = Some(v);
                Ok(())
            }
            "declare" | "local" => {
                let id = self.next()?;
                let TokenKind::Ident(word) = id.kind else {
                    return Err(self.expected(id, &format!("an identifier after `#{name}`")));
                };
                if is_unsupported_keyword(word) || is_reserved(word) {
                    return Err(self.error(
                        id.span,
                        format!("`{word}` is a reserved word and cannot be declared"),
                        "reserved word",
                    ));
                }
                self.expect_punct('=', &format!("after `#{name} {word}`"))?;
                let value = self.parse_declared_value()?;
                self.expect_punct(';', "after the declared value")?;
                self.symbols.insert(word.to_string(), value);
                Ok(())
            }
            _ if is_unsupported_directive(name) => Err(self.error(
                t.span,
                format!("`#{name}` is a POV-Ray directive that povrs does not support yet"),
                "not supported yet",
            )),
            _ => Err(self.error(
                t.span,
                format!(
                    "unknown directive `#{name}` (expected `#declare`, `#local` or `#version`)"
                ),
                "unknown directive",
            )),
        }
    }

    /// Right-hand side of `#declare`: a colour, float or vector.
    fn parse_declared_value(&mut self) -> PResult<Value> {
        let t = self.peek()?;
        if let TokenKind::Ident(w) = t.kind
            && COLOUR_WORDS.contains(&w)
        {
            return Ok(Value::from_colour(self.parse_colour()?));
        }
        if let TokenKind::Ident(w) = t.kind
            && matches!(
                w,
                "pigment" | "finish" | "texture" | "sphere" | "camera" | "light_source"
            )
        {
            return Err(self.error(
                t.span,
                format!(
                    "declaring a `{w}` is not supported yet (only floats, vectors and colours)"
                ),
                "not supported yet",
            ));
        }
        self.parse_expr()
    }

    // ----- expressions -----------------------------------------------------------------

    fn parse_expr(&mut self) -> PResult<Value> {
        let mut lhs = self.parse_term()?;
        loop {
            let op = match self.peek()?.kind {
                TokenKind::Punct('+') => BinOp::Add,
                TokenKind::Punct('-') => BinOp::Sub,
                _ => return Ok(lhs),
            };
            self.next()?;
            let rhs = self.parse_term()?;
            lhs = lhs.binary(op, rhs).expect("only division fails");
        }
    }

    fn parse_term(&mut self) -> PResult<Value> {
        let mut lhs = self.parse_unary()?;
        loop {
            let (op, span) = match self.peek()? {
                Token {
                    kind: TokenKind::Punct('*'),
                    span,
                } => (BinOp::Mul, span),
                Token {
                    kind: TokenKind::Punct('/'),
                    span,
                } => (BinOp::Div, span),
                _ => return Ok(lhs),
            };
            self.next()?;
            let rhs = self.parse_unary()?;
            lhs = lhs.binary(op, rhs).ok_or_else(|| {
                self.error(
                    span.to(self.last_span),
                    "division by zero",
                    "divides by zero",
                )
            })?;
        }
    }

    fn parse_unary(&mut self) -> PResult<Value> {
        match self.peek()?.kind {
            TokenKind::Punct('-') => {
                self.next()?;
                Ok(self.parse_unary()?.negated())
            }
            TokenKind::Punct('+') => {
                self.next()?;
                self.parse_unary()
            }
            _ => self.parse_primary(),
        }
    }

    fn parse_primary(&mut self) -> PResult<Value> {
        let t = self.next()?;
        match t.kind {
            TokenKind::Number(x) => Ok(Value::float(x)),
            TokenKind::Punct('(') => {
                let v = self.parse_expr()?;
                self.expect_punct(')', "to close the parenthesis")?;
                Ok(v)
            }
            TokenKind::Punct('<') => {
                let mut comps = vec![self.parse_float_in_vector()?];
                while self.eat_punct(',')? {
                    comps.push(self.parse_float_in_vector()?);
                }
                let close = self.next()?;
                if close.kind != TokenKind::Punct('>') {
                    return Err(self.expected(close, "`,` or `>` in a vector"));
                }
                if !(2..=5).contains(&comps.len()) {
                    return Err(self.error(
                        t.span.to(close.span),
                        format!(
                            "a vector has 2 to 5 components, this one has {}",
                            comps.len()
                        ),
                        "wrong number of components",
                    ));
                }
                let mut v = [0.0; 5];
                v[..comps.len()].copy_from_slice(&comps);
                Ok(Value {
                    n: comps.len(),
                    v,
                    colour: false,
                })
            }
            TokenKind::Ident(word) => self.parse_identifier_value(word, t),
            _ => Err(self.expected(t, "a number, vector or identifier")),
        }
    }

    fn parse_float_in_vector(&mut self) -> PResult<f64> {
        let start = self.peek()?.span;
        let v = self.parse_expr()?;
        if v.n != 1 {
            return Err(self.error(
                start.to(self.last_span),
                format!(
                    "expected a float as vector component, found {}",
                    v.kind_name()
                ),
                "expected a float",
            ));
        }
        Ok(v.v[0])
    }

    fn parse_identifier_value(&mut self, word: &str, t: Token<'a>) -> PResult<Value> {
        if let Some(v) = self.symbols.get(word) {
            return Ok(*v);
        }
        Ok(match word {
            "x" => Value::vector(DVec3::X),
            "y" => Value::vector(DVec3::Y),
            "z" => Value::vector(DVec3::Z),
            "t" => Value {
                n: 4,
                v: [0.0, 0.0, 0.0, 1.0, 0.0],
                colour: false,
            },
            "u" => Value {
                n: 2,
                v: [1.0, 0.0, 0.0, 0.0, 0.0],
                colour: false,
            },
            "v" => Value {
                n: 2,
                v: [0.0, 1.0, 0.0, 0.0, 0.0],
                colour: false,
            },
            "pi" => Value::float(std::f64::consts::PI),
            "tau" => Value::float(std::f64::consts::TAU),
            "true" | "yes" | "on" => Value::float(1.0),
            "false" | "no" | "off" => Value::float(0.0),
            "image_width" => Value::float(self.ctx.image_width),
            "image_height" => Value::float(self.ctx.image_height),
            w if COLOUR_WORDS.contains(&w) => {
                // A colour inside an expression (`rgb 1 * 0.5` or `(rgb x) + ...`): give the
                // keyword back and read the whole colour.
                debug_assert!(self.peeked.is_none());
                self.peeked = Some(t);
                return Ok(Value::from_colour(self.parse_colour()?));
            }
            w => {
                if let Some(f) = self.parse_function(w, t)? {
                    return Ok(f);
                }
                if is_unsupported_keyword(w) {
                    return Err(self.error(
                        t.span,
                        format!("`{w}` is a POV-Ray keyword that povrs does not support yet"),
                        "not supported yet",
                    ));
                }
                return Err(self.error(
                    t.span,
                    format!(
                        "undeclared identifier `{w}` (expected a number, vector or declared name)"
                    ),
                    "not declared",
                ));
            }
        })
    }

    /// Built-in float and vector functions (`sqrt(2)`, `vlength(v)` ...).
    fn parse_function(&mut self, name: &str, t: Token<'a>) -> PResult<Option<Value>> {
        let arity: &[usize] = match name {
            "abs" | "sqrt" | "sin" | "cos" | "tan" | "asin" | "acos" | "atan" | "exp" | "log"
            | "ln" | "floor" | "ceil" | "int" | "radians" | "degrees" | "vlength"
            | "vnormalize" => &[1],
            "atan2" | "pow" | "mod" | "vdot" | "vcross" => &[2],
            "min" | "max" => &[1, usize::MAX],
            _ => return Ok(None),
        };
        self.expect_punct('(', &format!("after `{name}`"))?;
        let mut args = vec![self.parse_expr()?];
        while self.eat_punct(',')? {
            args.push(self.parse_expr()?);
        }
        self.expect_punct(')', &format!("to close `{name}(`"))?;
        let span = t.span.to(self.last_span);
        let ok = if arity.len() == 1 {
            args.len() == arity[0]
        } else {
            args.len() >= arity[0]
        };
        if !ok {
            return Err(self.error(
                span,
                format!(
                    "`{name}` takes {} argument(s), {} given",
                    arity[0],
                    args.len()
                ),
                "wrong number of arguments",
            ));
        }
        let vector_args = matches!(name, "vlength" | "vnormalize" | "vdot" | "vcross");
        for a in &args {
            if !vector_args && a.n != 1 {
                return Err(self.error(
                    span,
                    format!("`{name}` expects float arguments, found {}", a.kind_name()),
                    "expected a float",
                ));
            }
        }
        let f = |i: usize| args[i].v[0];
        let vecs = |i: usize| args[i].as_vector();
        Ok(Some(match name {
            "abs" => Value::float(f(0).abs()),
            "sqrt" => Value::float(f(0).sqrt()),
            "sin" => Value::float(f(0).sin()),
            "cos" => Value::float(f(0).cos()),
            "tan" => Value::float(f(0).tan()),
            "asin" => Value::float(f(0).asin()),
            "acos" => Value::float(f(0).acos()),
            "atan" => Value::float(f(0).atan()),
            "exp" => Value::float(f(0).exp()),
            "log" => Value::float(f(0).log10()),
            "ln" => Value::float(f(0).ln()),
            "floor" => Value::float(f(0).floor()),
            "ceil" => Value::float(f(0).ceil()),
            "int" => Value::float(f(0).trunc()),
            "radians" => Value::float(f(0).to_radians()),
            "degrees" => Value::float(f(0).to_degrees()),
            "atan2" => Value::float(f(0).atan2(f(1))),
            "pow" => Value::float(f(0).powf(f(1))),
            "mod" => Value::float(f(0) % f(1)),
            "min" => Value::float(args.iter().map(|a| a.v[0]).fold(f64::INFINITY, f64::min)),
            "max" => Value::float(
                args.iter()
                    .map(|a| a.v[0])
                    .fold(f64::NEG_INFINITY, f64::max),
            ),
            "vlength" => Value::float(vecs(0).length()),
            "vnormalize" => Value::vector(vecs(0).normalize_or_zero()),
            "vdot" => Value::float(vecs(0).dot(vecs(1))),
            "vcross" => Value::vector(vecs(0).cross(vecs(1))),
            _ => unreachable!("arity table covers every name"),
        }))
    }

    fn parse_float(&mut self) -> PResult<f64> {
        let start = self.peek()?.span;
        let v = self.parse_expr()?;
        if v.n != 1 {
            return Err(self.error(
                start.to(self.last_span),
                format!("expected a float, found {}", v.kind_name()),
                "expected a float",
            ));
        }
        Ok(v.v[0])
    }

    fn parse_vector(&mut self) -> PResult<DVec3> {
        let start = self.peek()?.span;
        let v = self.parse_expr()?;
        if v.n > 3 {
            return Err(self.error(
                start.to(self.last_span),
                format!("expected a vector, found {}", v.kind_name()),
                "expected a 3-D vector",
            ));
        }
        Ok(v.as_vector())
    }

    /// A colour in any of POV-Ray's forms: `color`/`colour` (optional), then `rgb`, `rgbf`,
    /// `rgbt`, `rgbft` with a vector or float, or an expression (declared colour, vector,
    /// float), followed by any number of `red`/`green`/`blue`/`filter`/`transmit` F.
    fn parse_colour(&mut self) -> PResult<ColourValue> {
        let start = self.peek()?.span;
        if matches!(self.peek_ident()?, Some("color" | "colour")) {
            self.next()?;
        }
        let mut colour = ColourValue::default();
        let mut any = false;
        loop {
            let word = self.peek_ident()?;
            match word {
                Some(kw @ ("rgb" | "rgbf" | "rgbt" | "rgbft")) => {
                    let kw_tok = self.next()?;
                    let v_start = self.peek()?.span;
                    let v = self.parse_expr()?;
                    let want = match kw {
                        "rgb" => 3,
                        "rgbft" => 5,
                        _ => 4,
                    };
                    if v.n != 1 && v.n != want {
                        return Err(self.error(
                            v_start.to(self.last_span),
                            format!(
                                "`{kw}` needs a {want}-component vector or a float, found {}",
                                v.kind_name()
                            ),
                            format!("expected <{want} components>"),
                        ));
                    }
                    let c = if v.n == 1 { [v.v[0]; 5] } else { v.v };
                    let mut out = [c[0], c[1], c[2], 0.0, 0.0];
                    match kw {
                        "rgbf" => out[3] = c[3],
                        "rgbt" => out[4] = c[3],
                        "rgbft" => {
                            out[3] = c[3];
                            out[4] = c[4];
                        }
                        _ => {}
                    }
                    let _ = kw_tok;
                    colour = ColourValue(out);
                }
                Some(ch @ ("red" | "green" | "blue" | "filter" | "transmit")) => {
                    self.next()?;
                    let x = self.parse_float()?;
                    let i = ["red", "green", "blue", "filter", "transmit"]
                        .iter()
                        .position(|c| *c == ch)
                        .expect("listed");
                    colour.0[i] = x;
                }
                _ => {
                    if any {
                        break;
                    }
                    let t = self.peek()?;
                    let starts_expr = match t.kind {
                        TokenKind::Number(_) => true,
                        TokenKind::Punct('<' | '(' | '-' | '+') => true,
                        TokenKind::Ident(w) => self.symbols.contains_key(w) || w == "pi",
                        _ => false,
                    };
                    if !starts_expr {
                        return Err(self.expected(
                            t,
                            "a colour (rgb <r,g,b>, color red R ..., a declared colour)",
                        ));
                    }
                    let v = self.parse_expr()?;
                    if v.n == 2 {
                        return Err(self.error(
                            start.to(self.last_span),
                            "expected a colour, found a 2-D vector",
                            "expected a colour",
                        ));
                    }
                    colour = v.as_colour();
                }
            }
            any = true;
        }
        Ok(colour)
    }

    fn parse_transform(&mut self, word: &str) -> PResult<Option<TransformOp>> {
        Ok(match word {
            "scale" => {
                self.next()?;
                let start = self.peek()?.span;
                let mut s = self.parse_vector()?;
                for c in [&mut s.x, &mut s.y, &mut s.z] {
                    if *c == 0.0 {
                        *c = 1.0;
                        self.warn(start.to(self.last_span), "scale by 0.0 changed to 1.0");
                    }
                }
                Some(TransformOp::Scale(s))
            }
            "rotate" => {
                self.next()?;
                Some(TransformOp::Rotate(self.parse_vector()?))
            }
            "translate" => {
                self.next()?;
                Some(TransformOp::Translate(self.parse_vector()?))
            }
            _ => None,
        })
    }

    fn warn(&mut self, span: Span, message: impl Into<String>) {
        self.scene.warnings.push(Spanned::new(message.into(), span));
    }

    /// Reads `}` or reports what was expected inside `block`.
    fn close_or_expected(&mut self, block: &str, expected: &str) -> PResult<bool> {
        let t = self.peek()?;
        if t.kind == TokenKind::Punct('}') {
            self.next()?;
            return Ok(true);
        }
        if t.kind == TokenKind::Eof {
            return Err(self.error(
                t.span,
                format!("unexpected end of file inside `{block}`: missing `}}`"),
                "missing `}`",
            ));
        }
        Err(self.expected(t, &format!("{expected} or `}}` in `{block}`")))
    }

    // ----- statements ------------------------------------------------------------------

    fn parse_camera(&mut self) -> PResult<Vec<Spanned<CameraItem>>> {
        self.expect_punct('{', "after `camera`")?;
        let mut items = Vec::new();
        let mut first = true;
        loop {
            let t = self.peek()?;
            let Some(word) = self.peek_ident()? else {
                self.close_or_expected("camera", "a camera item (location, look_at, direction, up, right, sky, angle, transforms)")?;
                return Ok(items);
            };
            let item = match word {
                "perspective" => {
                    if !first {
                        return Err(self.error(
                            t.span,
                            "the camera type `perspective` must come first inside `camera { }`",
                            "must be first",
                        ));
                    }
                    self.next()?;
                    CameraItem::Perspective
                }
                "location" | "look_at" | "direction" | "up" | "right" | "sky" => {
                    self.next()?;
                    let v = self.parse_vector()?;
                    match word {
                        "location" => CameraItem::Location(v),
                        "look_at" => CameraItem::LookAt(v),
                        "direction" => CameraItem::Direction(v),
                        "up" => CameraItem::Up(v),
                        "right" => CameraItem::Right(v),
                        _ => CameraItem::Sky(v),
                    }
                }
                "angle" => {
                    self.next()?;
                    let start = self.peek()?.span;
                    let a = self.parse_float()?;
                    if !(0.0..180.0).contains(&a) {
                        return Err(self.error(
                            start.to(self.last_span),
                            format!("camera angle must be at least 0 and less than 180 degrees, found {a}"),
                            "out of range",
                        ));
                    }
                    CameraItem::Angle(a)
                }
                w => match self.parse_transform(w)? {
                    Some(op) => CameraItem::Transform(op),
                    None => {
                        let t = self.peek()?;
                        return Err(self.expected(t, "a camera item (perspective, location, look_at, direction, up, right, sky, angle, scale, rotate, translate) or `}`"));
                    }
                },
            };
            first = false;
            items.push(Spanned::new(item, t.span.to(self.last_span)));
        }
    }

    fn parse_light(&mut self) -> PResult<LightSourceNode> {
        self.expect_punct('{', "after `light_source`")?;
        let location = self.parse_vector()?;
        self.eat_punct(',')?;
        let mut light = LightSourceNode {
            location,
            colour: ColourValue::rgb(1.0, 1.0, 1.0),
            fade_distance: None,
            fade_power: None,
            shadowless: false,
            transforms: Vec::new(),
        };
        loop {
            let Some(word) = self.peek_ident()? else {
                self.close_or_expected(
                    "light_source",
                    "a light modifier (color, fade_distance, fade_power, shadowless, transforms)",
                )?;
                return Ok(light);
            };
            match word {
                w if COLOUR_WORDS.contains(&w) => light.colour = self.parse_colour()?,
                "fade_distance" => {
                    self.next()?;
                    light.fade_distance = Some(self.parse_float()?);
                }
                "fade_power" => {
                    self.next()?;
                    light.fade_power = Some(self.parse_float()?);
                }
                "shadowless" => {
                    self.next()?;
                    light.shadowless = true;
                }
                w => match self.parse_transform(w)? {
                    Some(op) => light.transforms.push(op),
                    None => {
                        let t = self.peek()?;
                        return Err(self.expected(t, "a light modifier (color, fade_distance, fade_power, shadowless, scale, rotate, translate) or `}`"));
                    }
                },
            }
        }
    }

    fn parse_sphere(&mut self) -> PResult<ObjectNode> {
        self.expect_punct('{', "after `sphere`")?;
        let center = self.parse_vector()?;
        self.eat_punct(',')?;
        let r_start = self.peek()?.span;
        let radius = self.parse_float()?;
        let r_span = r_start.to(self.last_span);
        let modifiers = self.parse_object_modifiers("sphere")?;
        if radius == 0.0 {
            self.warn(r_span, "sphere with radius 0 is invisible");
        }
        Ok(ObjectNode {
            shape: ShapeNode::Sphere { center, radius },
            modifiers,
        })
    }

    fn parse_object_modifiers(&mut self, block: &str) -> PResult<Vec<Spanned<ObjectModifier>>> {
        let mut mods = Vec::new();
        loop {
            let t = self.peek()?;
            let Some(word) = self.peek_ident()? else {
                self.close_or_expected(block, "an object modifier (texture, pigment, finish, scale, rotate, translate, no_shadow)")?;
                return Ok(mods);
            };
            let m = match word {
                "texture" => {
                    self.next()?;
                    ObjectModifier::Texture(self.parse_texture()?)
                }
                "pigment" => {
                    self.next()?;
                    ObjectModifier::Pigment(self.parse_pigment()?)
                }
                "finish" => {
                    self.next()?;
                    ObjectModifier::Finish(self.parse_finish()?)
                }
                "no_shadow" => {
                    self.next()?;
                    ObjectModifier::NoShadow
                }
                w => match self.parse_transform(w)? {
                    Some(op) => ObjectModifier::Transform(op),
                    None => {
                        return Err(self.expected(t, &format!("an object modifier (texture, pigment, finish, scale, rotate, translate, no_shadow) or `}}` in `{block}`")));
                    }
                },
            };
            mods.push(Spanned::new(m, t.span.to(self.last_span)));
        }
    }

    fn parse_texture(&mut self) -> PResult<TextureNode> {
        self.expect_punct('{', "after `texture`")?;
        let mut tex = TextureNode::default();
        loop {
            let t = self.peek()?;
            let Some(word) = self.peek_ident()? else {
                self.close_or_expected("texture", "a texture item (pigment, finish, transforms)")?;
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
                w => match self.parse_transform(w)? {
                    Some(op) => TextureItem::Transform(op),
                    None => {
                        return Err(self.expected(
                            t,
                            "a texture item (pigment, finish, scale, rotate, translate) or `}`",
                        ));
                    }
                },
            };
            tex.items
                .push(Spanned::new(item, t.span.to(self.last_span)));
        }
    }

    fn parse_pigment(&mut self) -> PResult<PigmentNode> {
        self.expect_punct('{', "after `pigment`")?;
        let mut pig = PigmentNode::default();
        loop {
            let t = self.peek()?;
            let item = match t.kind {
                TokenKind::Punct('}') => {
                    self.next()?;
                    return Ok(pig);
                }
                TokenKind::Ident(w)
                    if COLOUR_WORDS.contains(&w) || self.symbols.contains_key(w) =>
                {
                    PigmentItem::Colour(self.parse_colour()?)
                }
                TokenKind::Punct('<') | TokenKind::Number(_) => {
                    PigmentItem::Colour(self.parse_colour()?)
                }
                TokenKind::Ident(w) => match self.parse_transform(w)? {
                    Some(op) => PigmentItem::Transform(op),
                    None => {
                        return Err(self.expected(
                            t,
                            "a pigment item (color ..., scale, rotate, translate) or `}`",
                        ));
                    }
                },
                TokenKind::Eof => {
                    return Err(self.error(
                        t.span,
                        "unexpected end of file inside `pigment`: missing `}`",
                        "missing `}`",
                    ));
                }
                _ => {
                    return Err(self.expected(
                        t,
                        "a pigment item (color ..., scale, rotate, translate) or `}`",
                    ));
                }
            };
            pig.items
                .push(Spanned::new(item, t.span.to(self.last_span)));
        }
    }

    /// `ambient`/`emission` take a colour or a float (grey); only red, green, blue are kept.
    fn parse_rgb_or_float(&mut self) -> PResult<[f64; 3]> {
        let c = match self.peek_ident()? {
            Some(w) if COLOUR_WORDS.contains(&w) => self.parse_colour()?,
            _ => {
                let start = self.peek()?.span;
                let v = self.parse_expr()?;
                if v.n == 2 {
                    return Err(self.error(
                        start.to(self.last_span),
                        "expected a float or colour, found a 2-D vector",
                        "expected a colour",
                    ));
                }
                v.as_colour()
            }
        };
        Ok([c.0[0], c.0[1], c.0[2]])
    }

    fn parse_finish(&mut self) -> PResult<FinishNode> {
        self.expect_punct('{', "after `finish`")?;
        let mut fin = FinishNode::default();
        loop {
            let t = self.peek()?;
            let Some(word) = self.peek_ident()? else {
                self.close_or_expected("finish", "a finish item (ambient, diffuse, brilliance, phong, phong_size, specular, roughness, metallic)")?;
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
                    let amount = match self.peek()?.kind {
                        TokenKind::Number(_) | TokenKind::Punct('(' | '-' | '+') => {
                            self.parse_float()?
                        }
                        TokenKind::Ident(w) if self.symbols.get(w).is_some_and(|v| v.n == 1) => {
                            self.parse_float()?
                        }
                        _ => 1.0,
                    };
                    FinishItem::Metallic(amount)
                }
                _ => {
                    return Err(self.expected(t, "a finish item (ambient, emission, diffuse, brilliance, phong, phong_size, specular, roughness, metallic) or `}`"));
                }
            };
            fin.items
                .push(Spanned::new(item, t.span.to(self.last_span)));
        }
    }

    fn parse_global_settings(&mut self) -> PResult<Vec<Spanned<GlobalSetting>>> {
        self.expect_punct('{', "after `global_settings`")?;
        let mut out = Vec::new();
        loop {
            let t = self.peek()?;
            let Some(word) = self.peek_ident()? else {
                self.close_or_expected(
                    "global_settings",
                    "a global setting (assumed_gamma, ambient_light, max_trace_level, adc_bailout)",
                )?;
                return Ok(out);
            };
            let s = match word {
                "assumed_gamma" => {
                    self.next()?;
                    if self.peek_ident()? == Some("srgb") {
                        self.next()?;
                        GlobalSetting::AssumedGamma(-1.0)
                    } else {
                        let start = self.peek()?.span;
                        let g = self.parse_float()?;
                        if g <= 0.0 {
                            return Err(self.error(start.to(self.last_span), format!("assumed_gamma must be positive, found {g}"), "must be > 0"));
                        }
                        GlobalSetting::AssumedGamma(g)
                    }
                }
                "ambient_light" => {
                    self.next()?;
                    GlobalSetting::AmbientLight(self.parse_rgb_or_float()?)
                }
                "max_trace_level" => {
                    self.next()?;
                    GlobalSetting::MaxTraceLevel(self.parse_float()?)
                }
                "adc_bailout" => {
                    self.next()?;
                    GlobalSetting::AdcBailout(self.parse_float()?)
                }
                _ => return Err(self.expected(t, "a global setting (assumed_gamma, ambient_light, max_trace_level, adc_bailout) or `}`")),
            };
            out.push(Spanned::new(s, t.span.to(self.last_span)));
        }
    }
}

/// Words povrs itself gives a meaning to; they cannot be `#declare`d.
fn is_reserved(word: &str) -> bool {
    matches!(
        word,
        "camera"
            | "light_source"
            | "sphere"
            | "global_settings"
            | "background"
            | "perspective"
            | "location"
            | "look_at"
            | "direction"
            | "up"
            | "right"
            | "sky"
            | "angle"
            | "fade_distance"
            | "fade_power"
            | "shadowless"
            | "texture"
            | "pigment"
            | "finish"
            | "ambient"
            | "emission"
            | "diffuse"
            | "brilliance"
            | "phong"
            | "phong_size"
            | "specular"
            | "roughness"
            | "metallic"
            | "scale"
            | "rotate"
            | "translate"
            | "no_shadow"
            | "assumed_gamma"
            | "ambient_light"
            | "max_trace_level"
            | "adc_bailout"
            | "x"
            | "y"
            | "z"
            | "t"
            | "u"
            | "v"
            | "pi"
            | "image_width"
            | "image_height"
            | "color"
            | "colour"
            | "rgb"
            | "rgbf"
            | "rgbt"
            | "rgbft"
            | "red"
            | "green"
            | "blue"
            | "filter"
            | "transmit"
            | "version"
            | "declare"
            | "local"
    )
}
