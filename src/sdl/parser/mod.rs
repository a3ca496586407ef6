//! The evaluating parser: pulls tokens through the token layer ([`super::stream`]), which
//! carries out directives, includes, macros and loops between any two tokens (as POV-Ray's
//! tokenizer does), evaluates expressions and declarations as it goes, and builds the
//! syntax tree.

mod atmosphere;
mod bicubic;
mod blob;
mod camera;
mod colour;
mod compiled;
mod declare;
mod directive;
mod expr;
mod file_io;
mod function;
mod functions;
mod isosurface;
mod julia;
mod light;
mod mesh;
mod object;
mod parametric;
mod pattern;
mod polynomial;
mod settings;
mod shapes;
mod strings;
mod surfaces;
mod swept;
mod text;
mod texture;

use std::path::PathBuf;

use super::ast::*;
use super::diagnostic::{SourceFile, SyntaxError};
use super::keywords::{Role, expected, has_role, is_reserved, is_unsupported_keyword};
use super::numeric::{BinOp, Numeric};
use super::source::SourceMap;
use super::stream::{FrameKind, TokenStream};
use super::symbols::SymbolTables;
use super::token::{Span, Token, TokenKind};
use super::value::Value;

/// What the scene text can ask of its surroundings while parsing.
#[derive(Debug, Clone)]
pub struct ParseContext {
    /// Value of the `image_width` keyword (the `+W` size).
    pub image_width: f64,
    /// Value of the `image_height` keyword (the `+H` size).
    pub image_height: f64,
    /// Folder of the scene file, searched first for include files.
    pub scene_dir: Option<PathBuf>,
    /// The `+L` library folders, searched for include files after the scene's folder.
    pub library_paths: Vec<PathBuf>,
    /// Whether to search, after those, the folders POV-Ray itself would: the
    /// `Library_Path` entries of the `povray.ini` it would read and its standard include
    /// folder.
    pub system_includes: bool,
    /// Most loop iterations (`#while`, `#for`) and macro calls, all together, before the
    /// parse stops with an error.
    pub max_loop_iterations: u64,
    /// Largest include file read, in bytes.
    pub max_file_bytes: u64,
    /// The `clock` and `clock_on` values and the frame identifiers declared before the
    /// scene is read (`clock_delta`, `frame_number`, …): those of a still without a clock
    /// unless an animation or `+K` sets them.
    pub frame: crate::animation::FrameClock,
    /// The scene file's name without its folder, declared as the string
    /// `input_file_name` as POV-Ray declares it.
    pub input_file_name: Option<String>,
    /// Whether `#debug` text is written to standard error as it is met (it is always
    /// kept in [`SceneFile::debug`]).
    pub echo_debug: bool,
    /// Which files the scene may read (include files, `file_exists`).
    pub file_access: crate::file_access::FileAccess,
    /// Whether expressions run from programs made the first time they are read
    /// (`parser/compiled.rs`); the values are the same either way.
    pub compiled_expressions: bool,
    /// Floats declared before the scene is read (`Declare=NAME=VALUE`, `--declare`).
    pub declares: Vec<(String, f64)>,
}

impl Default for ParseContext {
    fn default() -> Self {
        ParseContext {
            image_width: 800.0,
            image_height: 600.0,
            scene_dir: None,
            library_paths: Vec::new(),
            system_includes: true,
            max_loop_iterations: DEFAULT_MAX_LOOP_ITERATIONS,
            max_file_bytes: 1 << 30,
            frame: crate::animation::FrameClock::default(),
            input_file_name: None,
            echo_debug: false,
            file_access: crate::file_access::FileAccess::default(),
            compiled_expressions: true,
            declares: Vec::new(),
        }
    }
}

/// Default of [`ParseContext::max_loop_iterations`].
pub const DEFAULT_MAX_LOOP_ITERATIONS: u64 = 10_000_000;

type PResult<T> = Result<T, Box<SyntaxError>>;

/// Most errors reported for one file.
pub const MAX_ERRORS: usize = 20;

/// Deepest nesting of expressions (parentheses, vectors, unary signs, function calls)
/// the parser accepts.
pub const MAX_NESTING: usize = 256;

/// Parses a whole scene file into its syntax tree, reading the files it includes.
pub fn parse_scene(file: &SourceFile, ctx: ParseContext) -> Result<SceneFile, Box<SyntaxError>> {
    let map = SourceMap::new(file.clone());
    let scene = {
        let mut p = Parser::new(&map, ctx);
        p.parse_file()?;
        p.scene
    };
    Ok(SceneFile {
        sources: map.into_files(),
        ..scene
    })
}

