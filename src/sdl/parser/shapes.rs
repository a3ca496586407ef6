//! The solid shapes' parameters (`plane`, `box`, `cylinder`, `cone`, `disc`) and the CSG
//! blocks (`union`, `merge`, `intersection`, `difference`), as POV-Ray's `Parse_Plane`,
//! `Parse_Box`, … read them.

use glam::DVec3;

use super::*;

impl<'a> Parser<'a> {
    /// An object of `shape` with its modifiers, `block` naming it in messages.
    pub(super) fn finish_shape(&mut self, shape: ShapeNode, block: &str) -> PResult<ObjectNode> {
        let modifiers = self.parse_object_modifiers(block)?;
        Ok(ObjectNode {
            shape,
            modifiers,
            default_texture: None,
            linked_default: None,
        })
    }

    /// Whether `open` follows (and reads it).
    pub(super) fn open_flag(&mut self) -> PResult<bool> {
        if self.peek_ident()? == Some("open") {
            self.next()?;
            return Ok(true);
        }
        Ok(false)
    }

    /// A vector whose span is returned with it.
    pub(super) fn spanned_vector(&mut self) -> PResult<(DVec3, Span)> {
        let start = self.peek()?.span;
        let v = self.parse_vector()?;
        Ok((v, start.to(self.last_span)))
    }

    /// `plane { <normal>, distance }`; a zero normal is an error, as in POV-Ray.
    pub(super) fn parse_plane(&mut self) -> PResult<ObjectNode> {
        self.expect_punct('{', "after `plane`")?;
        let (normal, span) = self.spanned_vector()?;
        if normal.length() < 1e-10 {
            return Err(self.error(span, "degenerate plane normal (zero length)", "zero normal"));
        }
        self.eat_punct(',')?;
        let distance = self.parse_float()?;
        self.finish_shape(ShapeNode::Plane { normal, distance }, "plane")
    }

    /// `box { <corner1>, <corner2> }`.
    pub(super) fn parse_box(&mut self) -> PResult<ObjectNode> {
        self.expect_punct('{', "after `box`")?;
        let a = self.parse_vector()?;
        self.eat_punct(',')?;
        let b = self.parse_vector()?;
        self.finish_shape(ShapeNode::Box { corners: [a, b] }, "box")
    }

    /// The error of a cone or cylinder whose two ends coincide (POV-Ray stops there).
    fn degenerate_axis(&self, span: Span, what: &str) -> Box<SyntaxError> {
        self.error(
            span,
            format!("degenerate {what}: the base and the cap are the same point"),
            "same point as the base",
        )
    }

    /// `cylinder { <base>, <cap>, radius [open] }`.
    pub(super) fn parse_cylinder(&mut self) -> PResult<ObjectNode> {
        self.expect_punct('{', "after `cylinder`")?;
        let base = self.parse_vector()?;
        self.eat_punct(',')?;
        let (cap, cap_span) = self.spanned_vector()?;
        self.eat_punct(',')?;
        let radius = self.parse_float()?;
        let open = self.open_flag()?;
        if (cap - base).length() < 1e-10 {
            return Err(self.degenerate_axis(cap_span, "cylinder"));
        }
        self.finish_shape(
            ShapeNode::Cylinder {
                base,
                cap,
                radius,
                open,
            },
            "cylinder",
        )
    }

    /// `cone { <base>, radius, <cap>, radius [open] }`.
    pub(super) fn parse_cone(&mut self) -> PResult<ObjectNode> {
        self.expect_punct('{', "after `cone`")?;
        let base = self.parse_vector()?;
        self.eat_punct(',')?;
        let base_radius = self.parse_float()?;
        self.eat_punct(',')?;
        let (cap, cap_span) = self.spanned_vector()?;
        self.eat_punct(',')?;
        let cap_radius = self.parse_float()?;
        let open = self.open_flag()?;
        if (cap - base).length() < 1e-10 {
            return Err(self.degenerate_axis(cap_span, "cone"));
        }
        self.finish_shape(
            ShapeNode::Cone {
                base,
                base_radius,
                cap,
                cap_radius,
                open,
            },
            "cone",
        )
    }

    /// `disc { <centre>, <normal>, radius [, hole radius] }`.
    pub(super) fn parse_disc(&mut self) -> PResult<ObjectNode> {
        self.expect_punct('{', "after `disc`")?;
        let center = self.parse_vector()?;
        self.eat_punct(',')?;
        let (normal, span) = self.spanned_vector()?;
        if normal.length() < 1e-10 {
            return Err(self.error(span, "degenerate disc normal (zero length)", "zero normal"));
        }
        self.eat_punct(',')?;
        let radius = self.parse_float()?;
        self.eat_punct(',')?;
        let hole = self.allow_float(0.0)?;
        self.finish_shape(
            ShapeNode::Disc {
                center,
                normal,
                radius,
                hole,
            },
            "disc",
        )
    }

    /// `ovus { bottom radius, top radius }`: neither radius negative; a top radius of
    /// twice the bottom one or more makes the sphere the ovus would be, centred at
    /// `<0, bottom, 0>`, with a warning (POV-Ray `Parse_Ovus`).
    pub(super) fn parse_ovus(&mut self) -> PResult<ObjectNode> {
        self.expect_punct('{', "after `ovus`")?;
        let start = self.peek()?.span;
        let bottom = self.parse_float()?;
        self.eat_punct(',')?;
        let top = self.parse_float()?;
        let span = start.to(self.last_span);
        if bottom < 0.0 || top < 0.0 {
            return Err(self.error(span, "both ovus radii must be positive", "negative radius"));
        }
        if top < 2.0 * bottom {
            return self.finish_shape(ShapeNode::Ovus { bottom, top }, "ovus");
        }
        self.warn(
            span,
            "ovus second radius should be less than twice first radius; a sphere is used instead, as it would be identical",
        );
        self.finish_shape(
            ShapeNode::Sphere {
                center: DVec3::new(0.0, bottom, 0.0),
                radius: top,
            },
            "ovus",
        )
    }

    /// `union`, `merge`, `intersection` or `difference { objects… modifiers }`; POV-Ray
    /// warns below two objects.
    pub(super) fn parse_csg(&mut self, op: CsgOp, word: &str) -> PResult<ObjectNode> {
        let open = self.expect_punct_with('{', || format!("after `{word}`"))?;
        // A CSG may hold light sources: they light the scene and move with it (POV-Ray
        // `Parse_CSG` reads them as objects).
        let mut children = Vec::new();
        while let Some(w) = self.peek_ident()? {
            if w == "light_source" {
                self.next()?;
                let light = self.parse_light()?;
                children.push(ObjectNode {
                    shape: ShapeNode::Light(Box::new(light)),
                    modifiers: Vec::new(),
                    default_texture: None,
                    linked_default: None,
                });
            } else if object_word(w) {
                let t = self.next()?;
                children.push(self.parse_object_after(t)?);
            } else {
                break;
            }
        }
        if children.len() < 2 {
            self.warn(open, format!("`{word}` should have at least 2 objects"));
        }
        self.finish_shape(ShapeNode::Csg { op, children }, word)
    }
}
