//! Expression grammar: floats, vectors, identifiers, built-in functions.

use glam::DVec3;

use super::*;

impl<'a> Parser<'_, 'a> {
    pub(super) fn parse_expr(&mut self) -> PResult<Value> {
        let start = self.peek()?.span;
        let v = self.parse_sum()?;
        self.check_finite(v, start)
    }

    /// Refuses infinite and NaN results (`1e308*10`, `sqrt(-1)`), pointing at the
    /// expression that produced them.
    fn check_finite(&self, v: Value, start: Span) -> PResult<Value> {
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

    fn parse_sum(&mut self) -> PResult<Value> {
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

    pub(super) fn parse_term(&mut self) -> PResult<Value> {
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
    pub(super) fn parse_unary(&mut self) -> PResult<Value> {
        let start = self.peek()?.span;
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
        self.check_finite(v?, start)
    }

    fn parse_unary_inner(&mut self) -> PResult<Value> {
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

    pub(super) fn parse_primary(&mut self) -> PResult<Value> {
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

    pub(super) fn parse_identifier_value(&mut self, word: &str, t: Token<'a>) -> PResult<Value> {
        if let Some(v) = self.symbols.get(word) {
            if let Some(&at) = self.declared_at.get(word) {
                self.used_symbol = Some((t_word(t), at));
            }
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
    pub(super) fn parse_function(&mut self, name: &str, t: Token<'a>) -> PResult<Option<Value>> {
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

    /// Points a wrong-kind error at the declaration of the name the expression used,
    /// when it used one.
    fn point_at_declaration(&self, e: Box<SyntaxError>, v: &Value) -> Box<SyntaxError> {
        match self.used_symbol {
            Some((name, at)) => e.with_related(
                at,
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

/// The word of an identifier token.
fn t_word(t: Token<'_>) -> &str {
    match t.kind {
        TokenKind::Ident(w) => w,
        _ => "",
    }
}
