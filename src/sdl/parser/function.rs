//! `function [(params)] { … }`: POV-Ray's user functions, compiled to the stack machine of
//! [`crate::vm`] when declared (POV-Ray's `fnsyntax.cpp`). Inside a function `x`, `y`,
//! `z` are its parameters (unless others are named), and the float identifiers in scope
//! are read as constants.

use std::sync::Arc;

use super::*;
use crate::vm::{BinaryOp, Body, Function, MAX_STACK, Op, internal};

/// Compiles one function body.
struct Compiler {
    params: Vec<String>,
    code: Vec<Op>,
    calls: Vec<Arc<Function>>,
    depth: usize,
    max_depth: usize,
}

impl Compiler {
    fn emit(&mut self, op: Op, pushes: isize) {
        self.code.push(op);
        self.depth = (self.depth as isize + pushes).max(0) as usize;
        self.max_depth = self.max_depth.max(self.depth);
    }
}

/// POV-Ray's patterns that povrs does not evaluate yet: a pattern or pigment function made
/// of one of them can be declared but not called.
const UNSUPPORTED_PATTERNS: &[&str] = &["density_file", "facets", "image_pattern"];

/// One-argument functions of the function language.
fn unary_builtin(name: &str) -> Option<fn(f64) -> f64> {
    Some(match name {
        "abs" => f64::abs,
        "acos" => f64::acos,
        "acosh" => f64::acosh,
        "asin" => f64::asin,
        "asinh" => f64::asinh,
        "atan" => f64::atan,
        "atanh" => f64::atanh,
        "ceil" => f64::ceil,
        "cos" => f64::cos,
        "cosh" => f64::cosh,
        "degrees" => |a| a * 180.0 / std::f64::consts::PI,
        "exp" => f64::exp,
        "floor" => f64::floor,
        "int" => |a| (a as i32) as f64,
        "ln" => f64::ln,
        "log" => f64::log10,
        "radians" => |a| a * std::f64::consts::PI / 180.0,
        "sin" => f64::sin,
        "sinh" => f64::sinh,
        "sqr" => |a| a * a,
        "sqrt" => f64::sqrt,
        "tan" => f64::tan,
        "tanh" => f64::tanh,
        _ => return None,
    })
}

/// Two-argument functions of the function language.
fn binary_builtin(name: &str) -> Option<fn(f64, f64) -> f64> {
    Some(match name {
        "atan2" => f64::atan2,
        "mod" => |a, b| a % b,
        "pow" => f64::powf,
        "div" => |a, b| ((a / b) as i32) as f64,
        _ => return None,
    })
}

impl<'a> Parser<'a> {
    /// `function …` after the keyword `t` where a shape evaluates it: a function povrs
    /// does not evaluate yet (a spline function, a pattern function of a missing
    /// pattern) is a located error here rather than when the shape is rendered.
    pub(super) fn parse_evaluable_function(&mut self, t: Token<'a>) -> PResult<Arc<Function>> {
        let Value::Function(f) = self.parse_function_value(t)? else {
            unreachable!("a function block gives a function")
        };
        if let Body::Unsupported(what) = &f.body {
            return Err(self.error(
                t.span.to(self.last_span),
                format!("{what} is a POV-Ray feature that povrs does not support yet"),
                "not supported yet",
            ));
        }
        Ok(f)
    }

