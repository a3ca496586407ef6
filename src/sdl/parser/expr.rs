//! Expression grammar, with POV-Ray's levels (`express.cpp`): a float or vector
//! expression where the grammar expects one is a sum of terms (`Parse_Float` reads
//! `Parse_Rel_Factor`); inside parentheses, in declarations and macro arguments the full
//! expression adds comparisons, `&`, `|` and `? :`.

use glam::DVec3;

use super::*;

impl<'a> Parser<'a> {
    /// A sum of terms: what POV-Ray reads for a float or vector parameter.
    pub(super) fn parse_expr(&mut self) -> PResult<Numeric> {
        let start = self.peek_span()?;
        let v = self.parse_sum()?;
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
        let start = self.peek_span()?;
        let c = self.parse_logical()?;
        if !self.peek()?.kind.is_punct('?') {
            return self.check_finite(c, start);
        }
        let q = self.next()?;
        if c.n != 1 {
            return Err(self.error(
                start.to(q.span),
                "the condition of `? :` must be a float",
                "not a float",
            ));
        }
        let a = self.parse_full_expr()?;
        self.expect_punct(':', "in `? :`")?;
        let b = self.parse_full_expr()?;
        Ok(if c.v[0].abs() > 1e-10 { a } else { b })
    }

    fn parse_logical(&mut self) -> PResult<Numeric> {
        let mut lhs = self.parse_relation()?;
        loop {
            let op = match self.peek()?.kind {
                TokenKind::Punct('&') => '&',
                TokenKind::Punct('|') => '|',
                _ => return Ok(lhs),
            };
            self.next()?;
            let rhs = self.parse_relation()?;
            lhs = lhs.zip(rhs, |a, b| {
                let (a, b) = (a.abs() > 1e-10, b.abs() > 1e-10);
                bool_f(if op == '&' { a && b } else { a || b })
            });
        }
    }

