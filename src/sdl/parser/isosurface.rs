//! `isosurface { function { … } … }`, as POV-Ray's `Parse_IsoSurface` reads it: the
//! function first, then its settings in any order, then the object modifiers.

use glam::DVec3;

use super::*;

/// The most roots one ray may report (`ISOSURFACE_MAXTRACE`).
const MAXTRACE: f64 = 10.0;

impl<'a> Parser<'a> {
    /// `isosurface { function { expr } [contained_by { box { } | sphere { } }]
    /// [threshold F] [accuracy F] [max_gradient F] [evaluate P0, P1, P2] [open]
    /// [max_trace N | all_intersections] modifiers }`, with POV-Ray's defaults and its
    /// warnings for settings out of range.
    pub(super) fn parse_isosurface(&mut self) -> PResult<ObjectNode> {
        self.expect_punct('{', "after `isosurface`")?;
        let t = self.next()?;
        if t.kind != TokenKind::Ident("function") {
            return Err(self.expected(t, "`function` to start the isosurface"));
        }
        let function = self.parse_evaluable_function(t)?;
        if function.is_vector() {
            return Err(self.error(
                t.span.to(self.last_span),
                "an isosurface needs a float function: a pigment or transform function gives a colour or vector",
                "vector function",
            ));
        }
        let mut sphere: Option<(DVec3, f64)> = None;
        let mut corners = (DVec3::splat(-1.0), DVec3::splat(1.0));
        let mut threshold = 0.0;
        let mut accuracy = 0.001;
        let mut max_gradient = 1.1;
        let mut evaluate = None;
        let mut open = false;
        let mut max_trace = 1.0;
        let start = t.span;
        loop {
            match self.peek_ident()? {
                Some("contained_by") => {
                    self.next()?;
                    self.parse_contained_by(&mut sphere, &mut corners)?;
                }
                Some("threshold") => {
                    self.next()?;
                    threshold = self.parse_float()?;
                }
                Some("accuracy") => {
                    self.next()?;
                    accuracy = self.parse_float()?;
                }
                Some("max_gradient") => {
                    self.next()?;
                    max_gradient = self.parse_float()?;
                }
                Some("max_trace") => {
                    self.next()?;
                    // POV-Ray stores `(short)Parse_Float()`.
                    max_trace = (self.parse_float()? as i16) as f64;
                }
                Some("evaluate") => {
                    self.next()?;
                    let p0 = self.parse_float()?;
                    self.eat_punct(',')?;
                    let p1 = self.parse_float()?;
                    self.eat_punct(',')?;
                    let p2 = self.parse_float()?;
                    evaluate = Some([p0, p1, p2]);
                }
                Some("open") => {
                    self.next()?;
                    open = true;
                }
                Some("all_intersections") => {
                    self.next()?;
                    max_trace = MAXTRACE;
                }
                _ => break,
            }
        }
        let span = start.to(self.last_span);
        if accuracy <= 0.0 {
            self.warn(
                span,
                "Isosurface 'accuracy' is not positive. Using 0.001 (default).",
            );
            accuracy = 0.001;
        }
        if max_gradient <= 0.0 {
            self.warn(
                span,
                "Isosurface 'max_gradient' is not positive. Using 1.1 (default).",
            );
            max_gradient = 1.1;
        }
        if max_trace > MAXTRACE {
            self.warn(
                span,
                "Isosurface 'max_trace' exceeds maximum of 10. Using maximum.",
            );
            max_trace = MAXTRACE;
        }
        if max_trace < 1.0 {
            self.warn(
                span,
                "Isosurface 'max_trace' is not positive. Using 1 (default).",
            );
            max_trace = 1.0;
        }
        self.finish_shape(
            ShapeNode::Isosurface {
                function,
                sphere,
                corners,
                threshold,
                accuracy,
                max_gradient,
                evaluate,
                open,
                max_trace: max_trace as i32,
            },
            "isosurface",
        )
    }

    /// `{ box { c1, c2 } | sphere { centre, radius } }` after `contained_by` (POV-Ray
    /// `Parse_IsoSurface`, `Parse_Parametric`): a box orders its corners per axis and
    /// drops an earlier sphere; anything else inside the braces leaves both as they were.
    pub(super) fn parse_contained_by(
        &mut self,
        sphere: &mut Option<(DVec3, f64)>,
        corners: &mut (DVec3, DVec3),
    ) -> PResult<()> {
        self.expect_punct('{', "after `contained_by`")?;
        match self.peek_ident()? {
            Some("box") => {
                self.next()?;
                self.expect_punct('{', "after `box`")?;
                let a = self.parse_vector()?;
                self.eat_punct(',')?;
                let b = self.parse_vector()?;
                self.expect_punct('}', "to close the container box")?;
                *corners = (a.min(b), a.max(b));
                *sphere = None;
            }
            Some("sphere") => {
                self.next()?;
                self.expect_punct('{', "after `sphere`")?;
                let c = self.parse_vector()?;
                self.eat_punct(',')?;
                let r = self.parse_float()?;
                self.expect_punct('}', "to close the container sphere")?;
                *sphere = Some((c, r));
            }
            _ => {}
        }
        self.expect_punct('}', "to close `contained_by`")?;
        Ok(())
    }
}
