//! `parametric { … }`, as POV-Ray's `Parse_Parametric` reads it: three functions, the
//! parameter rectangle, then its settings in any order, then the object modifiers.

use std::sync::Arc;

use glam::DVec3;

use super::*;
use crate::sdl::ast::ParametricNode;
use crate::vm::Function;

impl<'a> Parser<'a> {
    /// `parametric { fx [,] fy [,] fz <u1, v1> [,] <u2, v2> [accuracy F] [max_gradient F]
    /// [precompute depth [,] [x] [,] [y] [,] [z]] [contained_by { box { } | sphere { } }]
    /// modifiers }`: each function is `function { expr }` (or an expression after one
    /// token);
    /// the rectangle's corners are put in order; a precompute depth must be 1 to 20 when
    /// it names a function (POV-Ray `Parse_Parametric`, `Precompute_Parametric_Values`).
    pub(super) fn parse_parametric(&mut self) -> PResult<ObjectNode> {
        self.expect_punct('{', "after `parametric`")?;
        let fx = self.parametric_function()?;
        self.eat_punct(',')?;
        let fy = self.parametric_function()?;
        self.eat_punct(',')?;
        let fz = self.parametric_function()?;
        let a = self.parse_uv()?;
        self.eat_punct(',')?;
        let b = self.parse_uv()?;
        let mut node = ParametricNode {
            functions: [fx, fy, fz],
            uv_min: a.min(b),
            uv_max: a.max(b),
            sphere: None,
            corners: (DVec3::splat(-1.0), DVec3::splat(1.0)),
            accuracy: 0.001,
            max_gradient: 1.0,
            precompute: None,
        };
        let mut precompute = (1i64, [false; 3], self.last_span);
        loop {
            match self.peek_ident()? {
                Some("accuracy") => {
                    self.next()?;
                    node.accuracy = self.parse_float()?;
                }
                Some("max_gradient") => {
                    self.next()?;
                    node.max_gradient = self.parse_float()?;
                }
                Some("precompute") => {
                    self.next()?;
                    let start = self.peek()?.span;
                    precompute.0 = self.parse_float()? as i64;
                    precompute.2 = start.to(self.last_span);
                    for (axis, word) in ["x", "y", "z"].into_iter().enumerate() {
                        self.eat_punct(',')?;
                        if self.peek_ident()? == Some(word) {
                            self.next()?;
                            precompute.1[axis] = true;
                        }
                    }
                }
                Some("contained_by") => {
                    self.next()?;
                    self.parse_contained_by(&mut node.sphere, &mut node.corners)?;
                }
                _ => break,
            }
        }
        let (depth, which, span) = precompute;
        if which.iter().any(|&w| w) {
            if !(1..=20).contains(&depth) {
                return Err(self.error(
                    span,
                    "Precompute: invalid depth",
                    "the depth must be 1 to 20",
                ));
            }
            node.precompute = Some((depth as u32, which));
        }
        self.finish_shape(ShapeNode::Parametric(Arc::new(node)), "parametric")
    }

    /// One of the three functions: `function { expr }`, or else an expression that starts
    /// after the token read in place of `function`.
    fn parametric_function(&mut self) -> PResult<Arc<Function>> {
        let t = *self.peek()?;
        if t.kind == TokenKind::Ident("function") {
            self.next()?;
            return self.parse_evaluable_function(t);
        }
        // POV-Ray reads the bare form's first token as its `EXPECT` loop's and does not give
        // it back: the expression starts after it.
        self.next()?;
        self.parse_function_content(t.span)
    }
}
