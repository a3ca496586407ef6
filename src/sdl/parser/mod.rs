//! The evaluating parser: pulls tokens from the lexer, evaluates expressions and `#declare`
//! as it goes (as POV-Ray does) and builds the syntax tree.

mod camera;
mod colour;
mod expr;
mod light;
mod mesh;
mod object;
mod pattern;
mod settings;
mod texture;

use std::collections::HashMap;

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

/// Most errors reported for one file.
pub const MAX_ERRORS: usize = 20;

/// Words that begin a top-level statement: where recovery after an error resumes.
const STATEMENT_WORDS: &[&str] = &[
    "camera",
    "light_source",
    "sphere",
    "triangle",
    "smooth_triangle",
    "mesh",
    "mesh2",
    "global_settings",
    "background",
];

/// Deepest nesting of expressions (parentheses, vectors, unary signs, function calls)
/// the parser accepts.
pub const MAX_NESTING: usize = 256;

/// Parses a whole scene file into its syntax tree.
pub fn parse_scene(file: &SourceFile, ctx: ParseContext) -> Result<SceneFile, Box<SyntaxError>> {
    let text = file.text.clone();
    let mut p = Parser {
        file,
        lexer: Lexer::new(&text),
        peeked: None,
        last_span: Span::default(),
        symbols: HashMap::new(),
        declared_at: HashMap::new(),
        used_symbol: None,
        ctx,
        scene: SceneFile::default(),
        depth: 0,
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
    /// Where each name was last declared (its whole `#declare` statement).
    declared_at: HashMap<String, Span>,
    /// The last declared name read in an expression, and its declaration.
    used_symbol: Option<(&'a str, Span)>,
    ctx: ParseContext,
    scene: SceneFile,
    /// Current expression nesting depth.
    depth: usize,
}

/// Words that start or modify a colour.
const COLOUR_WORDS: &[&str] = &[
    "color", "colour", "rgb", "rgbf", "rgbt", "rgbft", "red", "green", "blue", "filter", "transmit",
];

impl<'a> Parser<'_, 'a> {
    // ----- token plumbing -------------------------------------------------------------

    pub(super) fn peek(&mut self) -> PResult<Token<'a>> {
        if let Some(t) = self.peeked {
            return Ok(t);
        }
        let t = self.lexer.next_token().map_err(|e| self.lex_error(e))?;
        self.peeked = Some(t);
        Ok(t)
    }

    fn lex_error(&self, e: super::lexer::LexError) -> Box<SyntaxError> {
        let text = &self.file.text[e.span.start..e.span.end];
        let mut chars = text.chars();
        if let (Some(c), None) = (chars.next(), chars.next())
            && !c.is_ascii()
        {
            // Say what the user's editor shows: a byte of a non-UTF-8 file, or a character.
            let message = if self.file.latin1 && (c as u32) < 0x100 {
                let shown = if (c as u32) >= 0xA0 {
                    format!(", where this byte is `{c}`")
                } else {
                    String::new()
                };
                format!(
                    "byte 0x{:02X} is not valid here: {} (the file is not UTF-8 and is read as Latin-1{shown})",
                    c as u32,
                    super::lexer::NON_ASCII_RULE
                )
            } else {
                e.message
            };
            return self.error(e.span, message, "not ASCII");
        }
        self.error(e.span, e.message, "here")
    }

    pub(super) fn next(&mut self) -> PResult<Token<'a>> {
        let t = self.peek()?;
        self.peeked = None;
        self.last_span = t.span;
        Ok(t)
    }

    pub(super) fn error(
        &self,
        span: Span,
        message: impl Into<String>,
        label: impl Into<String>,
    ) -> Box<SyntaxError> {
        Box::new(SyntaxError::new(self.file, span, message, label))
    }

    /// "expected X, found Y" at token `t`, naming unsupported POV-Ray keywords as such.
    pub(super) fn expected(&self, t: Token<'a>, what: &str) -> Box<SyntaxError> {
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

    pub(super) fn expect_punct(&mut self, c: char, context: &str) -> PResult<Span> {
        let t = self.next()?;
        if t.kind == TokenKind::Punct(c) {
            Ok(t.span)
        } else {
            Err(self.expected(t, &format!("`{c}` {context}")))
        }
    }

    pub(super) fn eat_punct(&mut self, c: char) -> PResult<bool> {
        if self.peek()?.kind == TokenKind::Punct(c) {
            self.next()?;
            Ok(true)
        } else {
            Ok(false)
        }
    }

    pub(super) fn peek_ident(&mut self) -> PResult<Option<&'a str>> {
        Ok(match self.peek()?.kind {
            TokenKind::Ident(s) => Some(s),
            _ => None,
        })
    }

    // ----- top level -------------------------------------------------------------------

    /// Reads statements to the end of the file. After an error in a statement the
    /// parser skips to the end of that statement (its matching `}`, tracked by brace
    /// depth) and goes on, so that independent errors are reported together, up to
    /// [`MAX_ERRORS`]. It does not recover after an error in a directive (a `#declare`
    /// that failed would make every later use of its name a false error) nor when the
    /// statement's end cannot be found.
    fn parse_file(&mut self) -> PResult<()> {
        let mut errors: Vec<Box<SyntaxError>> = Vec::new();
        loop {
            let start = match self.peek() {
                Ok(t) => t,
                Err(e) => {
                    errors.push(e);
                    break;
                }
            };
            match self.parse_statement() {
                Ok(true) => {}
                Ok(false) => break,
                Err(mut e) => {
                    if e.message.starts_with("unexpected end of file")
                        && let Some(open) = self.unclosed_brace(start)
                    {
                        e = e.with_related(open, "this `{` is never closed");
                    }
                    errors.push(e);
                    let directive = matches!(start.kind, TokenKind::Directive(_));
                    if directive || errors.len() >= MAX_ERRORS || !self.skip_statement(start) {
                        break;
                    }
                }
            }
        }
        let mut errors = errors.into_iter();
        match errors.next() {
            None => Ok(()),
            Some(mut first) => {
                first.others = errors.map(|e| *e).collect();
                Err(first)
            }
        }
    }

    /// The innermost `{` left open at the end of the file by the statement that starts
    /// with token `start`.
    fn unclosed_brace(&self, start: Token<'a>) -> Option<Span> {
        let mut lexer = Lexer::new(self.lexer.source());
        lexer.set_pos(start.span.start);
        let mut open = Vec::new();
        loop {
            let t = lexer.next_token().ok()?;
            match t.kind {
                TokenKind::Eof => return open.pop(),
                TokenKind::Punct('{') => open.push(t.span),
                TokenKind::Punct('}') => {
                    open.pop();
                }
                _ => {}
            }
        }
    }

    /// Moves past the statement that starts with token `start`: its balanced `{ … }`
    /// block if one follows, otherwise up to the next word that begins a statement.
    /// False when the end of the file (or text the lexer refuses) comes first.
    fn skip_statement(&mut self, start: Token<'a>) -> bool {
        self.peeked = None;
        self.depth = 0;
        self.lexer.set_pos(start.span.end);
        let mut depth = 0usize;
        loop {
            let before = self.lexer.clone();
            let Ok(t) = self.lexer.next_token() else {
                return false;
            };
            match t.kind {
                TokenKind::Eof => return false,
                TokenKind::Punct('{') => depth += 1,
                TokenKind::Punct('}') if depth > 0 => {
                    depth -= 1;
                    if depth == 0 {
                        return true;
                    }
                }
                TokenKind::Ident(w) if depth == 0 && STATEMENT_WORDS.contains(&w) => {
                    self.lexer = before;
                    return true;
                }
                TokenKind::Directive(_) if depth == 0 => {
                    self.lexer = before;
                    return true;
                }
                _ => {}
            }
        }
    }

    /// One top-level statement; false at the end of the file.
    fn parse_statement(&mut self) -> PResult<bool> {
        {
            let t = self.next()?;
            let start = t.span;
            let item = match t.kind {
                TokenKind::Eof => return Ok(false),
                TokenKind::Directive(d) => {
                    self.parse_directive(d, t)?;
                    return Ok(true);
                }
                TokenKind::Ident("camera") => Item::Camera(self.parse_camera()?),
                TokenKind::Ident("light_source") => Item::LightSource(self.parse_light()?),
                TokenKind::Ident("sphere") => Item::Object(self.parse_sphere()?),
                TokenKind::Ident("triangle") => Item::Object(self.parse_triangle()?),
                TokenKind::Ident("smooth_triangle") => Item::Object(self.parse_smooth_triangle()?),
                TokenKind::Ident("mesh") => Item::Object(self.parse_mesh()?),
                TokenKind::Ident("mesh2") => Item::Object(self.parse_mesh2()?),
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
                        "a scene statement (camera, light_source, sphere, triangle, smooth_triangle, mesh, mesh2, background, global_settings, #declare, #version)",
                    ));
                }
            };
            let span = start.to(self.last_span);
            self.scene.items.push(Spanned::new(item, span));
            Ok(true)
        }
    }

    fn parse_directive(&mut self, name: &str, t: Token<'a>) -> PResult<()> {
        match name {
            "version" => {
                let v = self.parse_float()?;
                self.expect_punct(';', "after the `#version` number")?;
                self.scene.version = Some(v);
                self.scene.version_span = t.span.to(self.last_span);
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
                self.declared_at
                    .insert(word.to_string(), t.span.to(self.last_span));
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

    pub(super) fn warn(&mut self, span: Span, message: impl Into<String>) {
        self.scene.warnings.push(Spanned::new(message.into(), span));
    }

    /// Reads `}` or reports what was expected inside `block`.
    pub(super) fn close_or_expected(&mut self, block: &str, expected: &str) -> PResult<bool> {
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
            | "agate"
            | "agate_turb"
            | "all"
            | "bozo"
            | "brick"
            | "brick_size"
            | "bump_size"
            | "bumps"
            | "checker"
            | "color_map"
            | "colour_map"
            | "cubic_wave"
            | "dents"
            | "frequency"
            | "gif"
            | "gradient"
            | "granite"
            | "hexagon"
            | "image_map"
            | "interpolate"
            | "jpeg"
            | "lambda"
            | "map_type"
            | "marble"
            | "mortar"
            | "noise_generator"
            | "normal"
            | "octaves"
            | "omega"
            | "once"
            | "pgm"
            | "phase"
            | "png"
            | "ppm"
            | "ramp_wave"
            | "ripples"
            | "scallop_wave"
            | "sine_wave"
            | "spotted"
            | "sys"
            | "tga"
            | "triangle_wave"
            | "turbulence"
            | "waves"
            | "wrinkles"
            | "no_bump_scale"
    )
}
