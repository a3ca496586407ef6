//! Compiled expressions: loops and macro bodies read the same expressions again and
//! again, so an expression made only of numbers, declared numeric names, the arithmetic,
//! comparison and logical operators, parentheses, `? :` and component selections is
//! turned, the first time it is read at a place of a text, into a short postfix program,
//! and run from that program the next times.
//!
//! The program gives exactly what the grammar of `expr.rs` gives (the same operations on
//! the same operands in the same order), or nothing: whenever a name no longer holds a
//! number, an operation fails (a division by zero) or a value is not finite, the text is
//! read by the grammar as if no program existed, which reports what is wrong. A program
//! is made only from text with no directive, string, keyword or vector literal in it
//! (macro calls aside, below), so running it instead of reading the text has no other
//! effect than the value, the read position and the count of macro calls.
//!
//! A macro call in such an expression is compiled too, when its body is only `#local`
//! declarations of numbers followed by tokens that go on with the expression: the
//! program reads its arguments and locals into slots (a macro's frame) and goes on with
//! the body's tokens where the call was, as the token layer would (so precedence reaches
//! across the call, as it does in POV-Ray). Before each run the program checks that
//! every macro it read is still the one it compiled, and counts the calls as the grammar
//! counts them.

use super::expr::{
    COMPARE, Component, Infix, PRODUCT, SUM, compare, component, grey, infix, logic, not,
};
use super::*;

/// Which entry point of the grammar an expression is read by.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub(super) enum Level {
    /// A sum of terms ([`Parser::parse_expr`]).
    Sum,
    /// A full expression with comparisons, `&`, `|` and `? :` (inside parentheses).
    Full,
    /// `NAME = expression ;` after `#declare` or `#local`.
    Declare,
    /// `( expression )` of `#while` and `#if`.
    Cond,
}

