//! Expression grammar, with POV-Ray's levels (`express.cpp`): a float or vector
//! expression where the grammar expects one is a sum of terms (`Parse_Float` reads
//! `Parse_Rel_Factor`), and so is a declared value, a macro argument, an array element or a
//! spline point (`Parse_RValue` reads `Parse_Unknown_Vector`, a sum too: `<a,b> <c,d>` in
//! an initialiser is two vectors, not a comparison); inside parentheses the full
//! expression adds comparisons, `&`, `|` and `? :`.

use glam::DVec3;

use super::compiled::Level;
use super::*;

impl<'a> Parser<'a> {
    /// A sum of terms: what POV-Ray reads for a float or vector parameter.
    pub(super) fn parse_expr(&mut self) -> PResult<Numeric> {
        let start = self.peek_span()?;
        if let Some(v) = self.try_compiled(Level::Sum) {
            return Ok(v);
        }
        let v = self.parse_arith(SUM)?;
        self.check_finite(v, start)
    }

    /// The start of the next token, or of the operand already read.
    fn peek_span(&mut self) -> PResult<Span> {
        if self.primed.is_some() {
            return Ok(self.last_span);
        }
        Ok(self.peek()?.span)
    }

    /// A full expression: `c ? a : b` over `|`/`&` over comparisons over sums.
    pub(super) fn parse_full_expr(&mut self) -> PResult<Numeric> {
        let mut v = Numeric::float(0.0);
        self.full_expr_into(&mut v)?;
        Ok(v)
    }

    /// [`Parser::parse_full_expr`] into `out`.
    fn full_expr_into(&mut self, out: &mut Numeric) -> PResult<()> {
        let start = self.peek_span()?;
        if let Some(v) = self.try_compiled(Level::Full) {
            *out = v;
            return Ok(());
        }
        self.logical_into(out)?;
        if !self.peek()?.kind.is_punct('?') {
            if !out.v.iter().all(|c| c.is_finite()) {
                *out = self.check_finite(*out, start)?;
            }
            return Ok(());
        }
        let q = self.next()?;
        if out.n != 1 {
            return Err(self.error(
                start.to(q.span),
                "the condition of `? :` must be a float",
                "not a float",
            ));
        }
        let c = out.v[0];
        let mut a = Numeric::float(0.0);
        self.full_expr_into(&mut a)?;
        self.expect_punct(':', "in `? :`")?;
        self.full_expr_into(out)?;
        if c.abs() > 1e-10 {
            *out = a;
        }
        Ok(())
    }

    /// `|` and `&` over comparisons, left to right, into `lhs`.
    fn logical_into(&mut self, lhs: &mut Numeric) -> PResult<()> {
        self.relation_into(lhs)?;
        loop {
            let op = match self.peek()?.kind {
                TokenKind::Punct('&') => '&',
                TokenKind::Punct('|') => '|',
                _ => return Ok(()),
            };
            self.next()?;
            let mut rhs = Numeric::float(0.0);
            self.relation_into(&mut rhs)?;
            *lhs = lhs.zip(rhs, |a, b| logic(op == '&', a, b));
        }
    }

    /// Comparisons over sums, or a comparison of strings, into `out`.
    fn relation_into(&mut self, out: &mut Numeric) -> PResult<()> {
        if self.primed.is_none() {
            let t = *self.peek()?;
            match t.kind {
                TokenKind::Str(_) => {
                    *out = self.parse_string_relation()?;
                    return Ok(());
                }
                TokenKind::Ident(w) => {
                    // One look-up says whether a declared name is a string or a number;
                    // a number is read here as the first operand, as the primary would.
                    let held = self.symbols.lookup(w).map(|e| {
                        let e = e.borrow();
                        match &e.value {
                            Value::Num(n) => Some((*n, e.declared_at)),
                            _ => None,
                        }
                    });
                    match held {
                        Some(Some((n, at))) => {
                            self.next()?;
                            self.used_symbol = Some((w, at));
                            self.primed = Some(n);
                        }
                        Some(None) | None if self.starts_string(t) => {
                            *out = self.parse_string_relation()?;
                            return Ok(());
                        }
                        _ => {}
                    }
                }
                _ => {}
            }
        }
        // Comparisons chain left to right, as in POV-Ray (`0 < M < 360` is `(0 < M) < 360`).
        self.arith_into(COMPARE, out)
    }

