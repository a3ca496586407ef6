//! The swept and implicit shapes' parameters (`superellipsoid`, `sor`, `lathe`, `prism`),
//! as POV-Ray's `Parse_Superellipsoid`, `Parse_Sor`, `Parse_Lathe` and `Parse_Prism` read
//! them, with their checks and messages.

use glam::DVec2;

use super::*;
use crate::sdl::ast::{SphereSweepNode, SplineKind, SweepSpline, SweptNode};

/// POV-Ray's `EPSILON`, which its prism closure test compares with.
const EPSILON: f64 = 1e-10;

impl<'a> Parser<'a> {
    /// `superellipsoid { <e, n> }`.
    pub(super) fn parse_superellipsoid(&mut self) -> PResult<ObjectNode> {
        self.expect_punct('{', "after `superellipsoid`")?;
        let v = self.parse_uv()?;
        self.finish_shape(
            ShapeNode::Superellipsoid { e: v.x, n: v.y },
            "superellipsoid",
        )
    }

    /// The point count (a float truncated, as POV-Ray's `(int)Parse_Float()`) and its span.
    fn point_count(&mut self) -> PResult<(i64, Span)> {
        let start = self.peek()?.span;
        let n = self.parse_float()?;
        Ok((n as i64, start.to(self.last_span)))
    }

    /// `count` points, each after an optional comma, with their spans.
    fn swept_points(&mut self, count: i64) -> PResult<(Vec<DVec2>, Vec<Span>)> {
        // Room for the points announced, up to a bound: a count is only a claim until the
        // points are read.
        let room = count.clamp(0, 1 << 12) as usize;
        let mut points = Vec::with_capacity(room);
        let mut spans = Vec::with_capacity(room);
        for _ in 0..count {
            self.eat_punct(',')?;
            let start = self.peek()?.span;
            points.push(self.parse_uv()?);
            spans.push(start.to(self.last_span));
        }
        Ok((points, spans))
    }

    /// A `sturm [on/off]` written right after the shape's parameters (POV-Ray reads it among
    /// the object modifiers of the shapes that allow it: `Parse_Object_Mods`).
    fn sturm_flag(&mut self) -> PResult<bool> {
        if self.peek_ident()? == Some("sturm") {
            self.next()?;
            return Ok(self.allow_float(1.0)? > 0.0);
        }
        Ok(false)
    }

    /// The spline words of a lathe or prism, any number in any order, the last one winning
    /// (POV-Ray's `EXPECT` loop); a prism also takes its sweep words there.
    fn spline_words(&mut self, sweeps: bool) -> PResult<(SplineKind, bool)> {
        let (mut spline, mut conic) = (SplineKind::Linear, false);
        loop {
            match self.peek_ident()? {
                Some("linear_spline") => spline = SplineKind::Linear,
                Some("quadratic_spline") => spline = SplineKind::Quadratic,
                Some("cubic_spline") => spline = SplineKind::Cubic,
                Some("bezier_spline") => spline = SplineKind::Bezier,
                Some("linear_sweep") if sweeps => conic = false,
                Some("conic_sweep") if sweeps => conic = true,
                _ => return Ok((spline, conic)),
            }
            self.next()?;
        }
    }

    /// `sor { count, <radius, height>… [open] }`: at least four points, radii not
    /// negative, the heights of the inner points increasing (POV-Ray `Parse_Sor`); the
    /// points two apart must differ in height (`Compute_Sor`).
    pub(super) fn parse_sor(&mut self) -> PResult<ObjectNode> {
        self.expect_punct('{', "after `sor`")?;
        let (count, count_span) = self.point_count()?;
        if count < 4 {
            return Err(self.error(
                count_span,
                "Surface of revolution must have at least four points.",
                "fewer than four points",
            ));
        }
        let (points, spans) = self.swept_points(count)?;
        let n = points.len();
        for i in 0..n {
            let p = points[i];
            if p.x < 0.0 || (i > 1 && i < n - 1 && p.y <= points[i - 1].y) {
                return Err(self.error(
                    spans[i],
                    "Incorrect point in surface of revolution.",
                    "negative radius or height not increasing",
                ));
            }
        }
        for i in 0..n - 3 {
            if (points[i + 2].y - points[i].y).abs() < EPSILON
                || (points[i + 3].y - points[i + 1].y).abs() < EPSILON
            {
                return Err(self.error(
                    spans[i + 2],
                    "Incorrect point in surface of revolution.",
                    "same height as a neighbouring point",
                ));
            }
        }
        let open = self.open_flag()?;
        let sturm = self.sturm_flag()?;
        let node = SweptNode {
            spline: SplineKind::Cubic,
            points,
            open,
            sturm,
            ..SweptNode::default()
        };
        self.finish_shape(ShapeNode::Sor(std::sync::Arc::new(node)), "sor")
    }