    /// `function …` after the keyword `t`.
    pub(super) fn parse_function_value(&mut self, t: Token<'a>) -> PResult<Value> {
        let mut params: Vec<String> = Vec::new();
        let explicit_params = self.eat_punct('(')?;
        if explicit_params {
            loop {
                let p = self.raw()?;
                match p.kind {
                    TokenKind::Punct(')') => break,
                    TokenKind::Punct(',') if !params.is_empty() => {}
                    // x, y, z, u and v may name parameters; other keywords may not.
                    TokenKind::Ident(w)
                        if !is_reserved(w) || matches!(w, "x" | "y" | "z" | "u" | "v") =>
                    {
                        params.push(w.to_string())
                    }
                    _ => return Err(self.expected(p, "a parameter name, `,` or `)`")),
                }
            }
        } else {
            params = vec!["x".into(), "y".into(), "z".into()];
        }
        self.expect_punct('{', "to start the function's body")?;
        let first = *self.peek()?;
        if let TokenKind::Ident(kind @ ("pigment" | "pattern")) = first.kind {
            // POV-Ray's Parse_DeclareFunction: these take x, y, z only.
            if explicit_params {
                return Err(self.error(
                    first.span,
                    format!(
                        "a {kind} function takes no parameter list (its parameters are x, y, z)"
                    ),
                    "parameters not allowed",
                ));
            }
            self.next()?;
            let start = self.peek()?.span;
            self.expect_punct('{', &format!("after `{kind}`"))?;
            // `Parse_PatternFunction` has no tiling or pavement (a pigment function has).
            if let TokenKind::Ident(w @ ("tiling" | "pavement")) = self.peek()?.kind
                && kind == "pattern"
            {
                let t = *self.peek()?;
                return Err(self.error(
                    t.span,
                    format!(
                        "No matching }} in 'pattern', {w} found: a pattern function cannot use {w}"
                    ),
                    "not in a pattern function",
                ));
            }
            if let TokenKind::Ident(w) = self.peek()?.kind
                && UNSUPPORTED_PATTERNS.contains(&w)
            {
                // A pattern povrs does not have yet: declaring the function is fine (as
                // functions.inc does for all of them), calling it says so.
                self.skip_block()?;
                self.expect_punct('}', &format!("to close `{kind} {{`"))?;
                self.expect_punct('}', "to close the function")?;
                return Ok(Value::Function(Arc::new(Function {
                    params,
                    body: Body::Unsupported(format!("a `{kind}` function of the `{w}` pattern")),
                    calls: Vec::new(),
                    max_stack: 0,
                })));
            }
            let node = self.parse_pigment_body()?;
            let span = start.to(self.last_span);
            let body = if kind == "pattern" {
                Body::Pattern(Box::new(crate::scene::build::function_pattern(
                    &node,
                    span,
                    self.sources,
                    self.pattern_settings,
                )?))
            } else {
                Body::Pigment(Box::new(crate::scene::build::function_pigment(
                    &node,
                    self.sources,
                    self.pattern_settings,
                )?))
            };
            self.expect_punct('}', "to close the function")?;
            return Ok(Value::Function(Arc::new(Function {
                params,
                body,
                calls: Vec::new(),
                max_stack: 0,
            })));
        }
        if first.kind == TokenKind::Ident("transform") {
            if explicit_params {
                return Err(self.error(
                    first.span,
                    "a transform function takes no parameter list (its parameters are x, y, z)",
                    "parameters not allowed",
                ));
            }
            self.next()?;
            let ops = self.parse_transform_block()?;
            self.expect_punct('}', "to close the function")?;
            let t = crate::scene::transform::Transform::from_op(&super::object::compose_ops(&ops));
            return Ok(Value::Function(Arc::new(Function {
                params,
                body: Body::Transform(Box::new(t)),
                calls: Vec::new(),
                max_stack: 0,
            })));
        }
        if first.kind == TokenKind::Ident("spline") {
            // POV-Ray's Parse_DeclareFunction: a spline function has one parameter, the
            // spline's parameter, and its value is the spline's 2- to 5-component vector
            // (`f_spline`); POV-Ray counts it among its experimental features.
            if explicit_params {
                return Err(self.error(
                    first.span,
                    "a spline function takes no parameter list (its one parameter is the spline's)",
                    "parameters not allowed",
                ));
            }
            self.next()?;
            let sp = self.parse_spline()?;
            self.expect_punct('}', "to close the function")?;
            if !self.warned_spline_function {
                self.warned_spline_function = true;
                self.warn(
                    first.span,
                    "this scene uses an experimental feature of POV-Ray 3.7: spline functions (their design may change in later versions)",
                );
            }
            return Ok(Value::Function(Arc::new(Function {
                params: vec!["t".into()],
                body: Body::Spline(Arc::new(sp)),
                calls: Vec::new(),
                max_stack: 0,
            })));
        }
        if first.kind == TokenKind::Ident("internal") {
            self.next()?;
            self.expect_punct('(', "after `internal`")?;
            let at = self.peek()?.span;
            let n = self.parse_float()?;
            self.expect_punct(')', "to close `internal(`")?;
            self.expect_punct('}', "to close the function")?;
            if n < 0.0 || internal::name(n as u16).is_none() {
                return Err(self.error(
                    at.to(self.last_span),
                    format!("there is no internal function {n}"),
                    "unknown internal function",
                ));
            }
            let n = n as u16;
            let arity = internal::arity(n).unwrap_or(3);
            return Ok(Value::Function(Arc::new(Function {
                params: (0..arity).map(|i| format!("p{i}")).collect(),
                body: Body::Internal(n),
                calls: Vec::new(),
                max_stack: 0,
            })));
        }
        let mut c = Compiler {
            params,
            code: Vec::new(),
            calls: Vec::new(),
            depth: 0,
            max_depth: 0,
        };
        self.fn_expr(&mut c)?;
        self.expect_punct('}', "to close the function")?;
        if c.max_depth > MAX_STACK {
            return Err(self.error(
                t.span.to(self.last_span),
                format!("this function is nested more than {MAX_STACK} deep"),
                "too deep",
            ));
        }
        Ok(Value::Function(Arc::new(Function {
            params: c.params,
            body: Body::Code(c.code),
            calls: c.calls,
            max_stack: c.max_depth,
        })))
    }

