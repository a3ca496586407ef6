//! User functions (`function { … }`), compiled once to a small stack machine and
//! evaluated without allocating, as POV-Ray's own function virtual machine does
//! (`source/backend/vm`). They are called from expressions of the scene language and,
//! later, by isosurfaces and function patterns.

pub mod internal;

use std::sync::Arc;

use glam::DVec3;

use crate::scene::texture::{PatternPigment, Pigment};
use crate::scene::transform::Transform;

/// One instruction. Operands are taken from the top of the stack, the result pushed.
#[derive(Debug, Clone)]
pub enum Op {
    /// Pushes a number.
    Const(f64),
    /// Pushes argument `i`.
    Param(u8),
    /// Binary arithmetic and comparisons (1 or 0), POV-Ray's rules.
    Binary(BinaryOp),
    /// `-a`
    Neg,
    /// `!a`
    Not,
    /// A built-in of one argument.
    Call1(fn(f64) -> f64),
    /// A built-in of two arguments.
    Call2(fn(f64, f64) -> f64),
    /// `min`/`max` of the top `n` values.
    MinMax {
        /// `max` when true.
        max: bool,
        /// How many.
        n: u8,
    },
    /// `select(c, a, b)` (`n` = 3) or `select(c, a, b, d)` (`n` = 4); also `c ? a : b`
    /// (compiled as a 3-way select with `c` tested against 0).
    Select(u8),
    /// `c ? a : b`: `a` when `c` is not 0.
    Choose,
    /// Calls function `calls[i]` with the top `n` values.
    Call {
        /// Index into [`Function::calls`].
        index: u16,
        /// Number of arguments.
        n: u8,
    },
    /// Calls the pigment or transform function `calls[i]` with the top `n` values and keeps
    /// one member of its value: 0 to 4 red, green, blue, filter, transmit (x, y, z, t); 5
    /// its grey
    /// (`.gray`, POV-Ray's `0.297·r + 0.589·g + 0.114·b`).
    CallMember {
        /// Index into [`Function::calls`].
        index: u16,
        /// Number of arguments.
        n: u8,
        /// Which member.
        member: u8,
    },
}

/// The binary operators of functions.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum BinaryOp {
    /// `+`
    Add,
    /// `-`
    Sub,
    /// `*`
    Mul,
    /// `/`
    Div,
    /// `<`
    Lt,
    /// `<=`
    Le,
    /// `=`
    Eq,
    /// `!=`
    Ne,
    /// `>=`
    Ge,
    /// `>`
    Gt,
    /// `&`
    And,
    /// `|`
    Or,
}

/// What a function computes.
#[derive(Debug, Clone)]
pub enum Body {
    /// Its compiled expression.
    Code(Vec<Op>),
    /// One of POV-Ray's built-in functions (`internal(N)`, as `functions.inc` declares them).
    Internal(u16),
    /// `function { pattern { … } }`: the value of the pattern (its transforms, warps,
    /// frequency, phase and wave form applied; POV-Ray's `f_pattern`).
    Pattern(Box<PatternPigment>),
    /// `function { pigment { … } }`: a colour-valued function (POV-Ray's `f_pigment`), read
    /// through a member (`.red`, `.gray`, …) inside functions, or as a colour in the scene
    /// language.
    Pigment(Box<Pigment>),
    /// `function { transform { … } }`: the point moved by the transform (POV-Ray's
    /// `f_transform`), a vector read through `.x`, `.y`, `.z`.
    Transform(Box<Transform>),
    /// `function { spline { … } }`: the spline's value at the one argument, a vector of the
    /// spline's 2 to 5 components (POV-Ray's `f_spline`), read through `.x`, `.y`, ….
    Spline(Arc<crate::scene::spline::Spline>),
    /// A kind povrs does not evaluate yet (a pattern function of a pattern povrs lacks):
    /// calling it is an error that says so.
    Unsupported(String),
}

/// A compiled function.
#[derive(Debug, Clone)]
pub struct Function {
    /// Parameter names (`x, y, z` unless written).
    pub params: Vec<String>,
    /// What it computes.
    pub body: Body,
    /// The functions its code calls.
    pub calls: Vec<Arc<Function>>,
    /// Deepest stack its code needs.
    pub max_stack: usize,
}

/// Deepest evaluation stack a function may need (its expression is nested at most this
/// deep).
pub const MAX_STACK: usize = 256;

/// Stack size of the functions nested at most this deep.
const SMALL_STACK: usize = 16;

/// Deepest chain of function calls (a function that calls itself through another never
/// returns otherwise).
pub const MAX_CALL_DEPTH: usize = 64;