/// Parser state.
pub(super) struct Parser<'a> {
    sources: &'a SourceMap,
    stream: TokenStream<'a>,
    peeked: Option<Token<'a>>,
    last_span: Span,
    symbols: SymbolTables,
    /// The last declared name read in an expression, and its declaration.
    used_symbol: Option<(&'a str, Span)>,
    ctx: ParseContext,
    scene: SceneFile,
    /// Current expression nesting depth.
    depth: usize,
    /// The language version in effect (`#version`; 3.7 until one is met).
    version: f64,
    /// POV-Ray's random streams (`seed`), each its current state.
    rand_streams: Vec<u32>,
    /// An operand already read, which the expression parser takes as its first primary
    /// (an array element met where any value may come).
    primed: Option<Numeric>,
    /// The data files `#fopen` opened (`None` once closed).
    user_files: Vec<Option<file_io::UserFile<'a>>>,
    /// Loop iterations and macro calls so far.
    steps: u64,
    /// Whether [`Parser::peeked`] is a directive or macro name read while directives were
    /// off, still to be carried out.
    peeked_waits: bool,
    /// The texture `#default` set, if any.
    default_texture: Option<std::sync::Arc<TextureNode>>,
    /// Whether directives are carried out when met (POV-Ray's `Ok_To_Declare`); off
    /// while looking for the optional `;` after a declared value.
    ok_to_declare: bool,
    /// The geometry the object queries built, by the declared object it was built from
    /// (kept alive here, so that its address cannot be reused), for `trace` in a loop.
    queried: rustc_hash::FxHashMap<
        *const ObjectNode,
        (
            std::sync::Arc<ObjectNode>,
            std::rc::Rc<crate::scene::Object>,
        ),
    >,
    /// Whether strings are UTF-8 (`global_settings { charset utf8 }` or `sys`); ASCII
    /// until then, as POV-Ray's `stringEncoding`.
    utf8_strings: bool,
    /// Whether POV-Ray's warning about spline functions (an experimental feature) was given.
    warned_spline_function: bool,
    /// The `noise_generator` and `number_of_waves` of the global settings read so far:
    /// what the patterns of a function built while parsing use when they set none.
    pub(super) pattern_settings: crate::scene::build::PatternSettings,
    /// Whether POV-Ray's warning about the slope pattern's altitude (an experimental
    /// feature) was given.
    warned_slope_altitude: bool,
    /// The programs of the expressions read so far, by place.
    compiled: compiled::Programs<'a>,
}

/// Words that start or modify a colour.
const COLOUR_WORDS: &[&str] = &[
    "color", "colour", "rgb", "rgbf", "rgbt", "rgbft", "red", "green", "blue", "filter", "transmit",
];

impl<'a> Parser<'a> {
    fn new(sources: &'a SourceMap, ctx: ParseContext) -> Self {
        Parser {
            sources,
            stream: TokenStream::new(sources),
            peeked: None,
            last_span: Span::default(),
            symbols: {
                let mut s = SymbolTables::default();
                s.lasting_text(&sources.get(0).text);
                for (name, x) in &ctx.declares {
                    s.declare_global(name, Value::float(*x), Span::default());
                }
                // After the user's, as POV-Ray appends them to the same list.
                if let Some(f) = &ctx.input_file_name {
                    s.declare_global("input_file_name", Value::Str(f.clone()), Span::default());
                }
                for (name, x) in ctx.frame.declared() {
                    s.declare_global(name, Value::float(x), Span::default());
                }
                s
            },
            used_symbol: None,
            ctx,
            scene: SceneFile::default(),
            depth: 0,
            version: 3.7,
            rand_streams: Vec::new(),
            primed: None,
            default_texture: None,
            steps: 0,
            user_files: Vec::new(),
            peeked_waits: false,
            ok_to_declare: true,
            queried: Default::default(),
            utf8_strings: false,
            warned_spline_function: false,
            pattern_settings: Default::default(),
            warned_slope_altitude: false,
            compiled: Default::default(),
        }
    }

    /// Adds a text read to the source map (an include file, a data file).
    pub(super) fn add_source(&mut self, file: SourceFile) -> super::token::FileId {
        let id = self.sources.add(file);
        self.symbols.lasting_text(&self.sources.get(id).text);
        id
    }