    /// A function body written without `function { }` around it, of parameters `x, y, z`
    /// (POV-Ray `Parse_FunctionContent`); `start` is where it began, for messages.
    pub(super) fn parse_function_content(&mut self, start: Span) -> PResult<Arc<Function>> {
        let mut c = Compiler {
            params: vec!["x".into(), "y".into(), "z".into()],
            code: Vec::new(),
            calls: Vec::new(),
            depth: 0,
            max_depth: 0,
        };
        self.fn_expr(&mut c)?;
        if c.max_depth > MAX_STACK {
            return Err(self.error(
                start.to(self.last_span),
                format!("this function is nested more than {MAX_STACK} deep"),
                "too deep",
            ));
        }
        Ok(Arc::new(Function {
            params: c.params,
            body: Body::Code(c.code),
            calls: c.calls,
            max_stack: c.max_depth,
        }))
    }

    /// Reads tokens up to the `}` that closes the block whose `{` was read (the `}`
    /// itself is left).
    fn skip_block(&mut self) -> PResult<()> {
        let mut depth = 0usize;
        loop {
            let t = *self.peek()?;
            match t.kind {
                TokenKind::Punct('{') => depth += 1,
                TokenKind::Punct('}') if depth == 0 => return Ok(()),
                TokenKind::Punct('}') => depth -= 1,
                TokenKind::Eof => {
                    return Err(self.error(
                        t.span,
                        "unexpected end of file inside `function`: missing `}`",
                        "missing `}`",
                    ));
                }
                _ => {}
            }
            self.next()?;
        }
    }

    /// `a ? b : c` over the other levels.
    fn fn_expr(&mut self, c: &mut Compiler) -> PResult<()> {
        self.fn_level(c, 0)?;
        if self.eat_punct('?')? {
            self.fn_expr(c)?;
            self.expect_punct(':', "in `? :`")?;
            self.fn_expr(c)?;
            c.emit(Op::Choose, -2);
        }
        Ok(())
    }