    /// `"a" < "b"` and the other comparisons of strings (POV-Ray's
    /// `Parse_Rel_String_Term`), by code point.
    fn parse_string_relation(&mut self) -> PResult<Numeric> {
        let lhs = self.parse_string()?;
        let t = self.next()?;
        let op = match t.kind {
            TokenKind::Punct('<') => "<",
            TokenKind::Punct('>') => ">",
            TokenKind::Punct('=') => "=",
            TokenKind::Op(o) => o,
            _ => return Err(self.expected(t, "a string comparison operator (<, <=, =, !=, >=, >)")),
        };
        let rhs = self.parse_string()?;
        let ord = lhs.cmp(&rhs);
        use std::cmp::Ordering::*;
        Ok(Numeric::float(bool_f(match op {
            "<" => ord == Less,
            "<=" => ord != Greater,
            "=" => ord == Equal,
            "!=" => ord != Equal,
            ">=" => ord != Less,
            _ => ord == Greater,
        })))
    }

    /// Refuses infinite and NaN results (`1e308*10`, `sqrt(-1)`), pointing at the
    /// expression that produced them.
    fn check_finite(&self, v: Numeric, start: Span) -> PResult<Numeric> {
        let comps = &v.v[..v.n.max(1)];
        if let Some(bad) = comps.iter().find(|c| !c.is_finite()) {
            let what = if bad.is_nan() {
                "not a number (NaN)"
            } else {
                "infinite"
            };
            return Err(self.error(
                start.to(self.last_span),
                format!("the value of this expression is {what}"),
                format!("evaluates to {bad}"),
            ));
        }
        Ok(v)
    }

    /// Comparisons over sums over products over unary expressions, by precedence
    /// climbing: operators binding at least as tightly as `min` ([`COMPARE`], [`SUM`],
    /// [`PRODUCT`]) are read, each left to right, as POV-Ray's `Parse_Rel_Factor`,
    /// `Parse_Sum` and `Parse_Product` read them.
    fn parse_arith(&mut self, min: u8) -> PResult<Numeric> {
        let mut lhs = Numeric::float(0.0);
        self.arith_into(min, &mut lhs)?;
        Ok(lhs)
    }

    /// [`Parser::parse_arith`] into `lhs`: values are made where they are kept, not
    /// passed up by value through each level.
    fn arith_into(&mut self, min: u8, lhs: &mut Numeric) -> PResult<()> {
        self.unary_into(lhs)?;
        loop {
            let t = *self.peek()?;
            let Some((op, level)) = infix(t.kind) else {
                return Ok(());
            };
            if level < min {
                return Ok(());
            }
            self.next()?;
            let mut rhs = Numeric::float(0.0);
            if level == PRODUCT {
                self.unary_into(&mut rhs)?;
            } else {
                self.arith_into(level + 1, &mut rhs)?;
            }
            *lhs = match op {
                Infix::Arith(op) => lhs.binary(op, rhs).ok_or_else(|| {
                    self.error(
                        t.span.to(self.last_span),
                        "division by zero",
                        "divides by zero",
                    )
                })?,
                Infix::Compare(op) => lhs.zip(rhs, |a, b| compare(op, a, b)),
            };
        }
    }

    /// One unary expression; every nested expression passes here, so this is where
    /// the nesting depth is limited ([`MAX_NESTING`]): deep input is an error, never a
    /// stack overflow.
    fn unary_into(&mut self, out: &mut Numeric) -> PResult<()> {
        let start = self.peek_span()?;
        if self.depth >= MAX_NESTING {
            return Err(self.error(
                start,
                format!("expressions are nested more than {MAX_NESTING} deep"),
                "too deeply nested",
            ));
        }
        self.depth += 1;
        let r = self.unary_inner_into(out);
        self.depth -= 1;
        r?;
        // Only a function or an operator makes a NaN or an infinity: check what they made.
        if !out.v.iter().all(|c| c.is_finite()) {
            *out = self.check_finite(*out, start)?;
        }
        Ok(())
    }

    fn unary_inner_into(&mut self, out: &mut Numeric) -> PResult<()> {
        if self.primed.is_some() {
            return self.postfix_into(out);
        }
        match self.peek()?.kind {
            TokenKind::Punct('-') => {
                self.next()?;
                self.unary_into(out)?;
                *out = out.negated();
            }
            TokenKind::Punct('+') => {
                self.next()?;
                self.unary_into(out)?;
            }
            TokenKind::Punct('!') => {
                self.next()?;
                self.unary_into(out)?;
                *out = out.map(not);
            }
            _ => self.postfix_into(out)?,
        }
        Ok(())
    }