    // ----- token plumbing -------------------------------------------------------------

    /// The next token of the grammar: directives met on the way are carried out, macro
    /// calls entered, include files and macro bodies left at their end.
    #[inline]
    // Returning a borrow of `self.peeked` from inside an `if let` on it would keep it
    // borrowed on the path that goes on to `peek_slow`: the check and the borrow are
    // separate.
    #[allow(clippy::unnecessary_unwrap)]
    pub(super) fn peek(&mut self) -> PResult<&Token<'a>> {
        // A token the layer has seen through is the grammar's; one that a lookahead
        // with directives off gave back (a directive, a macro's name) waits for them.
        if self.peeked.is_some() && !(self.peeked_waits && self.ok_to_declare) {
            return Ok(self.peeked.as_ref().expect("peeked"));
        }
        self.peek_slow()
    }

    /// [`Parser::peek`] when the token layer has to run: a token read from the text's
    /// cache that is neither a directive, nor the end of a text, nor a name that may call
    /// a macro, is the grammar's at once; anything else goes through [`Parser::pull`].
    #[inline(never)]
    fn peek_slow(&mut self) -> PResult<&Token<'a>> {
        if self.peeked.is_none()
            && let Some(t) = self.stream.cached_next()
        {
            let ordinary = match t.kind {
                TokenKind::Ident(w) => !self.symbols.may_be_macro(w),
                TokenKind::Eof | TokenKind::Punct('#') | TokenKind::Directive(_) => false,
                _ => true,
            };
            self.peeked = Some(t);
            if ordinary {
                self.peeked_waits = false;
                return Ok(self.peeked.as_ref().expect("read"));
            }
        }
        self.peek_pull()
    }

    /// [`Parser::peek_slow`] through the token layer's loop.
    #[inline(never)]
    fn peek_pull(&mut self) -> PResult<&Token<'a>> {
        self.pull()?;
        let t = self.peeked.as_ref().expect("pulled");
        self.peeked_waits = !self.ok_to_declare
            && match t.kind {
                TokenKind::Directive(_) => true,
                TokenKind::Ident(w) => self.macro_named(w).is_some(),
                _ => false,
            };
        Ok(self.peeked.as_ref().expect("pulled"))
    }

    /// The token layer's loop: one raw token after another (or the token given back by
    /// a lookahead) until one for the grammar, which is left in [`Parser::peeked`]. The
    /// token is read from the cache into place, not passed along by value.
    #[inline]
    fn pull(&mut self) -> PResult<()> {
        loop {
            if self.peeked.is_none()
                && let Err(e) = self.stream.raw_next_into(&mut self.peeked)
            {
                return Err(self.lex_error(e));
            }
            let Some(t) = &self.peeked else {
                unreachable!("a token was read");
            };
            match t.kind {
                TokenKind::Ident(w) => {
                    if self.ok_to_declare
                        && self.symbols.may_be_macro(w)
                        && let Some(m) = self.macro_named(w)
                    {
                        let t = self.peeked.take().expect("read");
                        self.invoke_macro(m, t)?;
                        continue;
                    }
                    return Ok(());
                }
                TokenKind::Eof | TokenKind::Punct('#') | TokenKind::Directive(_) => {
                    let t = self.peeked.take().expect("read");
                    if let Some(t) = self.pull_special(t)? {
                        self.peeked = Some(t);
                        return Ok(());
                    }
                }
                _ => return Ok(()),
            }
        }
    }

    /// What [`Parser::pull`] does with the end of a text, a lone `#` and a directive:
    /// the token for the grammar, or `None` to read on.
    #[inline(never)]
    fn pull_special(&mut self, t: Token<'a>) -> PResult<Option<Token<'a>>> {
        match t.kind {
            TokenKind::Eof => {
                if !self.leave_frame(t)? {
                    return Ok(Some(t));
                }
            }
            // A `#` before a word that is not a directive is ignored, as POV-Ray
            // does (the word is read as it is).
            TokenKind::Punct('#') => {}
            TokenKind::Directive(d)
                if !self
                    .symbols
                    .keyword(d)
                    .is_some_and(|k| k.roles.contains(&super::keywords::Role::Directive)) =>
            {
                let start = t.span.end - d.len();
                self.peeked = Some(Token {
                    kind: TokenKind::Ident(d),
                    span: Span::in_file(t.span.file, start, t.span.end),
                });
                self.peeked_waits = false;
            }
            TokenKind::Directive(d) => {
                // The `#end` of a running macro always returns from it; other
                // directives wait while declarations are off.
                let macro_end = d == "end"
                    && matches!(self.stream.top().kind, FrameKind::Macro { end, .. } if t.span.start >= end);
                if !self.ok_to_declare && !macro_end {
                    return Ok(Some(t));
                }
                self.directive(d, t)?;
            }
            _ => return Ok(Some(t)),
        }
        Ok(None)
    }

    /// The macro `name` declares, if it is one.
    fn macro_named(&self, name: &str) -> Option<std::sync::Arc<crate::sdl::value::MacroDef>> {
        if !self.symbols.may_be_macro(name) {
            return None;
        }
        match &self.symbols.lookup(name)?.borrow().value {
            Value::Macro(m) => Some(m.clone()),
            _ => None,
        }
    }

    /// Runs `f` with directives not carried out (POV-Ray's `Ok_To_Declare` off): what a
    /// lookahead meets waits until `f` is done.
    pub(super) fn without_directives<T>(
        &mut self,
        f: impl FnOnce(&mut Self) -> PResult<T>,
    ) -> PResult<T> {
        let old = self.ok_to_declare;
        self.ok_to_declare = false;
        let r = f(self);
        self.ok_to_declare = old;
        r
    }

    /// One raw token of the innermost frame (no directive carried out).
    #[inline]
    pub(super) fn raw(&mut self) -> PResult<Token<'a>> {
        let r = self.stream.raw_next();
        r.map_err(|e| self.lex_error(e))
    }

    /// At the end of a frame's text: leaves an include file (false at the end of the
    /// scene file). Every conditional directive opened in the frame must be closed.
    fn leave_frame(&mut self, eof: Token<'a>) -> PResult<bool> {
        let base = self.stream.top().cond_base;
        if self.stream.conds.len() > base {
            let open = self.stream.conds[base].opened_at;
            let what = self.sources.file_of(open).text[open.start..open.end].to_string();
            return Err(self
                .error(
                    eof.span,
                    format!("end of file reached but `#end` expected: `{what}` is still open"),
                    "missing `#end`",
                )
                .with_related(open, "opened here"));
        }
        match self.stream.top().kind {
            FrameKind::Scene => Ok(false),
            FrameKind::Include { .. } => {
                self.stream.pop();
                self.symbols.pop();
                Ok(true)
            }
            FrameKind::Macro { .. } => Err(self.error(
                eof.span,
                "end of file inside a macro body",
                "missing `#end`",
            )),
        }
    }

    fn lex_error(&self, e: super::lexer::LexError) -> Box<SyntaxError> {
        let file = self.sources.file_of(e.span);
        if e.span.start == 0
            && let Some(enc) = file.foreign_encoding
        {
            return self.error(
                e.span,
                format!(
                    "this file appears to be {enc} encoded; POV-Ray scene files are ASCII or UTF-8 (save it as UTF-8)"
                ),
                "byte order mark",
            );
        }
        let text = &file.text[e.span.start..e.span.end];
        let mut chars = text.chars();
        if let (Some(c), None) = (chars.next(), chars.next())
            && !c.is_ascii()
            && c != '\u{FEFF}'
        {
            // Say what the user's editor shows: a byte of a non-UTF-8 file, or a character.
            let message = if file.latin1 && (c as u32) < 0x100 {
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

    #[inline]
    pub(super) fn next(&mut self) -> PResult<Token<'a>> {
        let t = *self.peek()?;
        self.peeked = None;
        self.last_span = t.span;
        Ok(t)
    }

    /// Gives back a token read with [`Parser::next`], so that the next read returns it.
    pub(super) fn unget(&mut self, t: Token<'a>) {
        debug_assert!(self.peeked.is_none());
        self.peeked = Some(t);
        self.peeked_waits = false;
    }

    /// An error about `span`, with the chain of include files and macro calls that led
    /// to the current position.
    pub(super) fn error(
        &self,
        span: Span,
        message: impl Into<String>,
        label: impl Into<String>,
    ) -> Box<SyntaxError> {
        let mut e = SyntaxError::new(self.sources.file_of(span), span, message, label);
        e.file_id = span.file;
        e.chain = self.stream.chain();
        Box::new(e)
    }

    /// "expected X, found Y" at token `t`, naming unsupported POV-Ray keywords as such.
    pub(super) fn expected(&self, t: Token<'a>, what: &str) -> Box<SyntaxError> {
        if let TokenKind::Ident(word) = t.kind
            && is_unsupported_keyword(word)
            && !self.symbols.contains(word)
        {
            return self.error(
                t.span,
                format!(
                    "`{word}` is a POV-Ray keyword that povrs does not support yet (expected {what})"
                ),
                "not supported yet",
            );
        }
        if let TokenKind::Ident(word) = t.kind
            && is_reserved(word)
            && !self.symbols.contains(word)
        {
            // A keyword povrs reads elsewhere, met where POV-Ray also accepts it
            // (`wrinkles` in a pigment, `hollow` in an object, …) or where it is misplaced.
            return self.error(
                t.span,
                format!(
                    "`{word}` is a POV-Ray keyword that povrs does not support yet in this place (expected {what})"
                ),
                "not supported here yet",
            );
        }
        if let TokenKind::Ident(word) = t.kind
            && let Some(e) = self.symbols.lookup(word)
        {
            let e = e.borrow();
            return self
                .error(
                    t.span,
                    format!(
                        "expected {what}, found `{word}`, which is {}",
                        e.value.kind_name()
                    ),
                    format!("{} identifier", e.value.kind_name()),
                )
                .with_related(e.declared_at, &format!("`{word}` is declared here"));
        }
        self.error(
            t.span,
            format!("expected {what}, found {}", t.kind.describe()),
            format!("unexpected {}", t.kind.describe()),
        )
    }

    pub(super) fn expect_punct(&mut self, c: char, context: &str) -> PResult<Span> {
        let t = self.next()?;
        if t.kind.is_punct(c) {
            Ok(t.span)
        } else {
            Err(self.expected(t, &format!("`{c}` {context}")))
        }
    }

    /// [`Parser::expect_punct`] with a context built only for the error.
    pub(super) fn expect_punct_with(
        &mut self,
        c: char,
        context: impl FnOnce() -> String,
    ) -> PResult<Span> {
        let t = self.next()?;
        if t.kind.is_punct(c) {
            Ok(t.span)
        } else {
            Err(self.expected(t, &format!("`{c}` {}", context())))
        }
    }

    pub(super) fn eat_punct(&mut self, c: char) -> PResult<bool> {
        if self.peek()?.kind.is_punct(c) {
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

    /// The value of a declared name, if it is one (a copy; objects are shared).
    pub(super) fn symbol_value(&self, name: &str) -> Option<Value> {
        self.symbols.lookup(name).map(|e| e.borrow().value.clone())
    }

    /// Whether `name` is declared with a value that `f` accepts.
    pub(super) fn symbol_is(&self, name: &str, f: impl FnOnce(&Value) -> bool) -> bool {
        self.symbols
            .lookup(name)
            .is_some_and(|e| f(&e.borrow().value))
    }

    /// Whether `name` is declared as a float, vector or colour, or as an array of them (an
    /// element `A[i]` is then read; POV-Ray's tokenizer gives the element's own kind).
    pub(super) fn is_numeric_symbol(&self, name: &str) -> bool {
        self.symbol_is(name, |v| element_is(v, |v| matches!(v, Value::Num(_))))
    }

    /// Whether `name` is declared as a float, or as an array of floats.
    pub(super) fn is_float_symbol(&self, name: &str) -> bool {
        self.symbol_is(name, |v| {
            element_is(v, |v| matches!(v, Value::Num(n) if n.n == 1))
        })
    }

    /// The raw token after `t`, the token just peeked, without carrying anything out;
    /// `None` when the reader is no longer right after `t` or cannot read on.
    pub(super) fn raw_after(&self, t: Token<'a>) -> Option<Token<'a>> {
        self.stream.raw_after(t)
    }

    // ----- top level -------------------------------------------------------------------

    /// Reads statements to the end of the file. After an error in a statement of the
    /// scene file itself the parser skips to the end of that statement (its matching
    /// `}`, tracked by brace depth) and goes on, so that independent errors are reported
    /// together, up to [`MAX_ERRORS`]. It does not recover after an error in a directive
    /// (a `#declare` that failed would make every later use of its name a false error),
    /// inside an include file or a macro, nor when the statement's end cannot be found.
    fn parse_file(&mut self) -> PResult<()> {
        let mut errors: Vec<Box<SyntaxError>> = Vec::new();
        loop {
            let start = match self.peek() {
                Ok(t) => *t,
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
                    let directive = e.in_directive;
                    errors.push(e);
                    if directive
                        || self.stream.depth() > 1
                        || !self.stream.conds.is_empty()
                        || start.span.file != 0
                        || errors.len() >= MAX_ERRORS
                        || !self.skip_statement(start)
                    {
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
        let file = self.sources.file_of(start.span);
        let mut lexer = super::lexer::Lexer::in_file(&file.text, start.span.file);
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
        if self.stream.top().lexer.file() != start.span.file {
            return false;
        }
        self.stream.top_mut().lexer.set_pos(start.span.end);
        let mut depth = 0usize;
        loop {
            let before = self.stream.top().lexer.clone();
            let Ok(t) = self.stream.top_mut().lexer.next_token() else {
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
                TokenKind::Ident(w) if depth == 0 && has_role(w, Role::Statement) => {
                    self.stream.top_mut().lexer = before;
                    return true;
                }
                TokenKind::Directive(_) if depth == 0 => {
                    self.stream.top_mut().lexer = before;
                    return true;
                }
                _ => {}
            }
        }
    }

    /// One top-level statement; false at the end of the file.
    fn parse_statement(&mut self) -> PResult<bool> {
        let t = self.next()?;
        let start = t.span;
        let item = match t.kind {
            TokenKind::Eof => return Ok(false),
            TokenKind::Ident("camera") => Item::Camera(self.parse_camera()?),
            TokenKind::Ident("light_source") => Item::LightSource(self.parse_light()?),
            TokenKind::Ident(w) if object_word(w) => {
                let mut o = self.parse_object_after(t)?;
                o.linked_default = self.default_texture.clone();
                Item::Object(o)
            }
            // `default { }` and `declare` without `#`, which POV-Ray still reads.
            TokenKind::Ident("default") => {
                self.default_directive()?;
                return Ok(true);
            }
            TokenKind::Ident("global_settings") => {
                Item::GlobalSettings(self.parse_global_settings()?)
            }
            TokenKind::Ident("background") => {
                self.expect_punct('{', "after `background`")?;
                let c = self.parse_colour()?;
                self.expect_punct('}', "to close `background`")?;
                Item::Background(c)
            }
            TokenKind::Ident("sky_sphere") => Item::SkySphere(self.parse_sky_sphere(start)?),
            TokenKind::Ident("fog") => Item::Fog(self.parse_fog()?),
            TokenKind::Ident("rainbow") => Item::Rainbow(self.parse_rainbow(start)?),
            TokenKind::Ident(word) if self.symbols.contains(word) => {
                let kind = self.symbol_value(word).expect("declared").kind_name();
                let hint = if kind == "an object" {
                    format!(" (write `object {{ {word} }}`)")
                } else {
                    String::new()
                };
                return Err(self.error(
                    t.span,
                    format!(
                        "`{word}` is {kind} identifier and cannot stand alone as a scene statement{hint}"
                    ),
                    "not a statement",
                ));
            }
            _ => {
                return Err(self.expected(t, &expected(Role::Statement)));
            }
        };
        let span = start.to(self.last_span);
        self.scene.items.push(Spanned::new(item, span));
        Ok(true)
    }

    pub(super) fn warn(&mut self, span: Span, message: impl Into<String>) {
        self.scene.warnings.push(Spanned::new(message.into(), span));
    }

    /// Reads `}` or reports what was expected inside `block`.
    /// `expected` is built only for the error.
    pub(super) fn close_or_expected(
        &mut self,
        block: &str,
        expected: impl FnOnce() -> String,
    ) -> PResult<bool> {
        let t = *self.peek()?;
        if t.kind.is_punct('}') {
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
        Err(self.expected(t, &format!("{} or `}}` in `{block}`", expected())))
    }
}

/// Whether `v`, or the elements of `v` when it is an array, are values that `want`
/// accepts. An array's elements share one kind (POV-Ray 3.7 refuses an element of another
/// kind), so its first set element answers.
fn element_is(v: &Value, want: impl Fn(&Value) -> bool) -> bool {
    match v {
        Value::Array(a) => a.items.iter().flatten().next().is_some_and(want),
        v => want(v),
    }
}

/// Words that begin an object statement.
pub(super) fn object_word(w: &str) -> bool {
    has_role(w, Role::Shape)
}