    fn parse_relation(&mut self) -> PResult<Numeric> {
        if self.primed.is_none() {
            let t = self.peek()?;
            match t.kind {
                TokenKind::Str(_) => return self.parse_string_relation(),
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
                            return self.parse_string_relation();
                        }
                        _ => {}
                    }
                }
                _ => {}
            }
        }
        let mut lhs = self.parse_sum()?;
        // Comparisons chain left to right, as in POV-Ray (`0 < M < 360` is `(0 < M) < 360`).
        loop {
            let op = match self.peek()?.kind {
                TokenKind::Punct('<') => "<",
                TokenKind::Punct('>') => ">",
                TokenKind::Punct('=') => "=",
                TokenKind::Op(o) => o,
                _ => return Ok(lhs),
            };
            self.next()?;
            let rhs = self.parse_sum()?;
            // POV-Ray: `<=`, `=`, `>=` and `!=` compare with a tolerance (`ftrue` of the
            // difference, |d| > 1e-10); `<` and `>` exactly.
            lhs = lhs.zip(rhs, |a, b| {
                let differ = (a - b).abs() > 1e-10;
                bool_f(match op {
                    "<" => a < b,
                    ">" => a > b,
                    "<=" => a <= b || !differ,
                    ">=" => a >= b || !differ,
                    "=" => !differ,
                    _ => differ,
                })
            });
        }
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

    fn parse_sum(&mut self) -> PResult<Numeric> {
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

    pub(super) fn parse_term(&mut self) -> PResult<Numeric> {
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

    /// One unary expression; every nested expression passes here, so this is where
    /// the nesting depth is limited ([`MAX_NESTING`]): deep input is an error, never a
    /// stack overflow.
    pub(super) fn parse_unary(&mut self) -> PResult<Numeric> {
        let start = self.peek_span()?;
        if self.depth >= MAX_NESTING {
            return Err(self.error(
                start,
                format!("expressions are nested more than {MAX_NESTING} deep"),
                "too deeply nested",
            ));
        }
        self.depth += 1;
        let v = self.parse_unary_inner();
        self.depth -= 1;
        // Only a function or an operator makes a NaN or an infinity: check what they made.
        match v {
            Ok(n) if n.v.iter().all(|c| c.is_finite()) => Ok(n),
            other => self.check_finite(other?, start),
        }
    }

    fn parse_unary_inner(&mut self) -> PResult<Numeric> {
        if self.primed.is_some() {
            return self.parse_postfix();
        }
        match self.peek()?.kind {
            TokenKind::Punct('-') => {
                self.next()?;
                Ok(self.parse_unary()?.negated())
            }
            TokenKind::Punct('+') => {
                self.next()?;
                self.parse_unary()
            }
            TokenKind::Punct('!') => {
                self.next()?;
                let v = self.parse_unary()?;
                Ok(v.map(|a| bool_f(a.abs() <= 1e-10)))
            }
            _ => self.parse_postfix(),
        }
    }

    /// A primary followed by any `.x`, `.red`, … component selections.
    pub(super) fn parse_postfix(&mut self) -> PResult<Numeric> {
        let mut v = match self.primed.take() {
            Some(v) => v,
            None => self.parse_primary()?,
        };
        while self.peek()?.kind.is_punct('.') {
            let dot = self.next()?;
            let m = self.next()?;
            let index = match m.kind {
                TokenKind::Ident("x" | "u" | "red") => 0,
                TokenKind::Ident("y" | "v" | "green") => 1,
                TokenKind::Ident("z" | "blue") => 2,
                TokenKind::Ident("t" | "filter") => 3,
                TokenKind::Ident("transmit") => 4,
                TokenKind::Ident("gray" | "grey") => {
                    v = Numeric::float(v.v[0] * 0.297 + v.v[1] * 0.589 + v.v[2] * 0.114);
                    continue;
                }
                _ => {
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
            v = Numeric::float(v.v[index]);
        }
        Ok(v)
    }

    pub(super) fn parse_primary(&mut self) -> PResult<Numeric> {
        let t = self.next()?;
        match t.kind {
            TokenKind::Number(x) => Ok(Numeric::float(x)),
            TokenKind::Punct('(') => {
                let v = self.parse_full_expr()?;
                self.expect_punct(')', "to close the parenthesis")?;
                Ok(v)
            }
            TokenKind::Punct('<') => {
                // The commas between components are optional, as POV-Ray's `Parse_Comma`
                // makes them (`translate < -1 0 0 >` in woods.inc): after a component comes
                // `,`, `>` or the next component, up to five.
                let mut comps = vec![self.parse_float_in_vector()?];
                loop {
                    if self.eat_punct(',')? {
                        comps.push(self.parse_float_in_vector()?);
                        continue;
                    }
                    let starts_component = match self.peek()?.kind {
                        TokenKind::Number(_) | TokenKind::Punct('(' | '-' | '+' | '!') => true,
                        TokenKind::Ident(w) => starts_component_word(w),
                        _ => false,
                    };
                    if comps.len() >= 5 || !starts_component {
                        break;
                    }
                    comps.push(self.parse_float_in_vector()?);
                }
                let close = self.next()?;
                if !close.kind.is_punct('>') {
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
                Ok(Numeric {
                    n: comps.len(),
                    v,
                    colour: false,
                })
            }
            TokenKind::Ident(word) => self.parse_identifier_value(word, t),
            _ => Err(self.expected(t, "a number, vector or identifier")),
        }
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

    pub(super) fn parse_identifier_value(
        &mut self,
        word: &'a str,
        t: Token<'a>,
    ) -> PResult<Numeric> {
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
            "clock" => Numeric::float(self.ctx.clock),
            "clock_delta" => Numeric::float(0.0),
            "clock_on" => Numeric::float(0.0),
            "frame_number" | "initial_frame" | "final_frame" => Numeric::float(0.0),
            "initial_clock" => Numeric::float(0.0),
            "final_clock" => Numeric::float(1.0),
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

/// 1.0 for true, 0.0 for false.
pub(super) fn bool_f(b: bool) -> f64 {
    if b { 1.0 } else { 0.0 }
}

/// True when the word can start a float expression inside a vector (a declared name or
/// macro, a function, or a constant such as `pi` or `x`).
fn starts_component_word(w: &str) -> bool {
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
        "clock_delta",
        "clock_on",
        "true",
        "false",
        "yes",
        "no",
        "on",
        "off",
        "version",
        "frame_number",
        "initial_clock",
        "final_clock",
        "initial_frame",
        "final_frame",
        "image_width",
        "image_height",
        "now",
    ];
    !is_reserved(w) || super::functions::is_function(w) || CONSTANTS.contains(&w)
}
