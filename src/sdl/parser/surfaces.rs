//! The flat and sampled surfaces' parameters (`polygon`, `height_field`), as POV-Ray's
//! `Parse_Polygon` and `Parse_HField` read them, with their checks and messages.

use super::*;

/// POV-Ray's `EPSILON`, within which a point repeats a polygon's first point.
const EPSILON: f64 = 1e-10;

/// The most grid points a function height field may have (64 Mi, 128 MB of heights):
/// POV-Ray sets no limit, but a scene from a stranger must not exhaust memory.
const MAX_FUNCTION_POINTS: f64 = (1u64 << 26) as f64;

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
        // Room for the points announced, up to a bound: a count is only a claim until the
        // points are read.
        let mut points = Vec::with_capacity((count as usize).min(1 << 12) + 1);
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

    /// `height_field { [type] "file" [water_level W] [smooth] [hierarchy [B]] … }` (POV-Ray
    /// `Parse_HField` and `Parse_Image`): the file type keyword, or the one the name's
    /// extension implies; `water_level` and `smooth` in any order, then the modifiers.
    /// `hierarchy` is read with them here rather than among the modifiers.
    pub(super) fn parse_height_field(&mut self) -> PResult<ObjectNode> {
        self.expect_punct('{', "after `height_field`")?;
        let t = *self.peek()?;
        let format = match t.kind {
            TokenKind::Ident(
                w @ ("gif" | "pot" | "png" | "pgm" | "ppm" | "tga" | "jpeg" | "sys"),
            ) => {
                self.next()?;
                Some(w.to_string())
            }
            TokenKind::Ident("function") => {
                self.next()?;
                return self.parse_function_height_field(t);
            }
            TokenKind::Str(_) => None,
            TokenKind::Ident("concat" | "str" | "substr" | "chr" | "strupr" | "strlwr") => None,
            TokenKind::Ident(w) if self.symbol_is(w, |v| matches!(v, Value::Str(_))) => None,
            _ => {
                return Err(self.expected(
                    t,
                    "an image file type (gif, pot, png, pgm, ppm, tga, jpeg, sys) and a file name",
                ));
            }
        };
        let (file, file_span) = self.parse_string_spanned()?;
        let format = match format {
            Some(f) => f,
            None => {
                let ext = file
                    .rsplit_once('.')
                    .map_or("", |(_, e)| e)
                    .to_ascii_lowercase();
                match ext.as_str() {
                    "jpg" | "jpeg" => "jpeg".to_string(),
                    "gif" | "png" | "pgm" | "ppm" | "tga" => ext,
                    _ => {
                        return Err(self.error(
                            file_span,
                            "Could not determine valid image file type from extension.",
                            "unknown extension",
                        ));
                    }
                }
            }
        };
        self.finish_height_field(HeightSource::Image { format, file }, file_span)
    }

    /// `function W, H { expr }` after `height_field {` (POV-Ray `Parse_Image`): the grid
    /// size rounded to whole points, then the function, which must give one number.
    fn parse_function_height_field(&mut self, t: Token<'a>) -> PResult<ObjectNode> {
        let size_start = self.peek()?.span;
        let width = (self.parse_float()? + 0.5).floor();
        self.eat_punct(',')?;
        let height = (self.parse_float()? + 0.5).floor();
        let size_span = size_start.to(self.last_span);
        // POV-Ray needs at least 2 × 2 points for the cells between them; it keeps the
        // size as a float and would divide by zero below that.
        if !(2.0..=65536.0).contains(&width)
            || !(2.0..=65536.0).contains(&height)
            || width * height > MAX_FUNCTION_POINTS
        {
            return Err(self.error(
                size_span,
                format!(
                    "a function height field needs 2 to 65536 points each way and at most \
                     {MAX_FUNCTION_POINTS} in all, not {width} × {height}"
                ),
                "grid size",
            ));
        }
        let brace = *self.peek()?;
        if brace.kind != TokenKind::Punct('{') {
            return Err(self.expected(brace, "`{` to start the height field's function"));
        }
        let function = self.parse_evaluable_function(t)?;
        let span = t.span.to(self.last_span);
        let source = HeightSource::Function {
            width: width as usize,
            height: height as usize,
            function,
        };
        self.finish_height_field(source, span)
    }

    /// A height field's settings after its source, then its object modifiers.
    fn finish_height_field(
        &mut self,
        source: HeightSource,
        file_span: Span,
    ) -> PResult<ObjectNode> {
        let (mut smooth, mut water_level, mut hierarchy) = (false, 0.0, true);
        loop {
            match self.peek_ident()? {
                Some("water_level") => {
                    self.next()?;
                    water_level = self.parse_float()?;
                }
                Some("smooth") => {
                    self.next()?;
                    smooth = true;
                }
                Some("hierarchy") => {
                    self.next()?;
                    hierarchy = self.allow_float(1.0)? > 0.0;
                }
                _ => break,
            }
        }
        let node = HeightFieldNode {
            source,
            file_span,
            smooth,
            water_level,
            hierarchy,
        };
        self.finish_shape(
            ShapeNode::HeightField(std::sync::Arc::new(node)),
            "height_field",
        )
    }
}