/// One step of a program, on a stack of values.
#[derive(Debug, Clone, Copy)]
pub(super) enum Op<'a> {
    /// Pushes a number.
    Num(f64),
    /// Pushes the value of a declared name (which must still be a number).
    Load(&'a str),
    /// `+ - * /` or a comparison of the two top values.
    Infix(Infix),
    /// `&` (true) or `|` (false) of the two top values.
    Logic(bool),
    /// Unary minus.
    Neg,
    /// `!`.
    Not,
    /// `.x`, `.y`, … or `.gray`.
    Component(Component),
    /// `c ? a : b` of the three top values.
    Select,
    /// Pops the top value into a slot (an argument passed by value, or a `#local`).
    Store(u8),
    /// Puts the value of a declared name into a slot (an argument passed by
    /// reference).
    BindRef(u8, &'a str),
    /// Copies a slot into another (a macro's parameter passed on by reference).
    CopySlot(u8, u8),
    /// Pushes the value of a slot, read by the name written.
    LoadSlot(u8, &'a str),
}

/// Where the name held by a slot counts as declared, for messages that point there.
#[derive(Debug, Clone, Copy)]
pub(super) enum SlotAt<'a> {
    /// A span of text (an argument's expression, a `#local`).
    Text(Span),
    /// Where the name passed by reference is declared.
    Name(&'a str),
    /// Where another slot counts as declared.
    Slot(u8),
}

/// What a program that calls macros needs besides its steps.
pub(super) struct Calls<'a> {
    /// Each macro read, by name, and the definition it was (compared by address).
    macros: Box<[(&'a str, *const crate::sdl::value::MacroDef)]>,
    /// By slot: where the parameter or local name it holds counts as declared.
    slots: Box<[SlotAt<'a>]>,
    /// How many macro calls one run stands for.
    count: u32,
    /// The deepest nesting of macro bodies.
    nesting: u32,
}

/// What is known of the expression at one place.
pub(super) enum Compiled<'a> {
    /// Not made of what a program can hold.
    No,
    /// The program, and the span of the last token read (the expression's, or the `;`
    /// of a declaration, or the `)` of a condition).
    Program {
        /// The steps.
        ops: Box<[Op<'a>]>,
        /// Where the last token read is.
        last: Span,
        /// The name declared ([`Level::Declare`]).
        name: &'a str,
        /// The name right after the expression, if one is there: were it a macro, its
        /// body would go on with the expression, and the grammar must read it.
        after: Option<&'a str>,
        /// The byte of the innermost text where reading goes on after a run.
        resume: usize,
        /// The macro calls read, if any.
        calls: Option<Box<Calls<'a>>>,
    },
}

/// The programs made so far, by place: a table searched by hashing, with a small
/// direct-mapped cache in front of it for the places of a loop's body.
#[derive(Default)]
pub(super) struct Programs<'a> {
    /// Every place met, and the index of what is known of it.
    by_place: rustc_hash::FxHashMap<Place, u32>,
    /// What is known of each place.
    programs: Vec<Compiled<'a>>,
    /// By slot: a place and its index (an empty table until the first look-up).
    recent: Vec<(Place, u32)>,
}

/// Slots of [`Programs::recent`] (a power of two).
const RECENT_SLOTS: usize = 1024;

impl<'a> Programs<'a> {
    #[inline]
    fn slot(place: Place) -> usize {
        (place as usize ^ (place >> 20) as usize) & (RECENT_SLOTS - 1)
    }

    /// The index of what is known of `place`, if it was met.
    #[inline]
    fn find(&mut self, place: Place) -> Option<usize> {
        if let Some(&(p, i)) = self.recent.get(Self::slot(place))
            && p == place
        {
            return Some(i as usize);
        }
        let i = *self.by_place.get(&place)?;
        self.remember(place, i);
        Some(i as usize)
    }

    /// Keeps `c` as what is known of `place`; its index.
    fn insert(&mut self, place: Place, c: Compiled<'a>) -> usize {
        let i = self.programs.len() as u32;
        self.programs.push(c);
        self.by_place.insert(place, i);
        self.remember(place, i);
        i as usize
    }

    fn remember(&mut self, place: Place, i: u32) {
        if self.recent.is_empty() {
            self.recent = vec![(Place::MAX, 0); RECENT_SLOTS];
        }
        self.recent[Self::slot(place)] = (place, i);
    }
}

/// Deepest stack of values a program may need (and deepest nesting compiled).
const MAX_STACK: usize = 16;

/// Most slots a program may use.
const MAX_SLOTS: usize = 16;

/// Deepest nesting of macro bodies compiled.
const MAX_NESTING: usize = 4;

/// The key of a place: text, byte offset of the first token and entry point, packed
/// ([`place`]).
pub(super) type Place = u64;

/// The key of the expression read at `level` from byte `pos` of text `file`.
fn place(file: u32, pos: usize, level: Level) -> Place {
    (u64::from(file) << 40) | ((pos as u64) << 2) | level as u64
}

/// A text the compiler reads: the innermost text of the parser, or a macro body.
struct Source<'a> {
    lexer: super::super::lexer::Lexer<'a>,
    /// Where the body's `#end` starts (a macro body).
    end: usize,
    /// How many slot names were visible when the body was entered.
    names: usize,
}

/// Reads tokens ahead of the parser to make a program.
struct Compiler<'p, 'a> {
    parser: &'p Parser<'a>,
    /// The parser's innermost text, then the macro bodies entered, innermost last.
    sources: smallvec::SmallVec<[Source<'a>; 2]>,
    cur: Token<'a>,
    last: Span,
    ops: Vec<Op<'a>>,
    depth: usize,
    /// Values on the stack after the steps so far.
    stack: usize,
    /// The parameters and locals visible, innermost last, and their slots.
    names: Vec<(std::sync::Arc<str>, u8)>,
    /// By slot: where its name counts as declared.
    slots: Vec<SlotAt<'a>>,
    /// The macros read.
    macros: Vec<(&'a str, *const crate::sdl::value::MacroDef)>,
    /// Macro calls read.
    calls: u32,
    /// Deepest nesting of bodies.
    nesting: usize,
}

/// Why a program cannot be made (the text is read by the grammar).
struct NotCompilable;

type CResult = Result<(), NotCompilable>;

impl<'p, 'a> Compiler<'p, 'a> {
    /// The next token of the innermost source, as it is written.
    fn raw(&mut self) -> Result<Token<'a>, NotCompilable> {
        let top = self.sources.last_mut().expect("a source");
        top.lexer.next_token().map_err(|_| NotCompilable)
    }

    /// The token after the current one, as it is written, without reading it.
    fn raw_after(&self) -> Result<Token<'a>, NotCompilable> {
        let top = self.sources.last().expect("a source");
        top.lexer.clone().next_token().map_err(|_| NotCompilable)
    }

    fn advance(&mut self) -> CResult {
        self.last = self.cur.span;
        self.cur = self.raw()?;
        self.expand()
    }

    /// The slot of a parameter or local name visible now.
    fn slot_of(&self, w: &str) -> Option<u8> {
        self.names
            .iter()
            .rev()
            .find(|(n, _)| &**n == w)
            .map(|&(_, s)| s)
    }

    /// A new slot, its name counting as declared at `at`.
    fn new_slot(&mut self, at: SlotAt<'a>) -> Result<u8, NotCompilable> {
        if self.slots.len() >= MAX_SLOTS {
            return Err(NotCompilable);
        }
        self.slots.push(at);
        Ok((self.slots.len() - 1) as u8)
    }

    /// What the token layer does with the current token: the `#end` of a macro body
    /// entered goes back to the text of its call, a macro's name calls it.
    fn expand(&mut self) -> CResult {
        loop {
            match self.cur.kind {
                TokenKind::Directive("end")
                    if self.sources.len() > 1
                        && self.cur.span.start >= self.sources.last().expect("a body").end =>
                {
                    let body = self.sources.pop().expect("a body");
                    self.names.truncate(body.names);
                    self.cur = self.raw()?;
                }
                TokenKind::Ident(w) if self.slot_of(w).is_none() => {
                    let Some(m) = self.parser.macro_named(w) else {
                        return Ok(());
                    };
                    self.call(w, &m)?;
                }
                _ => return Ok(()),
            }
        }
    }

    /// `Parser::invoke_macro` of macro `m`, named `w` at the current token: reads the
    /// arguments into slots, enters the body and reads its `#local` declarations; the
    /// current token is then the body's first other token.
    fn call(&mut self, w: &'a str, m: &crate::sdl::value::MacroDef) -> CResult {
        if self.sources.len() > MAX_NESTING || m.params.iter().any(|p| p.1) {
            return Err(NotCompilable);
        }
        let def = m as *const crate::sdl::value::MacroDef;
        if !self.macros.iter().any(|&(n, d)| n == w && d == def) {
            self.macros.push((w, def));
        }
        self.calls += 1;
        if !self.raw()?.kind.is_punct('(') {
            return Err(NotCompilable);
        }
        self.advance()?;
        let n = m.params.len();
        let mut args: smallvec::SmallVec<[u8; 8]> = smallvec::SmallVec::new();
        for i in 0..n {
            if matches!(self.cur.kind, TokenKind::Punct(',' | ')')) {
                return Err(NotCompilable);
            }
            let slot;
            let by_ref = match self.cur.kind {
                TokenKind::Ident(a) => {
                    matches!(self.raw_after()?.kind, TokenKind::Punct(',' | ')')).then_some(a)
                }
                _ => None,
            };
            if let Some(a) = by_ref {
                if let Some(s) = self.slot_of(a) {
                    slot = self.new_slot(SlotAt::Slot(s))?;
                    self.ops.push(Op::CopySlot(s, slot));
                } else {
                    let numeric = self
                        .parser
                        .symbols
                        .lookup(a)
                        .is_some_and(|e| matches!(e.borrow().value, Value::Num(_)));
                    if !numeric {
                        return Err(NotCompilable);
                    }
                    slot = self.new_slot(SlotAt::Name(a))?;
                    self.ops.push(Op::BindRef(slot, a));
                }
                self.advance()?;
            } else {
                let at = self.cur.span;
                self.full()?;
                slot = self.new_slot(SlotAt::Text(at.to(self.last)))?;
                self.emit(Op::Store(slot), -1)?;
            }
            args.push(slot);
            let close = i + 1 == n;
            if !self.cur.kind.is_punct(if close { ')' } else { ',' }) {
                return Err(NotCompilable);
            }
            if !close {
                self.advance()?;
            }
        }
        if n == 0 && !self.cur.kind.is_punct(')') {
            return Err(NotCompilable);
        }
        // The body, in the frame of the parameters.
        let file = m.body.file;
        let text = self.parser.sources.get(file).text.as_str();
        let mut lexer = super::super::lexer::Lexer::in_file(text, file);
        lexer.set_pos(m.body.start);
        let names = self.names.len();
        for ((p, _), &slot) in m.params.iter().zip(&args) {
            self.names.push((p.clone(), slot));
        }
        self.sources.push(Source {
            lexer,
            end: m.body.end,
            names,
        });
        let depth = self.sources.len();
        self.nesting = self.nesting.max(depth - 1);
        self.last = self.cur.span;
        self.cur = self.raw()?;
        // `#local NAME = expression ;` of numbers, each a new slot.
        while self.cur.kind == TokenKind::Directive("local") {
            let local = self.cur.span;
            let TokenKind::Ident(name) = self.raw()?.kind else {
                return Err(NotCompilable);
            };
            if name == "deprecated"
                || self.parser.symbols.keyword(name).is_some()
                || self.names[names..].iter().any(|(p, _)| &**p == name)
            {
                return Err(NotCompilable);
            }
            if !self.raw()?.kind.is_punct('=') {
                return Err(NotCompilable);
            }
            self.advance()?;
            self.arith(SUM)?;
            if !self.cur.kind.is_punct(';') || self.sources.len() != depth {
                return Err(NotCompilable);
            }
            let slot = self.new_slot(SlotAt::Text(local.to(self.cur.span)))?;
            self.emit(Op::Store(slot), -1)?;
            self.names.push((name.into(), slot));
            self.last = self.cur.span;
            self.cur = self.raw()?;
        }
        Ok(())
    }

    fn emit(&mut self, op: Op<'a>, pushes: isize) -> CResult {
        self.ops.push(op);
        self.stack = (self.stack as isize + pushes) as usize;
        if self.stack > MAX_STACK {
            return Err(NotCompilable);
        }
        Ok(())
    }

    /// [`Parser::full_expr_into`].
    fn full(&mut self) -> CResult {
        self.logical()?;
        if !self.cur.kind.is_punct('?') {
            return Ok(());
        }
        self.advance()?;
        self.full()?;
        if !self.cur.kind.is_punct(':') {
            return Err(NotCompilable);
        }
        self.advance()?;
        self.full()?;
        self.emit(Op::Select, -2)
    }

    /// `Parser::logical_into`.
    fn logical(&mut self) -> CResult {
        self.arith(COMPARE)?;
        loop {
            let and = match self.cur.kind {
                TokenKind::Punct('&') => true,
                TokenKind::Punct('|') => false,
                _ => return Ok(()),
            };
            self.advance()?;
            self.arith(COMPARE)?;
            self.emit(Op::Logic(and), -1)?;
        }
    }

    /// `Parser::arith_into`.
    fn arith(&mut self, min: u8) -> CResult {
        self.unary()?;
        loop {
            let Some((infix, level)) = infix(self.cur.kind) else {
                return Ok(());
            };
            if level < min {
                return Ok(());
            }
            self.advance()?;
            if level == PRODUCT {
                self.unary()?;
            } else {
                self.arith(level + 1)?;
            }
            self.emit(Op::Infix(infix), -1)?;
        }
    }

    /// `Parser::unary_into`.
    fn unary(&mut self) -> CResult {
        self.depth += 1;
        if self.depth > MAX_STACK {
            return Err(NotCompilable);
        }
        let r = match self.cur.kind {
            TokenKind::Punct('-') => {
                self.advance()?;
                self.unary()?;
                self.emit(Op::Neg, 0)
            }
            TokenKind::Punct('+') => {
                self.advance()?;
                self.unary()
            }
            TokenKind::Punct('!') => {
                self.advance()?;
                self.unary()?;
                self.emit(Op::Not, 0)
            }
            _ => self.postfix(),
        };
        self.depth -= 1;
        r
    }

    /// `Parser::postfix_into` and `Parser::primary_into`.
    fn postfix(&mut self) -> CResult {
        match self.cur.kind {
            TokenKind::Number(x) => {
                self.advance()?;
                self.emit(Op::Num(x), 1)?;
            }
            TokenKind::Punct('(') => {
                self.advance()?;
                self.full()?;
                if !self.cur.kind.is_punct(')') {
                    return Err(NotCompilable);
                }
                self.advance()?;
            }
            TokenKind::Ident(w) => {
                if let Some(slot) = self.slot_of(w) {
                    self.advance()?;
                    self.emit(Op::LoadSlot(slot, w), 1)?;
                } else {
                    let numeric = self
                        .parser
                        .symbols
                        .lookup(w)
                        .is_some_and(|e| matches!(e.borrow().value, Value::Num(_)));
                    if !numeric {
                        return Err(NotCompilable);
                    }
                    self.advance()?;
                    self.emit(Op::Load(w), 1)?;
                }
            }
            _ => return Err(NotCompilable),
        }
        while self.cur.kind.is_punct('.') {
            self.advance()?;
            let c = component(self.cur.kind).ok_or(NotCompilable)?;
            self.advance()?;
            self.emit(Op::Component(c), 0)?;
        }
        Ok(())
    }
}

impl<'a> Parser<'a> {
    /// The value of the expression starting at the peeked token, read at `level`
    /// ([`Level::Sum`] or [`Level::Full`]), from its program (made now if this place has
    /// none yet); `None` when the grammar must read it. On success the expression's
    /// tokens are consumed.
    pub(super) fn try_compiled(&mut self, level: Level) -> Option<Numeric> {
        let t = self.peeked?;
        if self.primed.is_some() || (self.peeked_waits && self.ok_to_declare) {
            return None;
        }
        // The peeked token must be the one the innermost text read last, so that the
        // program's tokens are the ones the grammar would read next.
        let lexer = &self.stream.top().lexer;
        if lexer.file() != t.span.file || lexer.pos() != t.span.end {
            return None;
        }
        let (value, _) = self.run_compiled(t.span.start, Some(t), level)?;
        self.peeked = None;
        Some(value)
    }

    /// `NAME = expression ;` after the `#declare` or `#local` token `t`, from its
    /// program: the name and the value, everything up to the `;` consumed; `None` when
    /// the grammar must read it.
    pub(super) fn try_compiled_declare(&mut self, t: Token<'a>) -> Option<(&'a str, Numeric)> {
        let lexer = &self.stream.top().lexer;
        if self.peeked.is_some() || lexer.file() != t.span.file || lexer.pos() != t.span.end {
            return None;
        }
        let (value, name) = self.run_compiled(t.span.start, None, Level::Declare)?;
        Some((name, value))
    }

    /// `( expression )` of a condition read from where the innermost text is, from its
    /// program; `None` when the grammar must read it. The value is a float.
    pub(super) fn try_compiled_cond(&mut self) -> Option<f64> {
        if self.peeked.is_some() {
            return None;
        }
        let pos = self.stream.top().lexer.pos();
        let (value, _) = self.run_compiled(pos, None, Level::Cond)?;
        Some(value.v[0])
    }

    /// Runs the program of the place `pos` of the innermost text at `level` (made now if
    /// the place has none), `first` being the expression's first token when it is read
    /// already; on success moves the read position past what the program stands for.
    fn run_compiled(
        &mut self,
        pos: usize,
        first: Option<Token<'a>>,
        level: Level,
    ) -> Option<(Numeric, &'a str)> {
        if !self.ctx.compiled_expressions {
            return None;
        }
        let file = self.stream.top().lexer.file();
        let place = place(file, pos, level);
        let index = match self.compiled.find(place) {
            Some(i) => i,
            None => {
                let c = self.compile(first, level);
                self.compiled.insert(place, c)
            }
        };
        let Compiled::Program {
            ops,
            last,
            name,
            after,
            resume,
            calls,
        } = &self.compiled.programs[index]
        else {
            return None;
        };
        if after.is_some_and(|w| self.symbols.may_be_macro(w)) {
            return None;
        }
        let value = match calls {
            None => run(ops, &[], &self.symbols, &mut self.used_symbol)?,
            Some(calls) => {
                // The macros must be the ones compiled, called where the grammar would
                // carry out their `#local`s, within the limits the grammar checks.
                if !self.ok_to_declare
                    || self.steps + u64::from(calls.count) >= self.ctx.max_loop_iterations
                    || self.stream.depth() + calls.nesting as usize
                        >= crate::sdl::stream::MAX_FRAMES
                    || !calls.macros.iter().all(|&(w, def)| {
                        self.symbols.lookup(w).is_some_and(|e| {
                            matches!(&e.borrow().value,
                                Value::Macro(m) if std::ptr::eq(std::sync::Arc::as_ptr(m), def))
                        })
                    })
                {
                    return None;
                }
                let v = run(ops, &calls.slots, &self.symbols, &mut self.used_symbol)?;
                self.steps += u64::from(calls.count);
                v
            }
        };
        if level == Level::Cond && value.n != 1 {
            return None;
        }
        self.stream.top_mut().lexer.set_pos(*resume);
        self.last_span = *last;
        Some((value, *name))
    }

    /// Makes the program of the place the innermost text reads at, `first` being the
    /// token read there already, if any.
    #[inline(never)]
    fn compile(&self, first: Option<Token<'a>>, level: Level) -> Compiled<'a> {
        let mut lexer = self.stream.top().lexer.clone();
        let mut read = || lexer.next_token().ok();
        let Some(start) = first.or_else(&mut read) else {
            return Compiled::No;
        };
        let mut name = "";
        let start = match level {
            Level::Sum | Level::Full => start,
            Level::Declare => {
                // `NAME =` with no index, NAME not reserved.
                let TokenKind::Ident(w) = start.kind else {
                    return Compiled::No;
                };
                if w == "deprecated" || self.symbols.keyword(w).is_some() {
                    return Compiled::No;
                }
                name = w;
                match read() {
                    Some(eq) if eq.kind.is_punct('=') => {}
                    _ => return Compiled::No,
                }
                let Some(t) = read() else {
                    return Compiled::No;
                };
                t
            }
            Level::Cond => {
                if !start.kind.is_punct('(') {
                    return Compiled::No;
                }
                let Some(t) = read() else {
                    return Compiled::No;
                };
                t
            }
        };
        let mut c = Compiler {
            parser: self,
            sources: smallvec::smallvec![Source {
                lexer,
                end: usize::MAX,
                names: 0,
            }],
            cur: start,
            last: start.span,
            ops: Vec::new(),
            depth: 0,
            stack: 0,
            names: Vec::new(),
            slots: Vec::new(),
            macros: Vec::new(),
            calls: 0,
            nesting: 0,
        };
        // The grammar peeks the first token of a declaration's or condition's
        // expression, which calls a macro named there.
        let expanded = match level {
            Level::Sum | Level::Full => Ok(()),
            Level::Declare | Level::Cond => c.expand(),
        };
        let ok = expanded.and_then(|()| match level {
            Level::Sum | Level::Declare => c.arith(SUM),
            Level::Full | Level::Cond => c.full(),
        });
        // What follows must be in the innermost text, not in a macro body.
        if ok.is_err() || c.ops.is_empty() || c.sources.len() != 1 {
            return Compiled::No;
        }
        // A declaration ends with `;`, a condition with `)`: the program stands for them
        // too. After an expression, a directive, the end of a text or a macro would let
        // the expression go on with what they bring (a macro's body may start with an
        // operator).
        let mut after = None;
        let last = match level {
            Level::Sum | Level::Full => match c.cur.kind {
                TokenKind::Directive(_) | TokenKind::Punct('#') | TokenKind::Eof => {
                    return Compiled::No;
                }
                TokenKind::Ident(w) => {
                    after = Some(w);
                    c.last
                }
                _ => c.last,
            },
            Level::Declare if c.cur.kind.is_punct(';') => c.cur.span,
            Level::Cond if c.cur.kind.is_punct(')') => c.cur.span,
            _ => return Compiled::No,
        };
        // The last token read may be a macro body's: reading goes on in the innermost
        // text, at the token after the expression.
        let resume = match level {
            Level::Sum | Level::Full if c.calls > 0 => c.cur.span.start,
            _ => last.end,
        };
        let calls = (c.calls > 0).then(|| {
            Box::new(Calls {
                macros: c.macros.into_boxed_slice(),
                slots: c.slots.into_boxed_slice(),
                count: c.calls,
                nesting: c.nesting as u32,
            })
        });
        Compiled::Program {
            ops: c.ops.into_boxed_slice(),
            last,
            name,
            after,
            resume,
            calls,
        }
    }
}

/// Runs a program: its value, or `None` when the grammar must read the text instead;
/// `used` gets the last name read and where it was declared, as the grammar leaves it
/// (the grammar reading the text again after a failure sets it again). Floats alone are
/// run on a stack of floats; a program that meets anything else runs again on values.
#[inline]
fn run<'a>(
    ops: &[Op<'a>],
    slots: &[SlotAt<'a>],
    symbols: &SymbolTables,
    used: &mut Option<(&'a str, Span)>,
) -> Option<Numeric> {
    let mut by_slot = None;
    let v = match run_floats(ops, symbols, used, &mut by_slot) {
        Floats::Value(x) => Some(Numeric::float(x)),
        Floats::Fails => None,
        Floats::Mixed => run_values(ops, symbols, used, &mut by_slot),
    }?;
    if let Some((name, slot)) = by_slot {
        *used = Some((name, declared_at(slots, slot, symbols)?));
    }
    Some(v)
}

/// Where the name a slot holds counts as declared (what the grammar's frame of the
/// macro would say).
fn declared_at(slots: &[SlotAt<'_>], mut slot: u8, symbols: &SymbolTables) -> Option<Span> {
    loop {
        match *slots.get(slot as usize)? {
            SlotAt::Text(at) => return Some(at),
            SlotAt::Name(w) => return Some(symbols.lookup(w)?.borrow().declared_at),
            SlotAt::Slot(s) => slot = s,
        }
    }
}

/// What [`run_floats`] found.
enum Floats {
    /// The value, all operands being floats.
    Value(f64),
    /// An operation fails: the grammar reads the text.
    Fails,
    /// A name holds a vector or a colour.
    Mixed,
}

/// [`run_values`] when every name holds a plain float: each operation of [`Numeric`] on
/// floats (all five slots equal) gives the float computed here, so the value is the same.
fn run_floats<'a>(
    ops: &[Op<'a>],
    symbols: &SymbolTables,
    used: &mut Option<(&'a str, Span)>,
    by_slot: &mut Option<(&'a str, u8)>,
) -> Floats {
    let mut stack = [0.0f64; MAX_STACK];
    let mut slots = [0.0f64; MAX_SLOTS];
    let mut sp = 0usize;
    for op in ops {
        match *op {
            Op::Store(_) | Op::CopySlot(..) | Op::LoadSlot(..) => {
                if !slot_step(*op, &mut stack, &mut sp, &mut slots, by_slot) {
                    continue;
                }
            }
            Op::BindRef(s, w) => {
                let Some(e) = symbols.lookup(w) else {
                    return Floats::Fails;
                };
                match &e.borrow().value {
                    Value::Num(n) if n.n == 1 && !n.colour => slots[s as usize] = n.v[0],
                    Value::Num(_) => return Floats::Mixed,
                    _ => return Floats::Fails,
                }
                continue;
            }
            Op::Num(x) => {
                stack[sp] = x;
                sp += 1;
            }
            Op::Load(w) => {
                let Some(e) = symbols.lookup(w) else {
                    return Floats::Fails;
                };
                let e = e.borrow();
                match &e.value {
                    Value::Num(n) if n.n == 1 && !n.colour => stack[sp] = n.v[0],
                    Value::Num(_) => return Floats::Mixed,
                    _ => return Floats::Fails,
                }
                *used = Some((w, e.declared_at));
                *by_slot = None;
                sp += 1;
            }
            Op::Infix(Infix::Arith(op)) => {
                sp -= 1;
                let (a, b) = (stack[sp - 1], stack[sp]);
                stack[sp - 1] = match op {
                    BinOp::Add => a + b,
                    BinOp::Sub => a - b,
                    BinOp::Mul => a * b,
                    BinOp::Div => {
                        if b == 0.0 {
                            return Floats::Fails;
                        }
                        a / b
                    }
                };
            }
            Op::Infix(Infix::Compare(op)) => {
                sp -= 1;
                stack[sp - 1] = compare(op, stack[sp - 1], stack[sp]);
            }
            Op::Logic(and) => {
                sp -= 1;
                stack[sp - 1] = logic(and, stack[sp - 1], stack[sp]);
            }
            Op::Neg => stack[sp - 1] = -stack[sp - 1],
            Op::Not => stack[sp - 1] = not(stack[sp - 1]),
            // A float has no components.
            Op::Component(Component::Index(_)) => return Floats::Fails,
            Op::Component(Component::Grey) => {
                stack[sp - 1] = grey(Numeric::float(stack[sp - 1])).v[0];
            }
            Op::Select => {
                sp -= 2;
                stack[sp - 1] = if stack[sp - 1].abs() > 1e-10 {
                    stack[sp]
                } else {
                    stack[sp + 1]
                };
            }
        }
        if !stack[sp - 1].is_finite() {
            return Floats::Fails;
        }
    }
    if sp == 1 {
        Floats::Value(stack[0])
    } else {
        Floats::Fails
    }
}

/// The steps of a macro's frame on either machine's values: whether the step pushed a
/// value (`LoadSlot`) rather than only moved one between the stack and the slots.
#[inline]
fn slot_step<'a, T: Copy>(
    op: Op<'a>,
    stack: &mut [T],
    sp: &mut usize,
    slots: &mut [T],
    by_slot: &mut Option<(&'a str, u8)>,
) -> bool {
    match op {
        Op::Store(s) => {
            *sp -= 1;
            slots[s as usize] = stack[*sp];
            false
        }
        Op::CopySlot(from, to) => {
            slots[to as usize] = slots[from as usize];
            false
        }
        Op::LoadSlot(s, w) => {
            stack[*sp] = slots[s as usize];
            *sp += 1;
            *by_slot = Some((w, s));
            true
        }
        _ => unreachable!("not a step of a frame"),
    }
}

/// Runs a program on values of any size.
#[inline(never)]
fn run_values<'a>(
    ops: &[Op<'a>],
    symbols: &SymbolTables,
    used: &mut Option<(&'a str, Span)>,
    by_slot: &mut Option<(&'a str, u8)>,
) -> Option<Numeric> {
    let mut stack = [Numeric::float(0.0); MAX_STACK];
    let mut slots = [Numeric::float(0.0); MAX_SLOTS];
    let mut sp = 0usize;
    for op in ops {
        match *op {
            Op::Store(_) | Op::CopySlot(..) | Op::LoadSlot(..) => {
                if !slot_step(*op, &mut stack, &mut sp, &mut slots, by_slot) {
                    continue;
                }
            }
            Op::BindRef(s, w) => {
                let Value::Num(n) = &symbols.lookup(w)?.borrow().value else {
                    return None;
                };
                slots[s as usize] = *n;
                continue;
            }
            Op::Num(x) => {
                stack[sp] = Numeric::float(x);
                sp += 1;
            }
            Op::Load(w) => {
                let e = symbols.lookup(w)?.borrow();
                let Value::Num(n) = &e.value else {
                    return None;
                };
                stack[sp] = *n;
                *used = Some((w, e.declared_at));
                *by_slot = None;
                sp += 1;
            }
            Op::Infix(Infix::Arith(op)) => {
                sp -= 1;
                stack[sp - 1] = stack[sp - 1].binary(op, stack[sp])?;
            }
            Op::Infix(Infix::Compare(op)) => {
                sp -= 1;
                stack[sp - 1] = stack[sp - 1].zip(stack[sp], |a, b| compare(op, a, b));
            }
            Op::Logic(and) => {
                sp -= 1;
                stack[sp - 1] = stack[sp - 1].zip(stack[sp], |a, b| logic(and, a, b));
            }
            Op::Neg => stack[sp - 1] = stack[sp - 1].negated(),
            Op::Not => stack[sp - 1] = stack[sp - 1].map(not),
            Op::Component(Component::Index(i)) => {
                let v = stack[sp - 1];
                if v.n == 1 {
                    return None;
                }
                stack[sp - 1] = Numeric::float(v.v[i]);
            }
            Op::Component(Component::Grey) => stack[sp - 1] = grey(stack[sp - 1]),
            Op::Select => {
                sp -= 2;
                let c = stack[sp - 1];
                if c.n != 1 {
                    return None;
                }
                stack[sp - 1] = if c.v[0].abs() > 1e-10 {
                    stack[sp]
                } else {
                    stack[sp + 1]
                };
            }
        }
        if !stack[sp - 1].v.iter().all(|c| c.is_finite()) {
            return None;
        }
    }
    (sp == 1).then_some(stack[0])
}

#[cfg(test)]
mod tests {
    use super::super::{ParseContext, parse_scene};
    use crate::sdl::diagnostic::SourceFile;
    use proptest::prelude::*;

    /// What `#debug` wrote, or the error, with programs on or off.
    fn outcome(src: &str, compiled: bool) -> String {
        let f = SourceFile::new("t.pov", src);
        let ctx = ParseContext {
            compiled_expressions: compiled,
            ..ParseContext::default()
        };
        outcome_in(&f, ctx)
    }

    /// What `#debug` wrote, or the error with the places it points at.
    fn outcome_in(f: &SourceFile, ctx: ParseContext) -> String {
        match parse_scene(f, ctx) {
            Ok(s) => s.debug,
            Err(e) => format!(
                "error {}:{} {} {:?} {:?}",
                e.line, e.column, e.message, e.span, e.related
            ),
        }
    }

    /// A scene that reads `expr` three times in a loop (as a declared value, inside a
    /// condition and as a full expression in parentheses), with `A` a float, `V` a
    /// vector and `B` changing kind on the last turn.
    fn scene(expr: &str) -> String {
        format!(
            "#macro Half(X) X / 2 #end #macro Plus1() + 1 #end
             #macro Add(X, Y) #local C = X + Y * 2; C #end
             #macro Inc(X) X + 1 #end
             #macro Twice(X) #local T = X * 2; #local T = T + 0.5; T #end
             #macro Inner() X + 1 #end
             #macro Outer(X) #local Y = Inner(); Y * 2 #end
             #macro PassOn(X) Inc(X) #end
             #macro Shadow(X) #local A = X * 10; A + 1 #end
             #macro Param(Half) Half * 2 #end
             #macro Opt(X, optional Y) X #end
             #macro Deep(X) Twice(Twice(Twice(Twice(Twice(X))))) #end
             #declare A = 2; #declare V = <1, -2, 3>; #declare B = 0.5; #declare N = 0;
             #declare S = 1;
             #while (N < 3)
               #if (N = 2) #declare B = <1, 2, 3>; #macro Inc(X) X - 1 #end #end
               #declare R = {expr};
               #declare Q = ({expr});
               #if ({expr}) #debug \"t\" #else #debug \"f\" #end
               #debug concat(vstr(5, <0, 0, 0, 0, 0> + R, \",\", 0, 17), \" \")
               #debug concat(vstr(5, <0, 0, 0, 0, 0> + Q, \",\", 0, 17), \"\\n\")
               #declare N = N + 1;
             #end"
        )
    }

    #[test]
    fn programs_give_what_the_grammar_gives() {
        for expr in [
            "A + 1",
            "A * 2 - 3 / 4",
            "-A * -2",
            "!A + !0",
            "A < 3 & A > 1 | 0",
            "(A <= 2) + (A >= 2.0000000001) + (A != 2) + (A = 2)",
            "A > 1 ? A : -A",
            "(A ? 1 : 2) ? 3 : 4",
            "V.x + V.y * V.z",
            "V * A + 1",
            "V.gray",
            "A.gray",
            "B * 2",
            "B.x",
            "A / (A - 2)",
            "1e308 * 10",
            "(1e308 * 10 > 5)",
            "V ? 1 : 2",
            "A + N",
            "0 < A < 360",
            "Half(A) - Half(N)",
            "(Half(A) - Half(N)) * 2",
            "A Plus1()",
            "A + 1 #if (1) - 2 #end",
            "Add(A, 1)",
            "S + Add(N, 1) - Add(A, N)",
            "Inc(A) * 3",
            "-Inc(A)",
            "Twice(Inc(A))",
            "Outer(A)",
            "PassOn(A) + PassOn(N + 1)",
            "Shadow(A) + A",
            "Param(A)",
            "Opt(A)",
            "Add(A)",
            "Add(A, 1, 2)",
            "Deep(A)",
            "Add(V, 1)",
            "Add(B, A)",
            "Add(A, 1 / (A - 2))",
            "(Add(A, 1) < 10) ? Add(1, 1) : Inc(2)",
            "Add(A, 1) Plus1()",
        ] {
            let src = scene(expr);
            let (with, without) = (outcome(&src, true), outcome(&src, false));
            assert_eq!(with, without, "{expr}");
            if expr == "A + 1" {
                assert!(with.starts_with("t3.00000000000000000,"), "{with}");
            }
        }
    }

    /// A macro's value of the wrong kind points at the name's declaration, as the
    /// grammar does, wherever the value came from.
    #[test]
    fn programs_point_where_the_grammar_points() {
        for arg in ["V", "V + 0", "W", "<1, 2, 3>"] {
            let src = format!(
                "#macro Id(X) #local L = X; L #end #macro Id2(X) Id(X) #end
                 #macro Id3(X) X #end
                 #declare V = <1, 2, 3>; #declare W = V; #declare N = 0;
                 #while (N < 3) #declare N = N + 1;
                   #if (N = 2) sphere {{ 0, 0 + Id3({arg}) }} #end
                   #if (N = 3) sphere {{ 0, 0 + Id2({arg}) }} #end
                 #end"
            );
            let (with, without) = (outcome(&src, true), outcome(&src, false));
            assert!(with.starts_with("error"), "{with}");
            assert_eq!(with, without, "{arg}");
        }
    }

    /// Macro calls count towards the limit of loop turns and calls as in the grammar.
    #[test]
    fn programs_count_macro_calls() {
        let src = "#macro Add(X, Y) #local C = X + Y * 2; C #end
                   #declare S = 0; #declare I = 0;
                   #while (I < 100) #declare S = S + Add(I, 1) + Add(1, I); #declare I = I + 1; #end
                   #debug str(S, 0, 0)";
        for limit in [50, 150, 299, 300, 301, 400] {
            let f = SourceFile::new("t.pov", src);
            let run = |compiled| {
                outcome_in(
                    &f,
                    ParseContext {
                        compiled_expressions: compiled,
                        max_loop_iterations: limit,
                        ..ParseContext::default()
                    },
                )
            };
            assert_eq!(run(true), run(false), "{limit}");
        }
    }

    /// Random expressions over numbers, names and every operator.
    fn expression() -> impl Strategy<Value = String> {
        let leaf = prop_oneof![
            (0u32..5).prop_map(|n| n.to_string()),
            Just("0.5".to_string()),
            Just("A".to_string()),
            Just("B".to_string()),
            Just("N".to_string()),
            Just("V.y".to_string()),
            Just("Add(N, A)".to_string()),
            Just("Inc(B)".to_string()),
            Just("Twice(Half(A))".to_string()),
        ];
        leaf.prop_recursive(4, 24, 3, |inner| {
            let ops = prop::sample::select(vec![
                "+", "-", "*", "/", "<", ">", "<=", ">=", "=", "!=", "&", "|",
            ]);
            prop_oneof![
                (inner.clone(), ops, inner.clone()).prop_map(|(a, o, b)| format!("{a} {o} {b}")),
                inner.clone().prop_map(|a| format!("-{a}")),
                inner.clone().prop_map(|a| format!("!{a}")),
                inner.clone().prop_map(|a| format!("({a})")),
                (inner.clone(), inner.clone(), inner)
                    .prop_map(|(c, a, b)| format!("({c} ? {a} : {b})")),
            ]
        })
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(200))]
        #[test]
        fn random_programs_give_what_the_grammar_gives(expr in expression()) {
            let src = scene(&expr);
            prop_assert_eq!(outcome(&src, true), outcome(&src, false), "{}", expr);
        }
    }
}
