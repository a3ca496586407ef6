//! `julia_fractal { … }`, as POV-Ray's `Parse_Julia_Fractal` reads it: the 4-D
//! constant, then the settings in any order, then the object modifiers.

use super::*;
use crate::scene::shape::julia::{Algebra, ComplexFunction, JuliaFunction};
use crate::sdl::ast::JuliaNode;

/// POV-Ray's `EPSILON`, which the slice checks compare with.
const EPSILON: f64 = 1e-10;

impl<'a> Parser<'a> {
    /// A 4-D vector (POV-Ray `Parse_Vector4D`): a float fills every component, a shorter
    /// vector is padded with zeros, a colour of five components is refused.
    fn parse_vector4(&mut self) -> PResult<[f64; 4]> {
        let start = self.peek()?.span;
        let v = self.parse_expr()?;
        if v.n > 4 {
            return Err(self.error(
                start.to(self.last_span),
                "vector expected but color expression found",
                "expected a 4-D vector",
            ));
        }
        Ok([v.v[0], v.v[1], v.v[2], v.v[3]])
    }

    /// `julia_fractal { <c> [quaternion | hypercomplex] [sqr | cube | reciprocal |
    /// pwr(a, b) | exp | ln | sin | asin | cos | acos | tan | atan | sinh | asinh | cosh |
    /// acosh | tanh | atanh] [max_iteration N] [precision P] [slice <s>, d] modifiers }`.
    /// The quaternion algebra takes only `sqr` and `cube`; the slice's normal must not
    /// be zero, nor its fourth component.
    pub(super) fn parse_julia_fractal(&mut self) -> PResult<ObjectNode> {
        self.expect_punct('{', "after `julia_fractal`")?;
        let c = self.parse_vector4()?;
        let mut node = JuliaNode {
            c,
            algebra: Algebra::Quaternion,
            function: JuliaFunction::Sqr,
            iterations: 20,
            precision: 1.0 / 20.0,
            slice: [0.0, 0.0, 0.0, 1.0],
            slice_dist: 0.0,
        };
        let mut function_span: Option<Span> = None;
        while let Some(word) = self.peek_ident()? {
            let complex = match word {
                "exp" => Some(ComplexFunction::Exp),
                "ln" => Some(ComplexFunction::Ln),
                "sin" => Some(ComplexFunction::Sin),
                "asin" => Some(ComplexFunction::Asin),
                "cos" => Some(ComplexFunction::Cos),
                "acos" => Some(ComplexFunction::Acos),
                "tan" => Some(ComplexFunction::Tan),
                "atan" => Some(ComplexFunction::Atan),
                "sinh" => Some(ComplexFunction::Sinh),
                "asinh" => Some(ComplexFunction::Asinh),
                "cosh" => Some(ComplexFunction::Cosh),
                "acosh" => Some(ComplexFunction::Acosh),
                "tanh" => Some(ComplexFunction::Tanh),
                "atanh" => Some(ComplexFunction::Atanh),
                _ => None,
            };
            if let Some(f) = complex {
                let t = self.next()?;
                node.function = JuliaFunction::Complex(f);
                function_span = Some(t.span);
                continue;
            }
            match word {
                "max_iteration" => {
                    self.next()?;
                    let n = self.parse_float()?.floor();
                    node.iterations = if n <= 0.0 || n.is_nan() {
                        1
                    } else {
                        // A claim only: an orbit this long is kept for every thread.
                        n.min(1e6) as usize
                    };
                }
                "slice" => {
                    self.next()?;
                    let start = self.peek()?.span;
                    let mut s = self.parse_vector4()?;
                    let span = start.to(self.last_span);
                    self.eat_punct(',')?;
                    node.slice_dist = self.parse_float()?;
                    let p = s[0] * s[0] + s[1] * s[1] + s[2] * s[2] + s[3] * s[3];
                    if p.abs() < EPSILON {
                        return Err(self.error(span, "slice vector is zero", "zero vector"));
                    }
                    if s[3].abs() < EPSILON {
                        return Err(self.error(
                            span,
                            "slice t component is zero",
                            "fourth component 0",
                        ));
                    }
                    let k = 1.0 / p.sqrt();
                    for v in &mut s {
                        *v *= k;
                    }
                    node.slice = s;
                }
                "precision" => {
                    self.next()?;
                    let p = self.parse_float()?;
                    node.precision = 1.0 / if p < 1.0 { 1.0 } else { p };
                }
                "sqr" | "cube" | "reciprocal" => {
                    let t = self.next()?;
                    node.function = match word {
                        "sqr" => JuliaFunction::Sqr,
                        "cube" => JuliaFunction::Cube,
                        _ => JuliaFunction::Reciprocal,
                    };
                    function_span = Some(t.span);
                }
                "pwr" => {
                    let t = self.next()?;
                    self.expect_punct('(', "after `pwr`")?;
                    let a = self.parse_float()?;
                    self.eat_punct(',')?;
                    let b = self.parse_float()?;
                    self.expect_punct(')', "to close `pwr(`")?;
                    node.function = JuliaFunction::Complex(ComplexFunction::Pwr(a, b));
                    function_span = Some(t.span.to(self.last_span));
                }
                "hypercomplex" => {
                    self.next()?;
                    node.algebra = Algebra::Hypercomplex;
                }
                "quaternion" => {
                    self.next()?;
                    node.algebra = Algebra::Quaternion;
                }
                _ => break,
            }
        }
        if node.algebra == Algebra::Quaternion
            && !matches!(node.function, JuliaFunction::Sqr | JuliaFunction::Cube)
            && let Some(span) = function_span
        {
            return Err(self.error(
                span,
                "illegal function: quaternion only supports sqr and cube",
                "not for quaternions",
            ));
        }
        self.finish_shape(
            ShapeNode::JuliaFractal(std::sync::Arc::new(node)),
            "julia_fractal",
        )
    }
}
