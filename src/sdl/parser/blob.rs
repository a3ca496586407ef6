//! `blob { … }`, as POV-Ray's `Parse_Blob` and `Parse_Blob_Element_Mods` read it:
//! `threshold`, then `sphere`, `cylinder` and old-style `component` components, then the
//! object modifiers.

use std::sync::Arc;

use super::*;

impl<'a> Parser<'a> {
    /// `blob { [threshold T] components… modifiers }` (POV-Ray `Parse_Blob`); a blob
    /// without components is an error, as is a cylinder whose ends are closer than ε.
    pub(super) fn parse_blob(&mut self) -> PResult<ObjectNode> {
        let open = self.expect_punct('{', "after `blob`")?;
        let mut threshold = 1.0;
        let mut components = Vec::new();
        loop {
            match self.peek_ident()? {
                Some("threshold") => {
                    self.next()?;
                    threshold = self.parse_float()?;
                }
                Some("component") => {
                    self.next()?;
                    let strength = self.parse_float()?;
                    self.eat_punct(',')?;
                    let radius = self.parse_float()?;
                    self.eat_punct(',')?;
                    let center = self.parse_vector()?;
                    components.push(BlobComponentNode {
                        shape: BlobComponentShape::Sphere { center, radius },
                        strength,
                        modifiers: Vec::new(),
                    });
                }
                Some("sphere") => {
                    self.next()?;
                    self.expect_punct('{', "after `sphere` in a blob")?;
                    let center = self.parse_vector()?;
                    self.eat_punct(',')?;
                    let radius = self.parse_float()?;
                    self.eat_punct(',')?;
                    let strength = self.parse_strength()?;
                    let modifiers = self.parse_blob_component_modifiers("sphere")?;
                    components.push(BlobComponentNode {
                        shape: BlobComponentShape::Sphere { center, radius },
                        strength,
                        modifiers,
                    });
                }
                Some("cylinder") => {
                    self.next()?;
                    self.expect_punct('{', "after `cylinder` in a blob")?;
                    let base = self.parse_vector()?;
                    self.eat_punct(',')?;
                    let (apex, apex_span) = self.spanned_vector()?;
                    self.eat_punct(',')?;
                    let radius = self.parse_float()?;
                    self.eat_punct(',')?;
                    let strength = self.parse_strength()?;
                    if (apex - base).length() < crate::scene::geometry::EPSILON {
                        return Err(self.error(
                            apex_span,
                            "degenerate cylindrical component in blob",
                            "same point as the base",
                        ));
                    }
                    let modifiers = self.parse_blob_component_modifiers("cylinder")?;
                    components.push(BlobComponentNode {
                        shape: BlobComponentShape::Cylinder { base, apex, radius },
                        strength,
                        modifiers,
                    });
                }
                _ => break,
            }
        }
        if components.is_empty() {
            return Err(self.error(
                open.to(self.last_span),
                "a blob needs at least one component",
                "no components",
            ));
        }
        self.finish_shape(
            ShapeNode::Blob(Arc::new(BlobNode {
                threshold,
                components,
            })),
            "blob",
        )
    }

    /// `[strength] S`.
    fn parse_strength(&mut self) -> PResult<f64> {
        if self.peek_ident()? == Some("strength") {
            self.next()?;
        }
        self.parse_float()
    }

    /// A component's transforms and textures up to its `}` (POV-Ray
    /// `Parse_Blob_Element_Mods`).
    fn parse_blob_component_modifiers(
        &mut self,
        block: &str,
    ) -> PResult<Vec<Spanned<BlobComponentModifier>>> {
        let mut mods = Vec::new();
        loop {
            let t = *self.peek()?;
            let m = match self.peek_ident()? {
                Some("texture") => {
                    self.next()?;
                    BlobComponentModifier::Texture(self.parse_texture()?)
                }
                Some("pigment") => {
                    self.next()?;
                    BlobComponentModifier::Pigment(self.parse_pigment()?)
                }
                Some("normal") => {
                    self.next()?;
                    BlobComponentModifier::Normal(self.parse_normal()?)
                }
                Some("finish") => {
                    self.next()?;
                    BlobComponentModifier::Finish(self.parse_finish()?)
                }
                Some(w) => match self.parse_transform(w)? {
                    Some(op) => BlobComponentModifier::Transform(op),
                    None => break,
                },
                None => break,
            };
            mods.push(Spanned::new(m, t.span.to(self.last_span)));
        }
        self.close_or_expected(block, || {
            "a transform, `texture`, `pigment`, `normal` or `finish`".to_string()
        })?;
        Ok(mods)
    }
}