    /// `lathe { [spline] count, <radius, height>… }`: enough points for the spline, no
    /// negative radius but at the ends (POV-Ray `Parse_Lathe`).
    pub(super) fn parse_lathe(&mut self) -> PResult<ObjectNode> {
        self.expect_punct('{', "after `lathe`")?;
        let (spline, _) = self.spline_words(false)?;
        let (count, count_span) = self.point_count()?;
        let problem = match spline {
            SplineKind::Linear if count < 2 => {
                Some("Lathe with linear splines must have at least two points.")
            }
            SplineKind::Quadratic if count < 3 => {
                Some("Lathe with quadratic splines must have at least three points.")
            }
            SplineKind::Cubic if count < 4 => {
                Some("Lathe with cubic splines must have at least four points.")
            }
            SplineKind::Bezier if count & 3 != 0 || count <= 0 => {
                Some("Lathe with Bezier splines must have four points per segment.")
            }
            _ => None,
        };
        if let Some(message) = problem {
            return Err(self.error(count_span, message, "wrong number of points"));
        }
        let (points, spans) = self.swept_points(count)?;
        let n = points.len();
        for i in 1..n - 1 {
            if points[i].x < 0.0 {
                return Err(self.error(spans[i], "Incorrect point in lathe.", "negative radius"));
            }
        }
        let sturm = self.sturm_flag()?;
        let node = SweptNode {
            spline,
            points,
            sturm,
            ..SweptNode::default()
        };
        self.finish_shape(ShapeNode::Lathe(std::sync::Arc::new(node)), "lathe")
    }

    /// `sphere_sweep { linear_spline | cubic_spline | b_spline [,] count, <centre>, radius…
    /// [tolerance T] }`: the spline word is required, a linear sweep needs two spheres and
    /// the cubic ones four (POV-Ray `Parse_Sphere_Sweep`).
    pub(super) fn parse_sphere_sweep(&mut self) -> PResult<ObjectNode> {
        self.expect_punct('{', "after `sphere_sweep`")?;
        let t = *self.peek()?;
        let spline = match self.peek_ident()? {
            Some("linear_spline") => SweepSpline::Linear,
            Some("cubic_spline") => SweepSpline::CatmullRom,
            Some("b_spline") => SweepSpline::BSpline,
            _ => {
                return Err(self.error(
                    t.span,
                    "Invalid type of interpolation.",
                    "expected linear_spline, cubic_spline or b_spline",
                ));
            }
        };
        self.next()?;
        self.eat_punct(',')?;
        let (count, count_span) = self.point_count()?;
        if count < 2 || (spline != SweepSpline::Linear && count < 4) {
            return Err(self.error(
                count_span,
                "Too few modeling spheres for interpolation type.",
                if spline == SweepSpline::Linear {
                    "a linear sweep needs at least two spheres"
                } else {
                    "a cubic or B-spline sweep needs at least four spheres"
                },
            ));
        }
        let mut spheres = Vec::with_capacity(count.min(1 << 12) as usize);
        for _ in 0..count {
            self.eat_punct(',')?;
            let center = self.parse_vector()?;
            self.eat_punct(',')?;
            let radius = self.parse_float()?;
            spheres.push((center, radius));
        }
        let mut tolerance = 1e-6;
        if self.peek_ident()? == Some("tolerance") {
            self.next()?;
            tolerance = self.parse_float()?;
        }
        let node = SphereSweepNode {
            spline,
            spheres,
            tolerance,
        };
        self.finish_shape(
            ShapeNode::SphereSweep(std::sync::Arc::new(node)),
            "sphere_sweep",
        )
    }