/// Two functions are equal when they are the same compiled function.
impl PartialEq for Function {
    fn eq(&self, other: &Self) -> bool {
        std::ptr::eq(self, other)
    }
}

impl Function {
    /// Number of arguments a call passes.
    pub fn arity(&self) -> usize {
        match self.body {
            Body::Internal(n) => internal::arity(n).unwrap_or(self.params.len()),
            _ => self.params.len(),
        }
    }

    /// Evaluates the function for `args` (as many as [`Function::arity`]).
    pub fn eval(&self, args: &[f64]) -> Result<f64, String> {
        self.eval_at(args, 0)
    }

    /// True for a function whose value is a colour or a vector (a pigment or transform
    /// function).
    pub fn is_vector(&self) -> bool {
        matches!(
            self.body,
            Body::Pigment(_) | Body::Transform(_) | Body::Spline(_)
        )
    }

    /// The value of a pigment or transform function at `args` (x, y, z) and how many of
    /// its components count: red, green, blue, filter, transmit as POV-Ray's `f_pigment`
    /// returns them, or the transformed point (`f_transform`); `None` for other functions.
    pub fn eval_vector(&self, args: &[f64]) -> Option<([f64; 5], usize)> {
        let a = |i: usize| args.get(i).copied().unwrap_or(0.0);
        let p = DVec3::new(a(0), a(1), a(2));
        match &self.body {
            Body::Pigment(pig) => {
                let c = pig.colour_at(p);
                Some((
                    [
                        c.rgb.x as f64,
                        c.rgb.y as f64,
                        c.rgb.z as f64,
                        c.filter as f64,
                        c.transmit as f64,
                    ],
                    5,
                ))
            }
            Body::Transform(t) => {
                let q = t.point(p);
                Some(([q.x, q.y, q.z, 0.0, 0.0], 3))
            }
            Body::Spline(sp) => Some((sp.eval(a(0)), sp.terms)),
            _ => None,
        }
    }

    fn eval_at(&self, args: &[f64], depth: usize) -> Result<f64, String> {
        if depth > MAX_CALL_DEPTH {
            return Err(format!(
                "functions call each other more than {MAX_CALL_DEPTH} deep"
            ));
        }
        let code = match &self.body {
            Body::Code(c) => c,
            Body::Internal(n) => return internal::eval(*n, args),
            Body::Pattern(p) => {
                let a = |i: usize| args.get(i).copied().unwrap_or(0.0);
                return Ok(p.pattern_value(DVec3::new(a(0), a(1), a(2))));
            }
            Body::Pigment(_) | Body::Transform(_) | Body::Spline(_) => {
                return Err(
                    "a pigment, transform or spline function gives a colour or vector: read one of its members, such as .red or .x"
                        .into(),
                );
            }
            Body::Unsupported(what) => {
                return Err(format!(
                    "{what} is a POV-Ray feature that povrs does not support yet"
                ));
            }
        };
        // A small stack for the usual shallow expression: zeroing the full one on every
        // call costs more than evaluating it.
        if self.max_stack <= SMALL_STACK {
            self.run::<SMALL_STACK>(code, args, depth)
        } else {
            self.run::<MAX_STACK>(code, args, depth)
        }
    }

    /// Runs `code` on a stack of `N` entries (at least `max_stack`).
    fn run<const N: usize>(&self, code: &[Op], args: &[f64], depth: usize) -> Result<f64, String> {
        let mut stack = [0.0f64; N];
        let mut sp = 0usize;
        for op in code {
            match op {
                Op::Const(c) => {
                    stack[sp] = *c;
                    sp += 1;
                }
                Op::Param(i) => {
                    stack[sp] = args.get(*i as usize).copied().unwrap_or(0.0);
                    sp += 1;
                }
                Op::Binary(b) => {
                    sp -= 1;
                    let (a, c) = (stack[sp - 1], stack[sp]);
                    stack[sp - 1] = binary(*b, a, c);
                }
                Op::Neg => stack[sp - 1] = -stack[sp - 1],
                Op::Not => stack[sp - 1] = truth(stack[sp - 1] == 0.0),
                Op::Call1(f) => stack[sp - 1] = f(stack[sp - 1]),
                Op::Call2(f) => {
                    sp -= 1;
                    stack[sp - 1] = f(stack[sp - 1], stack[sp]);
                }
                Op::MinMax { max, n } => {
                    let n = *n as usize;
                    let vals = &stack[sp - n..sp];
                    let r = if *max {
                        vals.iter().copied().fold(f64::NEG_INFINITY, f64::max)
                    } else {
                        vals.iter().copied().fold(f64::INFINITY, f64::min)
                    };
                    sp -= n - 1;
                    stack[sp - 1] = r;
                }
                Op::Select(n) => {
                    let n = *n as usize;
                    let base = sp - n;
                    let c = stack[base];
                    let r = if c < 0.0 {
                        stack[base + 1]
                    } else if n == 3 || c == 0.0 {
                        stack[base + 2]
                    } else {
                        stack[base + 3]
                    };
                    sp = base + 1;
                    stack[base] = r;
                }
                Op::Choose => {
                    sp -= 2;
                    let c = stack[sp - 1];
                    stack[sp - 1] = if c != 0.0 { stack[sp] } else { stack[sp + 1] };
                }
                Op::Call { index, n } => {
                    let n = *n as usize;
                    let f = &self.calls[*index as usize];
                    let r = f.eval_at(&stack[sp - n..sp], depth + 1)?;
                    sp -= n;
                    stack[sp] = r;
                    sp += 1;
                }
                Op::CallMember { index, n, member } => {
                    let n = *n as usize;
                    let f = &self.calls[*index as usize];
                    let (c, _) = f
                        .eval_vector(&stack[sp - n..sp])
                        .ok_or("only a pigment or transform function has members")?;
                    let r = match member {
                        // As POV-Ray compiles `.gray` (fncode.cpp `compile_member`).
                        5 => c[0] * 0.297 + c[1] * 0.589 + c[2] * 0.114,
                        m => c[*m as usize],
                    };
                    sp -= n;
                    stack[sp] = r;
                    sp += 1;
                }
            }
        }
        Ok(if sp > 0 { stack[sp - 1] } else { 0.0 })
    }
}