    /// The binary operator levels, loosest first: `& |`, comparisons, `+ -`, `* /`; each
    /// left-associative over the next, the last over the unary level.
    fn fn_level(&mut self, c: &mut Compiler, level: usize) -> PResult<()> {
        const LEVELS: [fn(TokenKind<'_>) -> Option<BinaryOp>; 4] = [
            |k| match k {
                TokenKind::Punct('&') => Some(BinaryOp::And),
                TokenKind::Punct('|') => Some(BinaryOp::Or),
                _ => None,
            },
            |k| match k {
                TokenKind::Punct('<') => Some(BinaryOp::Lt),
                TokenKind::Punct('>') => Some(BinaryOp::Gt),
                TokenKind::Punct('=') => Some(BinaryOp::Eq),
                TokenKind::Op("<=") => Some(BinaryOp::Le),
                TokenKind::Op(">=") => Some(BinaryOp::Ge),
                TokenKind::Op("!=") => Some(BinaryOp::Ne),
                _ => None,
            },
            |k| match k {
                TokenKind::Punct('+') => Some(BinaryOp::Add),
                TokenKind::Punct('-') => Some(BinaryOp::Sub),
                _ => None,
            },
            |k| match k {
                TokenKind::Punct('*') => Some(BinaryOp::Mul),
                TokenKind::Punct('/') => Some(BinaryOp::Div),
                _ => None,
            },
        ];
        let Some(op_of) = LEVELS.get(level) else {
            return self.fn_unary(c);
        };
        self.fn_level(c, level + 1)?;
        while let Some(op) = op_of(self.peek()?.kind) {
            self.next()?;
            self.fn_level(c, level + 1)?;
            c.emit(Op::Binary(op), -1);
        }
        Ok(())
    }

    fn fn_unary(&mut self, c: &mut Compiler) -> PResult<()> {
        let start = *self.peek()?;
        if self.depth >= MAX_NESTING {
            return Err(self.error(
                start.span,
                format!("expressions are nested more than {MAX_NESTING} deep"),
                "too deeply nested",
            ));
        }
        self.depth += 1;
        let r = match start.kind {
            TokenKind::Punct('-') => {
                self.next()?;
                self.fn_unary(c).map(|_| c.emit(Op::Neg, 0))
            }
            TokenKind::Punct('+') => {
                self.next()?;
                self.fn_unary(c)
            }
            TokenKind::Punct('!') => {
                self.next()?;
                self.fn_unary(c).map(|_| c.emit(Op::Not, 0))
            }
            _ => self.fn_atom(c),
        };
        self.depth -= 1;
        r
    }

    fn fn_atom(&mut self, c: &mut Compiler) -> PResult<()> {
        let t = self.next()?;
        match t.kind {
            TokenKind::Number(v) => c.emit(Op::Const(v), 1),
            TokenKind::Punct('(') => {
                self.fn_expr(c)?;
                self.expect_punct(')', "to close the parenthesis")?;
            }
            TokenKind::Ident(w) => self.fn_identifier(c, w, t)?,
            _ => return Err(self.expected(t, "a number, parameter or function in the function")),
        }
        Ok(())
    }

    fn fn_identifier(&mut self, c: &mut Compiler, w: &'a str, t: Token<'a>) -> PResult<()> {
        // `x` and `u` both name the parameter called `x` or `u` (the last one), `y` and `v`
        // the one called `y` or `v`, and `z` the one called `z`; without such a parameter
        // they are 0 (POV-Ray's `FNCode::compile_variable` and `compile_parameters`, which
        // keep the three in registers).
        let group: Option<&[&str]> = match w {
            "x" | "u" => Some(&["x", "u"]),
            "y" | "v" => Some(&["y", "v"]),
            "z" => Some(&["z"]),
            _ => None,
        };
        if let Some(names) = group {
            match c.params.iter().rposition(|p| names.contains(&p.as_str())) {
                Some(i) => c.emit(Op::Param(i as u8), 1),
                None => c.emit(Op::Const(0.0), 1),
            }
            return Ok(());
        }
        if let Some(i) = c.params.iter().position(|p| p == w) {
            c.emit(Op::Param(i as u8), 1);
            return Ok(());
        }
        if let Some(v) = self.symbol_value(w) {
            return match v {
                Value::Function(f) => self.fn_call(c, f, w, t),
                Value::Num(_) | Value::Array(_) => {
                    // A float of the scene (or an element, or a component): a constant.
                    self.unget(t);
                    let n = self.parse_postfix()?;
                    if n.n != 1 {
                        return Err(self.error(
                            t.span.to(self.last_span),
                            format!(
                                "`{w}` is {}, not a float: functions compute floats",
                                n.kind_name()
                            ),
                            "not a float",
                        ));
                    }
                    c.emit(Op::Const(n.v[0]), 1);
                    Ok(())
                }
                other => Err(self.error(
                    t.span,
                    format!(
                        "`{w}` is {}, which a function cannot use",
                        other.kind_name()
                    ),
                    "wrong kind",
                )),
            };
        }
        match w {
            "pi" => c.emit(Op::Const(std::f64::consts::PI), 1),
            "true" | "yes" | "on" => c.emit(Op::Const(1.0), 1),
            "false" | "no" | "off" => c.emit(Op::Const(0.0), 1),
            "clock" => c.emit(Op::Const(self.ctx.frame.clock), 1),
            "min" | "max" | "select" => {
                self.expect_punct_with('(', || format!("after `{w}`"))?;
                let mut n = 0u8;
                loop {
                    self.fn_expr(c)?;
                    n = n.saturating_add(1);
                    if !self.eat_punct(',')? {
                        break;
                    }
                }
                self.expect_punct_with(')', || format!("to close `{w}(`"))?;
                let span = t.span.to(self.last_span);
                if w == "select" {
                    if !(3..=4).contains(&n) {
                        return Err(self.error(
                            span,
                            format!("`select` takes 3 or 4 arguments, {n} given"),
                            "wrong number of arguments",
                        ));
                    }
                    c.emit(Op::Select(n), 1 - n as isize);
                } else {
                    if n < 2 {
                        return Err(self.error(
                            span,
                            format!("`{w}` takes at least 2 arguments, {n} given"),
                            "wrong number of arguments",
                        ));
                    }
                    c.emit(Op::MinMax { max: w == "max", n }, 1 - n as isize);
                }
            }
            _ => {
                if let Some(f) = unary_builtin(w) {
                    self.expect_punct_with('(', || format!("after `{w}`"))?;
                    self.fn_expr(c)?;
                    self.expect_punct_with(')', || format!("to close `{w}(`"))?;
                    c.emit(Op::Call1(f), 0);
                } else if let Some(f) = binary_builtin(w) {
                    self.expect_punct_with('(', || format!("after `{w}`"))?;
                    self.fn_expr(c)?;
                    self.expect_punct_with(',', || format!("between the arguments of `{w}`"))?;
                    self.fn_expr(c)?;
                    self.expect_punct_with(')', || format!("to close `{w}(`"))?;
                    c.emit(Op::Call2(f), -1);
                } else if is_unsupported_keyword(w) {
                    return Err(self.error(
                        t.span,
                        format!("`{w}` is a POV-Ray keyword that povrs does not support yet (in a function)"),
                        "not supported yet",
                    ));
                } else {
                    return Err(self.error(
                        t.span,
                        format!(
                            "undeclared identifier `{w}` in a function (its parameters are {})",
                            c.params.join(", ")
                        ),
                        "not declared",
                    ));
                }
            }
        }
        Ok(())
    }

    /// A call of function `f` inside a function body.
    fn fn_call(
        &mut self,
        c: &mut Compiler,
        f: Arc<Function>,
        w: &str,
        t: Token<'a>,
    ) -> PResult<()> {
        self.expect_punct_with('(', || format!("to call `{w}`"))?;
        let mut n = 0usize;
        if !self.peek()?.kind.is_punct(')') {
            loop {
                self.fn_expr(c)?;
                n += 1;
                if !self.eat_punct(',')? {
                    break;
                }
            }
        }
        self.expect_punct_with(')', || format!("to close `{w}(`"))?;
        if n != f.arity() {
            return Err(self.error(
                t.span.to(self.last_span),
                format!("function `{w}` takes {} argument(s), {n} given", f.arity()),
                "wrong number of arguments",
            ));
        }
        let index = c.calls.len() as u16;
        if f.is_vector() {
            // A colour or vector function is read through a member (fnsyntax.cpp: a vector
            // function call must be followed by `.`; fncode.cpp `compile_member`).
            let dot = self.next()?;
            if dot.kind != TokenKind::Punct('.') {
                return Err(self.expected(
                    dot,
                    &format!("`.` and a member after `{w}(…)`: it is a pigment or transform function, whose value is a colour or vector"),
                ));
            }
            let m = self.next()?;
            let member = match m.kind {
                TokenKind::Ident("x" | "u" | "red") => 0,
                TokenKind::Ident("y" | "v" | "green") => 1,
                TokenKind::Ident("z" | "blue") => 2,
                TokenKind::Ident("t" | "filter") => 3,
                TokenKind::Ident("transmit") => 4,
                TokenKind::Ident("gray" | "grey") => 5,
                _ => {
                    return Err(self.expected(
                        m,
                        "a member (x, y, z, t, u, v, red, green, blue, filter, transmit, gray)",
                    ));
                }
            };
            c.calls.push(f);
            c.emit(
                Op::CallMember {
                    index,
                    n: n as u8,
                    member,
                },
                1 - n as isize,
            );
            return Ok(());
        }
        c.calls.push(f);
        c.emit(Op::Call { index, n: n as u8 }, 1 - n as isize);
        Ok(())
    }

    /// A call of a declared function from a scene expression: `F(1, 2, 3)`.
    pub(super) fn call_function(
        &mut self,
        f: Arc<Function>,
        w: &str,
        t: Token<'a>,
    ) -> PResult<Numeric> {
        self.expect_punct_with('(', || format!("to call `{w}`"))?;
        let mut args: Vec<f64> = Vec::new();
        if !self.peek()?.kind.is_punct(')') {
            loop {
                args.push(self.parse_float()?);
                if !self.eat_punct(',')? {
                    break;
                }
            }
        }
        self.expect_punct_with(')', || format!("to close `{w}(`"))?;
        let span = t.span.to(self.last_span);
        if args.len() != f.arity() {
            return Err(self.error(
                span,
                format!(
                    "function `{w}` takes {} argument(s), {} given",
                    f.arity(),
                    args.len()
                ),
                "wrong number of arguments",
            ));
        }
        if let Some((v, n)) = f.eval_vector(&args) {
            // A pigment function gives a colour, a transform function a vector (POV-Ray's
            // vector functions, express.cpp `Parse_Vector_Function_Call`).
            return Ok(Numeric {
                n,
                v,
                colour: matches!(f.body, Body::Pigment(_)),
            });
        }
        f.eval(&args)
            .map(Numeric::float)
            .map_err(|e| self.error(span, format!("`{w}`: {e}"), "cannot be evaluated"))
    }
}
