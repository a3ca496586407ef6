//! The flat and sampled surfaces' parameters (`polygon`, `height_field`), as POV-Ray's
//! `Parse_Polygon` and `Parse_HField` read them, with their checks and messages.

use super::*;

/// POV-Ray's `EPSILON`, within which a point repeats a polygon's first point.
const EPSILON: f64 = 1e-10;

impl<'a> Parser<'a> {
    /// `polygon { count, <point>… }` (POV-Ray `Parse_Polygon`): at least three points; a
    /// point within `EPSILON` of its sub-polygon's first point on every axis closes it and
    /// is made exactly equal to it, the next point starting another; when the last point
    /// read did not close one, the last sub-polygon's first point is appended, with a
    /// warning.
    pub(super) fn parse_polygon(&mut self) -> PResult<ObjectNode> {
        let open_brace = self.expect_punct('{', "after `polygon`")?;
        let start = self.peek()?.span;
        let count = self.parse_float()? as i64;
        if count < 3 {
            return Err(self.error(
                start.to(self.last_span),
                "Polygon needs at least three points.",
                "fewer than three points",
            ));
        }
        let mut points = Vec::with_capacity(count as usize + 1);
        for _ in 0..count {
            self.eat_punct(',')?;
            points.push(self.parse_vector()?);
        }
        let n = points.len();
        let mut first = points[0];
        let mut closed = false;
        let mut i = 1;
        while i < n {
            closed = false;
            let p = points[i];
            if (first.x - p.x).abs() < EPSILON
                && (first.y - p.y).abs() < EPSILON
                && (first.z - p.z).abs() < EPSILON
            {
                points[i] = first;
                i += 1;
                if i < n {
                    first = points[i];
                }
                closed = true;
            }
            i += 1;
        }
        if !closed {
            self.warn(
                open_brace.to(self.last_span),
                "Polygon not closed. Closing it.",
            );
            points.push(first);
        }
        self.finish_shape(ShapeNode::Polygon(std::sync::Arc::new(points)), "polygon")
    }
}
