//! `bicubic_patch { … }`, as POV-Ray's `Parse_Bicubic_Patch` reads it: the settings (by
//! keyword, or the old bare numbers), then the sixteen control points.

use glam::{DVec2, DVec3};

use super::*;
use crate::scene::shape::bicubic::MAX_STEPS;
use crate::sdl::ast::BicubicPatchNode;

impl<'a> Parser<'a> {
    /// `bicubic_patch { [type T] [flatness F] [u_steps U] [v_steps V] [accuracy A]
    /// [uv_vectors <a>, <b>, <c>, <d>] <p00>, <p01>, … <p33> modifiers }`, or the old
    /// `bicubic_patch { T [F] U V <points> }` (the flatness only for types 2 and 3).
    /// `uv_vectors` and the bare numbers end the settings. A type above 1 is taken as 1
    /// with a warning; a missing or negative type is an error.
    pub(super) fn parse_bicubic_patch(&mut self) -> PResult<ObjectNode> {
        let open = self.expect_punct('{', "after `bicubic_patch`")?;
        let mut patch_type: Option<(i32, Span)> = None;
        let mut flatness = 0.0;
        let (mut u_steps, mut v_steps) = (0, 0);
        let mut steps_span: Option<Span> = None;
        let mut uv = [
            DVec2::new(0.0, 0.0),
            DVec2::new(1.0, 0.0),
            DVec2::new(1.0, 1.0),
            DVec2::new(0.0, 1.0),
        ];
        loop {
            if self.float_follows()? {
                let start = self.peek()?.span;
                self.warn(start, "should use keywords for bicubic parameters");
                let t = self.parse_float()? as i32;
                patch_type = Some((t, start.to(self.last_span)));
                flatness = if t == 2 || t == 3 {
                    self.parse_float()?
                } else {
                    0.1
                };
                let s = self.peek()?.span;
                u_steps = self.parse_float()? as i32;
                v_steps = self.parse_float()? as i32;
                steps_span = Some(s.to(self.last_span));
                break;
            }
            match self.peek_ident()? {
                Some("type") => {
                    self.next()?;
                    let start = self.peek()?.span;
                    let t = self.parse_float()? as i32;
                    patch_type = Some((t, start.to(self.last_span)));
                }
                Some("flatness") => {
                    self.next()?;
                    flatness = self.parse_float()?;
                }
                Some(w @ ("u_steps" | "v_steps")) => {
                    let t = self.next()?;
                    let n = self.parse_float()? as i32;
                    steps_span = Some(t.span.to(self.last_span));
                    if w == "u_steps" {
                        u_steps = n;
                    } else {
                        v_steps = n;
                    }
                }
                Some("accuracy") => {
                    // Read and kept by POV-Ray, but used by no patch type.
                    self.next()?;
                    self.parse_float()?;
                }
                Some("uv_vectors") => {
                    self.next()?;
                    for (k, c) in uv.iter_mut().enumerate() {
                        if k > 0 {
                            self.eat_punct(',')?;
                        }
                        *c = self.parse_uv()?;
                    }
                    break;
                }
                _ => break,
            }
        }
        let patch_type = match patch_type {
            None => {
                let at = self.peek()?.span;
                return Err(self.error(
                    at,
                    "undefined bicubic patch type: `type 0` or `type 1` is required",
                    "no type",
                ));
            }
            Some((t, span)) if t < 0 => {
                return Err(self.error(
                    span,
                    format!("undefined bicubic patch type {t} (0 or 1)"),
                    "bad type",
                ));
            }
            Some((t, span)) if t > 1 => {
                self.warn(span, "patch type no longer supported; using type 1");
                1
            }
            Some((t, _)) => t,
        };
        if u_steps > MAX_STEPS || v_steps > MAX_STEPS {
            let span = steps_span.unwrap_or(open);
            self.warn(
                span,
                format!("bicubic patch steps above {MAX_STEPS} are taken as {MAX_STEPS}"),
            );
        }
        self.eat_punct(',')?;
        let mut points = [[DVec3::ZERO; 4]; 4];
        for (i, row) in points.iter_mut().enumerate() {
            for (j, p) in row.iter_mut().enumerate() {
                *p = self.parse_vector()?;
                if i < 3 || j < 3 {
                    self.eat_punct(',')?;
                }
            }
        }
        let node = BicubicPatchNode {
            patch_type,
            flatness,
            u_steps,
            v_steps,
            uv,
            points,
        };
        self.finish_shape(
            ShapeNode::BicubicPatch(std::sync::Arc::new(node)),
            "bicubic_patch",
        )
    }
}