/// 1.0 or 0.0.
fn truth(b: bool) -> f64 {
    if b { 1.0 } else { 0.0 }
}

/// A binary operator of functions. Comparisons are exact here, as in POV-Ray's
/// function machine (unlike the scene language's tolerant `=`).
pub fn binary(op: BinaryOp, a: f64, b: f64) -> f64 {
    match op {
        BinaryOp::Add => a + b,
        BinaryOp::Sub => a - b,
        BinaryOp::Mul => a * b,
        BinaryOp::Div => a / b,
        BinaryOp::Lt => truth(a < b),
        BinaryOp::Le => truth(a <= b),
        BinaryOp::Eq => truth(a == b),
        BinaryOp::Ne => truth(a != b),
        BinaryOp::Ge => truth(a >= b),
        BinaryOp::Gt => truth(a > b),
        BinaryOp::And => truth(a != 0.0 && b != 0.0),
        BinaryOp::Or => truth(a != 0.0 || b != 0.0),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn code(ops: Vec<Op>, params: &[&str]) -> Function {
        Function {
            params: params.iter().map(|s| s.to_string()).collect(),
            body: Body::Code(ops),
            calls: Vec::new(),
            max_stack: 8,
        }
    }

    #[test]
    fn evaluates_postfix_code() {
        // x * 2 + y
        let f = code(
            vec![
                Op::Param(0),
                Op::Const(2.0),
                Op::Binary(BinaryOp::Mul),
                Op::Param(1),
                Op::Binary(BinaryOp::Add),
            ],
            &["x", "y", "z"],
        );
        assert_eq!(f.eval(&[3.0, 1.0, 0.0]).unwrap(), 7.0);
    }

    #[test]
    fn select_and_choose() {
        let f = code(
            vec![
                Op::Param(0),
                Op::Const(1.0),
                Op::Const(2.0),
                Op::Const(3.0),
                Op::Select(4),
            ],
            &["x"],
        );
        assert_eq!(f.eval(&[-1.0]).unwrap(), 1.0);
        assert_eq!(f.eval(&[0.0]).unwrap(), 2.0);
        assert_eq!(f.eval(&[5.0]).unwrap(), 3.0);
        let g = code(
            vec![Op::Param(0), Op::Const(1.0), Op::Const(2.0), Op::Choose],
            &["x"],
        );
        assert_eq!(g.eval(&[0.0]).unwrap(), 2.0);
        assert_eq!(g.eval(&[0.5]).unwrap(), 1.0);
    }

    #[test]
    fn calls_other_functions_and_stops_runaway_recursion() {
        let inner = Arc::new(code(vec![Op::Param(0), Op::Neg], &["x"]));
        let mut outer = code(vec![Op::Param(0), Op::Call { index: 0, n: 1 }], &["x"]);
        outer.calls.push(inner);
        assert_eq!(outer.eval(&[4.0]).unwrap(), -4.0);
        let unsupported = Function {
            params: vec![],
            body: Body::Unsupported("a pattern function".into()),
            calls: vec![],
            max_stack: 0,
        };
        assert!(
            unsupported
                .eval(&[])
                .unwrap_err()
                .contains("does not support yet")
        );
    }
}