    /// A primary followed by any `.x`, `.red`, … component selections.
    pub(super) fn parse_postfix(&mut self) -> PResult<Numeric> {
        let mut v = Numeric::float(0.0);
        self.postfix_into(&mut v)?;
        Ok(v)
    }

    /// [`Parser::parse_postfix`] into `v`.
    fn postfix_into(&mut self, v: &mut Numeric) -> PResult<()> {
        match self.primed.take() {
            Some(p) => *v = p,
            None => self.primary_into(v)?,
        }
        while self.peek()?.kind.is_punct('.') {
            let dot = self.next()?;
            let m = self.next()?;
            let index = match component(m.kind) {
                Some(Component::Index(i)) => i,
                Some(Component::Grey) => {
                    *v = grey(*v);
                    continue;
                }
                None => {
                    return Err(self.expected(
                        m,
                        "a component after `.` (x, y, z, t, u, v, red, green, blue, filter, transmit, gray)",
                    ));
                }
            };
            if v.n == 1 {
                return Err(self.error(
                    dot.span.to(m.span),
                    "a float has no components",
                    "not a vector",
                ));
            }
            *v = Numeric::float(v.v[index]);
        }
        Ok(())
    }

    /// A number, a parenthesised expression, a vector or a name's value, into `out`.
    fn primary_into(&mut self, out: &mut Numeric) -> PResult<()> {
        let t = self.next()?;
        *out = match t.kind {
            TokenKind::Number(x) => Numeric::float(x),
            TokenKind::Punct('(') => {
                self.full_expr_into(out)?;
                self.expect_punct(')', "to close the parenthesis")?;
                return Ok(());
            }
            TokenKind::Punct('<') => self.vector_literal(t)?,
            TokenKind::Ident(word) => return self.identifier_into(word, t, out),
            _ => return Err(self.expected(t, "a number, vector or identifier")),
        };
        Ok(())
    }

    /// The rest of a vector literal `<a, b, …>` after its `<` (token `t`), out of line so
    /// that its frame does not weigh on every level of a nested expression. The commas
    /// between components are optional, as POV-Ray's `Parse_Comma` makes them
    /// (`translate < -1 0 0 >` in woods.inc): after a component comes `,`, `>` or the
    /// next component, up to five.
    #[inline(never)]
    fn vector_literal(&mut self, t: Token<'a>) -> PResult<Numeric> {
        // Up to five components are kept; more (after commas) are counted for the message.
        let mut v = [0.0; 5];
        let mut n = 0;
        loop {
            let c = self.parse_float_in_vector()?;
            if n < 5 {
                v[n] = c;
            }
            n += 1;
            if self.eat_punct(',')? {
                // A comma after the second, third or fourth component may end the
                // vector (`<0.2, 0.1, 0.5,>`), as POV-Ray's optional commas let it.
                if (2..=4).contains(&n) && self.peek()?.kind.is_punct('>') {
                    break;
                }
                continue;
            }
            let starts_component = match self.peek()?.kind {
                TokenKind::Number(_) | TokenKind::Punct('(' | '-' | '+' | '!') => true,
                TokenKind::Ident(w) => starts_component_word(w),
                _ => false,
            };
            if n >= 5 || !starts_component {
                break;
            }
        }
        let close = self.next()?;
        if !close.kind.is_punct('>') {
            return Err(self.expected(close, "`,` or `>` in a vector"));
        }
        if !(2..=5).contains(&n) {
            return Err(self.error(
                t.span.to(close.span),
                format!("a vector has 2 to 5 components, this one has {n}"),
                "wrong number of components",
            ));
        }
        Ok(Numeric {
            n,
            v,
            colour: false,
        })
    }

