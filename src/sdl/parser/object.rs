//! Objects (`sphere { }`), their modifiers and transforms.

use super::*;

impl<'a> Parser<'a> {
    pub(super) fn parse_sphere(&mut self) -> PResult<ObjectNode> {
        self.expect_punct('{', "after `sphere`")?;
        let center = self.parse_vector()?;
        self.eat_punct(',')?;
        let r_start = self.peek()?.span;
        let radius = self.parse_float()?;
        let r_span = r_start.to(self.last_span);
        let modifiers = self.parse_object_modifiers("sphere")?;
        if radius == 0.0 {
            self.warn(r_span, "sphere with radius 0 is invisible");
        }
        Ok(ObjectNode {
            shape: ShapeNode::Sphere { center, radius },
            modifiers,
            default_texture: None,
        })
    }

    pub(super) fn parse_object_modifiers(
        &mut self,
        block: &str,
    ) -> PResult<Vec<Spanned<ObjectModifier>>> {
        let mut mods = Vec::new();
        loop {
            let t = self.peek()?;
            let Some(word) = self.peek_ident()? else {
                self.close_or_expected(block, &expected(Role::ObjectModifier))?;
                return Ok(mods);
            };
            let m = match word {
                "texture" => {
                    self.next()?;
                    ObjectModifier::Texture(self.parse_texture()?)
                }
                "pigment" => {
                    self.next()?;
                    ObjectModifier::Pigment(self.parse_pigment()?)
                }
                "finish" => {
                    self.next()?;
                    ObjectModifier::Finish(self.parse_finish()?)
                }
                "normal" => {
                    self.next()?;
                    ObjectModifier::Normal(self.parse_normal()?)
                }
                "no_shadow" => {
                    self.next()?;
                    ObjectModifier::NoShadow
                }
                w => match self.parse_transform(w)? {
                    Some(op) => ObjectModifier::Transform(op),
                    None => {
                        return Err(self.expected(
                            t,
                            &format!("{} or `}}` in `{block}`", expected(Role::ObjectModifier)),
                        ));
                    }
                },
            };
            mods.push(Spanned::new(m, t.span.to(self.last_span)));
        }
    }

    pub(super) fn parse_transform(&mut self, word: &str) -> PResult<Option<TransformOp>> {
        Ok(match word {
            "scale" => {
                self.next()?;
                let start = self.peek()?.span;
                let mut s = self.parse_vector()?;
                for c in [&mut s.x, &mut s.y, &mut s.z] {
                    if *c == 0.0 {
                        *c = 1.0;
                        self.warn(start.to(self.last_span), "scale by 0.0 changed to 1.0");
                    }
                }
                Some(TransformOp::Scale(s))
            }
            "rotate" => {
                self.next()?;
                Some(TransformOp::Rotate(self.parse_vector()?))
            }
            "translate" => {
                self.next()?;
                Some(TransformOp::Translate(self.parse_vector()?))
            }
            "transform" => {
                self.next()?;
                let ops = if self.peek()?.kind == TokenKind::Punct('{') {
                    self.parse_transform_block()?
                } else {
                    let t = self.next()?;
                    match t.kind {
                        TokenKind::Ident(w) => match self.symbol_value(w) {
                            Some(Value::Transform(ops)) => ops,
                            _ => {
                                return Err(self
                                    .expected(t, "a declared transform or `{` after `transform`"));
                            }
                        },
                        _ => {
                            return Err(
                                self.expected(t, "a declared transform or `{` after `transform`")
                            );
                        }
                    }
                };
                Some(compose_ops(&ops))
            }
            "matrix" => {
                self.next()?;
                let at = self.peek()?.span;
                self.expect_punct('<', "after `matrix`")?;
                let mut m = [0.0; 12];
                for (i, slot) in m.iter_mut().enumerate() {
                    if i > 0 {
                        self.expect_punct(',', "between the 12 values of `matrix`")?;
                    }
                    *slot = self.parse_float()?;
                }
                self.expect_punct('>', "after the 12 values of `matrix`")?;
                // POV-Ray's rows: p' = p · M, with the translation in the fourth row.
                let matrix = crate::scene::transform::matrix_of(&m);
                if matrix.determinant().abs() < 1e-12 {
                    return Err(self.error(
                        at.to(self.last_span),
                        "this matrix cannot be inverted (its determinant is 0)",
                        "singular matrix",
                    ));
                }
                Some(TransformOp::Matrix(m))
            }
            _ => None,
        })
    }
}

/// One matrix for a list of transforms applied in order.
pub(super) fn compose_ops(ops: &[TransformOp]) -> TransformOp {
    let t = ops
        .iter()
        .fold(crate::scene::transform::Transform::IDENTITY, |acc, op| {
            acc.then(&crate::scene::transform::Transform::from_op(op))
        });
    TransformOp::Matrix(t.to_pov_values())
}
