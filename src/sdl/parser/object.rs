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
            linked_default: None,
        })
    }

    /// A float if one follows, else `default` (POV-Ray `Allow_Float`).
    pub(super) fn allow_float(&mut self, default: f64) -> PResult<f64> {
        if self.float_follows()? {
            self.parse_float()
        } else {
            Ok(default)
        }
    }

    /// Whether the next token starts a float expression (POV-Ray's `CASE_FLOAT`).
    pub(super) fn float_follows(&mut self) -> PResult<bool> {
        Ok(match self.peek()?.kind {
            TokenKind::Number(_) | TokenKind::Punct('(' | '-' | '+' | '!') => true,
            TokenKind::Ident("true" | "false" | "on" | "off" | "yes" | "no") => true,
            TokenKind::Ident(w) => self.is_float_symbol(w),
            _ => false,
        })
    }

    /// A flag with an optional value: on unless a value of 0 or less follows.
    fn allow_flag(&mut self) -> PResult<bool> {
        Ok(self.allow_float(1.0)? > 0.0)
    }

    /// `{ objects… }` of `clipped_by`/`bounded_by`, or `{ other }` naming the other
    /// list (returned as an empty list and `true`).
    fn parse_bound_clip(&mut self, block: &str, other: &str) -> PResult<(Vec<ObjectNode>, bool)> {
        self.expect_punct_with('{', || format!("after `{block}`"))?;
        if self.peek_ident()? == Some(other) {
            self.next()?;
            self.expect_punct_with('}', || format!("after `{other}` in `{block}`"))?;
            return Ok((Vec::new(), true));
        }
        let list = self.parse_object_list(block)?;
        if list.is_empty() {
            return Err(self.error(
                self.last_span,
                format!("`{block}` needs at least one object"),
                "empty",
            ));
        }
        Ok((list, false))
    }

    /// Objects up to the closing `}` of `block` (a CSG, `clipped_by`, `bounded_by`).
    pub(super) fn parse_object_list(&mut self, block: &str) -> PResult<Vec<ObjectNode>> {
        let list = self.parse_objects()?;
        self.close_or_expected(block, || expected(Role::Shape))?;
        Ok(list)
    }

    /// The objects that follow, up to the first token that does not begin one.
    pub(super) fn parse_objects(&mut self) -> PResult<Vec<ObjectNode>> {
        let mut list = Vec::new();
        while let Some(w) = self.peek_ident()?
            && object_word(w)
        {
            let t = self.next()?;
            list.push(self.parse_object_after(t)?);
        }
        Ok(list)
    }

    pub(super) fn parse_object_modifiers(
        &mut self,
        block: &str,
    ) -> PResult<Vec<Spanned<ObjectModifier>>> {
        let mut mods = Vec::new();
        loop {
            let t = *self.peek()?;
            let Some(word) = self.peek_ident()? else {
                self.close_or_expected(block, || expected(Role::ObjectModifier))?;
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
                "no_image" => {
                    self.next()?;
                    ObjectModifier::NoImage(self.allow_flag()?)
                }
                "no_reflection" => {
                    self.next()?;
                    ObjectModifier::NoReflection(self.allow_flag()?)
                }
                "double_illuminate" => {
                    self.next()?;
                    ObjectModifier::DoubleIlluminate(self.allow_flag()?)
                }
                "hollow" => {
                    self.next()?;
                    ObjectModifier::Hollow(self.allow_flag()?)
                }
                "inverse" => {
                    self.next()?;
                    ObjectModifier::Inverse
                }
                "sturm" => {
                    self.next()?;
                    ObjectModifier::Sturm(self.allow_flag()?)
                }
                "hierarchy" => {
                    self.next()?;
                    ObjectModifier::Hierarchy(self.allow_flag()?)
                }
                "split_union" => {
                    self.next()?;
                    ObjectModifier::SplitUnion(self.parse_float()? != 0.0)
                }
                "clipped_by" => {
                    self.next()?;
                    let (list, linked) = self.parse_bound_clip("clipped_by", "bounded_by")?;
                    ObjectModifier::ClippedBy(list, linked)
                }
                "bounded_by" => {
                    self.next()?;
                    let (list, linked) = self.parse_bound_clip("bounded_by", "clipped_by")?;
                    ObjectModifier::BoundedBy(list, linked)
                }
                "interior_texture" => {
                    self.next()?;
                    ObjectModifier::InteriorTexture(self.parse_texture()?)
                }
                "interior" => {
                    self.next()?;
                    ObjectModifier::Interior(self.parse_interior()?)
                }
                "material" => {
                    self.next()?;
                    ObjectModifier::Material(self.parse_material()?)
                }
                w if object_word(w) => {
                    return Err(self.error(
                        t.span,
                        format!(
                            "`{w}` after the modifiers of `{block}`: its objects must come before its modifiers"
                        ),
                        "object after the modifiers",
                    ));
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
                let ops = if self.peek()?.kind.is_punct('{') {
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