    pub(super) fn parse_float_in_vector(&mut self) -> PResult<f64> {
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

    /// The value of the name `word` (token `t`) in an expression, into `out`: a declared
    /// number, a function or spline called, or a built-in constant.
    fn identifier_into(&mut self, word: &'a str, t: Token<'a>, out: &mut Numeric) -> PResult<()> {
        // A declared number, the common case, is copied straight into place.
        if let Some(e) = self.symbols.lookup(word) {
            let e = e.borrow();
            if let Value::Num(n) = &e.value {
                *out = *n;
                let at = e.declared_at;
                drop(e);
                self.used_symbol = Some((word, at));
                return Ok(());
            }
        }
        *out = self.identifier_value_slow(word, t)?;
        Ok(())
    }

    /// [`Parser::identifier_into`] for anything but a declared number (out of line: its
    /// frame would weigh on every level of a nested expression).
    #[inline(never)]
    fn identifier_value_slow(&mut self, word: &'a str, t: Token<'a>) -> PResult<Numeric> {
        /// What a declared name holds, as far as an expression needs to know.
        enum Found {
            Num(Numeric),
            Function(std::sync::Arc<crate::vm::Function>),
            Spline(std::sync::Arc<crate::scene::spline::Spline>),
            Other,
        }
        let found = self.symbols.lookup(word).map(|e| {
            let e = e.borrow();
            // A number is copied out at once; anything else is read through its indices.
            let v = match &e.value {
                Value::Num(n) => Found::Num(*n),
                Value::Function(f) => Found::Function(f.clone()),
                Value::Spline(s) => Found::Spline(s.clone()),
                _ => Found::Other,
            };
            (v, e.declared_at)
        });
        if let Some((v, at)) = found {
            let v = match v {
                Found::Function(f) => return self.call_function(f, word, t),
                Found::Spline(sp) => return self.call_spline(sp, word),
                Found::Num(n) => {
                    self.used_symbol = Some((word, at));
                    return Ok(n);
                }
                Found::Other => {
                    self.used_symbol = Some((word, at));
                    self.identifier_value(word)?.expect("declared")
                }
            };
            return match v {
                Value::Num(n) => Ok(n),
                other => Err(self
                    .error(
                        t.span.to(self.last_span),
                        format!(
                            "expected a number, vector or colour, found `{word}`, which is {}",
                            other.kind_name()
                        ),
                        format!("{} identifier", other.kind_name()),
                    )
                    .with_related(at, &format!("`{word}` is declared here"))),
            };
        }
        Ok(match word {
            "x" => Numeric::vector(DVec3::X),
            "y" => Numeric::vector(DVec3::Y),
            "z" => Numeric::vector(DVec3::Z),
            "t" => Numeric {
                n: 4,
                v: [0.0, 0.0, 0.0, 1.0, 0.0],
                colour: false,
            },
            "u" => Numeric {
                n: 2,
                v: [1.0, 0.0, 0.0, 0.0, 0.0],
                colour: false,
            },
            "v" => Numeric {
                n: 2,
                v: [0.0, 1.0, 0.0, 0.0, 0.0],
                colour: false,
            },
            "pi" => Numeric::float(std::f64::consts::PI),
            "tau" => Numeric::float(std::f64::consts::TAU),
            "true" | "yes" | "on" => Numeric::float(1.0),
            "false" | "no" | "off" => Numeric::float(0.0),
            "image_width" => Numeric::float(self.ctx.image_width),
            "image_height" => Numeric::float(self.ctx.image_height),
            "version" => Numeric::float(self.version),
            "clock" => Numeric::float(self.ctx.frame.clock),
            "clock_on" => Numeric::float(f64::from(u8::from(self.ctx.frame.clock_on))),
            w if COLOUR_WORDS.contains(&w) => {
                // A colour inside an expression (`rgb 1 * 0.5` or `(rgb x) + ...`): give the
                // keyword back and read the whole colour.
                self.unget(t);
                return Ok(Numeric::from_colour(self.parse_colour()?));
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

    /// Points a wrong-kind error at the declaration of the name the expression used,
    /// when it used one.
    fn point_at_declaration(&self, e: Box<SyntaxError>, v: &Numeric) -> Box<SyntaxError> {
        match self.used_symbol {
            Some((name, at)) => e.with_note_at(
                at,
                || self.sources.location(at),
                &format!("`{name}` is declared here as {}", v.kind_name()),
            ),
            None => e,
        }
    }

    pub(super) fn parse_float(&mut self) -> PResult<f64> {
        let start = self.peek()?.span;
        self.used_symbol = None;
        let v = self.parse_expr()?;
        if v.n != 1 {
            let e = self.error(
                start.to(self.last_span),
                format!("expected a float, found {}", v.kind_name()),
                "expected a float",
            );
            return Err(self.point_at_declaration(e, &v));
        }
        Ok(v.v[0])
    }

    pub(super) fn parse_vector(&mut self) -> PResult<DVec3> {
        let start = self.peek()?.span;
        self.used_symbol = None;
        let v = self.parse_expr()?;
        if v.n > 3 {
            let e = self.error(
                start.to(self.last_span),
                format!("expected a vector, found {}", v.kind_name()),
                "expected a 3-D vector",
            );
            return Err(self.point_at_declaration(e, &v));
        }
        Ok(v.as_vector())
    }
}

/// Binding level of the comparisons.
pub(super) const COMPARE: u8 = 1;
/// Binding level of `+` and `-`.
pub(super) const SUM: u8 = 2;
/// Binding level of `*` and `/`.
pub(super) const PRODUCT: u8 = 3;

/// The binary operator token `kind` is, with its binding level, if it is one.
#[inline]
pub(super) fn infix(kind: TokenKind<'_>) -> Option<(Infix, u8)> {
    Some(match kind {
        TokenKind::Punct('*') => (Infix::Arith(BinOp::Mul), PRODUCT),
        TokenKind::Punct('/') => (Infix::Arith(BinOp::Div), PRODUCT),
        TokenKind::Punct('+') => (Infix::Arith(BinOp::Add), SUM),
        TokenKind::Punct('-') => (Infix::Arith(BinOp::Sub), SUM),
        TokenKind::Punct('<') => (Infix::Compare("<"), COMPARE),
        TokenKind::Punct('>') => (Infix::Compare(">"), COMPARE),
        TokenKind::Punct('=') => (Infix::Compare("="), COMPARE),
        TokenKind::Op(o) => (Infix::Compare(o), COMPARE),
        _ => return None,
    })
}

/// A binary operator of [`Parser::parse_arith`].
#[derive(Debug, Clone, Copy)]
pub(super) enum Infix {
    /// `+ - * /`.
    Arith(BinOp),
    /// `< <= = != >= >`.
    Compare(&'static str),
}

/// The comparison `op` (`<`, `>`, `<=`, `>=`, `=`, `!=`) of `a` and `b`, 1 or 0. POV-Ray:
/// `<=`, `=`, `>=` and `!=` compare with a tolerance (`ftrue` of the difference,
/// |d| > 1e-10); `<` and `>` exactly.
pub(super) fn compare(op: &str, a: f64, b: f64) -> f64 {
    let differ = (a - b).abs() > 1e-10;
    bool_f(match op {
        "<" => a < b,
        ">" => a > b,
        "<=" => a <= b || !differ,
        ">=" => a >= b || !differ,
        "=" => !differ,
        _ => differ,
    })
}

/// `a & b` (`and`) or `a | b` of POV-Ray's truth values (|x| > 1e-10), 1 or 0.
pub(super) fn logic(and: bool, a: f64, b: f64) -> f64 {
    let (a, b) = (a.abs() > 1e-10, b.abs() > 1e-10);
    bool_f(if and { a && b } else { a || b })
}

/// `!a`: 1 when `a` is false (|a| ≤ 1e-10), else 0.
pub(super) fn not(a: f64) -> f64 {
    bool_f(a.abs() <= 1e-10)
}

/// What a word after `.` selects.
#[derive(Debug, Clone, Copy)]
pub(super) enum Component {
    /// Component `i` (`x u red` 0, `y v green` 1, `z blue` 2, `t filter` 3, `transmit` 4).
    Index(usize),
    /// `gray`/`grey`: the weighted grey of the first three.
    Grey,
}

/// The component the token `kind` after `.` names, if it names one.
pub(super) fn component(kind: TokenKind<'_>) -> Option<Component> {
    Some(match kind {
        TokenKind::Ident("x" | "u" | "red") => Component::Index(0),
        TokenKind::Ident("y" | "v" | "green") => Component::Index(1),
        TokenKind::Ident("z" | "blue") => Component::Index(2),
        TokenKind::Ident("t" | "filter") => Component::Index(3),
        TokenKind::Ident("transmit") => Component::Index(4),
        TokenKind::Ident("gray" | "grey") => Component::Grey,
        _ => return None,
    })
}

/// `.gray` of `v`: POV-Ray's `0.297 r + 0.589 g + 0.114 b`, in that order.
pub(super) fn grey(v: Numeric) -> Numeric {
    Numeric::float(v.v[0] * 0.297 + v.v[1] * 0.589 + v.v[2] * 0.114)
}

/// 1.0 for true, 0.0 for false.
pub(super) fn bool_f(b: bool) -> f64 {
    if b { 1.0 } else { 0.0 }
}

/// True when the word can start a float expression inside a vector (a declared name or
/// macro, a function, or a constant such as `pi` or `x`).
pub(super) fn starts_component_word(w: &str) -> bool {
    const CONSTANTS: &[&str] = &[
        "pi",
        "tau",
        "x",
        "y",
        "z",
        "t",
        "u",
        "v",
        "clock",
        "clock_on",
        "true",
        "false",
        "yes",
        "no",
        "on",
        "off",
        "version",
        "image_width",
        "image_height",
        "now",
    ];
    !is_reserved(w) || super::functions::is_function(w) || CONSTANTS.contains(&w)
}