    /// `prism { [spline] [sweep] height1, height2, count, <x, z>… [open] }` (POV-Ray
    /// `Parse_Prism`): enough points for the spline; a linear prism that does not close is
    /// closed with a warning, any other one is kept but never hit, with a warning.
    pub(super) fn parse_prism(&mut self) -> PResult<ObjectNode> {
        let open_brace = self.expect_punct('{', "after `prism`")?;
        let (spline, conic) = self.spline_words(true)?;
        let h1 = self.parse_float()?;
        self.eat_punct(',')?;
        let h2 = self.parse_float()?;
        self.eat_punct(',')?;
        let (count, count_span) = self.point_count()?;
        let problem = match spline {
            SplineKind::Linear if count < 3 => {
                Some("Prism with linear splines must have at least three points.")
            }
            SplineKind::Quadratic if count < 5 => {
                Some("Prism with quadratic splines must have at least five points.")
            }
            SplineKind::Cubic if count < 6 => {
                Some("Prism with cubic splines must have at least six points.")
            }
            SplineKind::Bezier if count & 3 != 0 || count <= 0 => {
                Some("Prism with Bezier splines must have four points per segment.")
            }
            _ => None,
        };
        if let Some(message) = problem {
            return Err(self.error(count_span, message, "wrong number of points"));
        }
        let (mut points, _) = self.swept_points(count)?;
        let open = self.open_flag()?;
        let span = open_brace.to(self.last_span);
        let (closed, first) = prism_closed(spline, &points);
        let mut unclosed = false;
        if !closed {
            if spline == SplineKind::Linear {
                points.push(first);
                self.warn(span, "Linear prism not closed. Closing it.");
            } else {
                unclosed = true;
                self.warn(span, "Prism not closed. Ignoring it.");
            }
        }
        let sturm = self.sturm_flag()?;
        let heights = if h1 > h2 { [h2, h1] } else { [h1, h2] };
        let node = SweptNode {
            spline,
            conic,
            heights,
            points,
            open,
            sturm,
            unclosed,
        };
        self.finish_shape(ShapeNode::Prism(std::sync::Arc::new(node)), "prism")
    }
}

/// Whether the prism's sub-curves each end where they began, and the start of the last
/// one (POV-Ray `Parse_Prism`'s closure test, which for linear, quadratic and cubic
/// splines looks for each loop's first point again further on, and for Bézier splines
/// requires every run of joined segments to end at its first point).
fn prism_closed(spline: SplineKind, points: &[DVec2]) -> (bool, DVec2) {
    let n = points.len();
    let same = |a: DVec2, b: DVec2| (a.x - b.x).abs() < EPSILON && (a.y - b.y).abs() < EPSILON;
    if spline == SplineKind::Bezier {
        let mut loop_start = 0;
        let mut i = 4;
        while i < n {
            if !same(points[i], points[i - 1]) {
                if !same(points[i - 1], points[loop_start]) {
                    return (false, points[0]);
                }
                loop_start = i;
            }
            i += 4;
        }
        return (same(points[n - 1], points[loop_start]), points[0]);
    }
    let (mut i, mut first) = match spline {
        SplineKind::Linear => (1, points[0]),
        _ => (2, points[1]),
    };
    let step = match spline {
        SplineKind::Linear => 1,
        SplineKind::Quadratic => 2,
        _ => 3,
    };
    let mut closed = false;
    while i < n {
        closed = false;
        if same(first, points[i]) {
            i += step;
            if i < n {
                first = points[i];
            }
            closed = true;
        }
        i += 1;
    }
    (closed, first)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn pts(v: &[(f64, f64)]) -> Vec<DVec2> {
        v.iter().map(|&(x, y)| DVec2::new(x, y)).collect()
    }

    #[test]
    fn closure_of_prism_curves() {
        let square = [(0.0, 0.0), (1.0, 0.0), (1.0, 1.0), (0.0, 1.0)];
        // A linear curve not back at its start is closed with its first point.
        assert_eq!(
            prism_closed(SplineKind::Linear, &pts(&square)),
            (false, DVec2::ZERO)
        );
        let mut closed = square.to_vec();
        closed.push((0.0, 0.0));
        assert!(prism_closed(SplineKind::Linear, &pts(&closed)).0);
        // A quadratic curve returns to its second point.
        let q = [(0.0, 0.0), (1.0, 0.0), (1.0, 1.0), (0.0, 1.0), (1.0, 0.0)];
        assert!(prism_closed(SplineKind::Quadratic, &pts(&q)).0);
        // Bézier segments must join and the run must end at its start.
        let b = [(0.0, 0.0), (1.0, 0.0), (1.0, 1.0), (0.0, 1.0)];
        assert!(!prism_closed(SplineKind::Bezier, &pts(&b)).0);
        let b = [
            (0.0, 0.0),
            (1.0, 0.0),
            (1.0, 1.0),
            (0.5, 1.0),
            (0.5, 1.0),
            (0.0, 1.0),
            (0.0, 0.5),
            (0.0, 0.0),
        ];
        assert!(prism_closed(SplineKind::Bezier, &pts(&b)).0);
    }
}
