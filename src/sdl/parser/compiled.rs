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
//! is made only from text with no directive, macro call, string, keyword or vector
//! literal in it, so running it instead of reading the text has no other effect than the
//! value and the read position.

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

/// The key of a place: text, byte offset of the first token and entry point, packed
/// ([`place`]).
pub(super) type Place = u64;

/// The key of the expression read at `level` from byte `pos` of text `file`.
fn place(file: u32, pos: usize, level: Level) -> Place {
    (u64::from(file) << 40) | ((pos as u64) << 2) | level as u64
}

/// Reads tokens ahead of the parser to make a program.
struct Compiler<'p, 'a> {
    parser: &'p Parser<'a>,
    lexer: super::super::lexer::Lexer<'a>,
    cur: Token<'a>,
    last: Span,
    ops: Vec<Op<'a>>,
    depth: usize,
    /// Values on the stack after the steps so far.
    stack: usize,
}

/// Why a program cannot be made (the text is read by the grammar).
struct NotCompilable;

type CResult = Result<(), NotCompilable>;

impl<'p, 'a> Compiler<'p, 'a> {
    fn advance(&mut self) -> CResult {
        self.last = self.cur.span;
        self.cur = self.lexer.next_token().map_err(|_| NotCompilable)?;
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
        } = &self.compiled.programs[index]
        else {
            return None;
        };
        if after.is_some_and(|w| self.symbols.may_be_macro(w)) {
            return None;
        }
        let value = run(ops, &self.symbols, &mut self.used_symbol)?;
        if level == Level::Cond && value.n != 1 {
            return None;
        }
        self.stream.top_mut().lexer.set_pos(last.end);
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
            lexer,
            cur: start,
            last: start.span,
            ops: Vec::new(),
            depth: 0,
            stack: 0,
        };
        let ok = match level {
            Level::Sum | Level::Declare => c.arith(SUM),
            Level::Full | Level::Cond => c.full(),
        };
        if ok.is_err() || c.ops.is_empty() {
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
        Compiled::Program {
            ops: c.ops.into_boxed_slice(),
            last,
            name,
            after,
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
    symbols: &SymbolTables,
    used: &mut Option<(&'a str, Span)>,
) -> Option<Numeric> {
    match run_floats(ops, symbols, used) {
        Floats::Value(x) => Some(Numeric::float(x)),
        Floats::Fails => None,
        Floats::Mixed => run_values(ops, symbols, used),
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
) -> Floats {
    let mut stack = [0.0f64; MAX_STACK];
    let mut sp = 0usize;
    for op in ops {
        match *op {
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

/// Runs a program on values of any size.
#[inline(never)]
fn run_values<'a>(
    ops: &[Op<'a>],
    symbols: &SymbolTables,
    used: &mut Option<(&'a str, Span)>,
) -> Option<Numeric> {
    let mut stack = [Numeric::float(0.0); MAX_STACK];
    let mut sp = 0usize;
    for op in ops {
        match *op {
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
        match parse_scene(&f, ctx) {
            Ok(s) => s.debug,
            Err(e) => format!("error {}:{} {}", e.line, e.column, e.message),
        }
    }

    /// A scene that reads `expr` three times in a loop (as a declared value, inside a
    /// condition and as a full expression in parentheses), with `A` a float, `V` a
    /// vector and `B` changing kind on the last turn.
    fn scene(expr: &str) -> String {
        format!(
            "#macro Half(X) X / 2 #end #macro Plus1() + 1 #end
             #declare A = 2; #declare V = <1, -2, 3>; #declare B = 0.5; #declare N = 0;
             #while (N < 3)
               #if (N = 2) #declare B = <1, 2, 3>; #end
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
        ] {
            let src = scene(expr);
            let (with, without) = (outcome(&src, true), outcome(&src, false));
            assert_eq!(with, without, "{expr}");
            if expr == "A + 1" {
                assert!(with.starts_with("t3.00000000000000000,"), "{with}");
            }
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
