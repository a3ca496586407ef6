//! Partial renders: POV-Ray's `Start_Row`, `End_Row`, `Start_Column` and `End_Column`
//! (`+SR +ER +SC +EC`), which render one rectangle of the image and leave the rest black.
//!
//! POV-Ray 3.7 reads each bound as a single-precision float and turns it into a pixel
//! when the render starts, once the image size is known:
//!
//! - a start value from 0 up to (not including) 1 is a fraction of the width or height,
//!   the first pixel being `trunc(size × value)` counted from 0; 1 and more is a pixel
//!   number counted from 1, truncated (`1.9` is the first pixel);
//! - an end value from 0 up to **and including** 1 is a fraction, the last pixel being
//!   `trunc(size × value) − 1` (so `End_Row=1` is the last row, not the first); more
//!   than 1 is a pixel number counted from 1, truncated;
//! - a start or end before the first pixel or past the last one is an error (POV-Ray:
//!   "Invalid start column or row", "Invalid end column or row");
//! - a start after the end renders nothing: the image is all black.
//!
//! The rectangle is rendered in its own render blocks, laid from its top-left corner
//! (POV-Ray `ViewData::GetNextRectangle`), 32 pixels or, for a rectangle whose longer
//! side is shorter, that side; anti-aliasing method 1 works block by block, so these
//! blocks, not the whole image's, give POV-Ray's pixels at the rectangle's edges.

use super::sampling::Block;

/// The four bounds of a partial render as they were given (`None`: the image's edge),
/// each in POV-Ray's terms: a fraction of the size or a pixel number from 1 (see the
/// module's documentation). [`Region::area`] turns them into pixels for an image size.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Region {
    /// First row (`+SR`, `Start_Row`).
    pub start_row: Option<f64>,
    /// Last row (`+ER`, `End_Row`).
    pub end_row: Option<f64>,
    /// First column (`+SC`, `Start_Column`).
    pub start_column: Option<f64>,
    /// Last column (`+EC`, `End_Column`).
    pub end_column: Option<f64>,
}

/// The pixels a partial render covers: columns `left..right`, rows `top..bottom`
/// (counted from 0, ends excluded). Empty when a start was after its end.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Area {
    /// First column.
    pub left: u32,
    /// First row.
    pub top: u32,
    /// Column after the last.
    pub right: u32,
    /// Row after the last.
    pub bottom: u32,
}

impl Area {
    /// The whole `width × height` image.
    pub fn whole(width: u32, height: u32) -> Area {
        Area {
            left: 0,
            top: 0,
            right: width,
            bottom: height,
        }
    }

    /// Number of columns.
    pub fn width(&self) -> u32 {
        self.right - self.left
    }

    /// Number of rows.
    pub fn height(&self) -> u32 {
        self.bottom - self.top
    }

    /// Whether no pixel is rendered.
    pub fn is_empty(&self) -> bool {
        self.width() == 0 || self.height() == 0
    }

    /// Whether pixel `(x, y)` is inside.
    pub fn contains(&self, x: u32, y: u32) -> bool {
        (self.left..self.right).contains(&x) && (self.top..self.bottom).contains(&y)
    }

    /// The render blocks of the area in POV-Ray's order: row-major from its top-left
    /// corner, `max_size` pixels square, or the area's longer side when that is shorter.
    pub fn blocks(&self, max_size: u32) -> Vec<Block> {
        if self.is_empty() {
            return Vec::new();
        }
        let size = max_size.min(self.width().max(self.height()));
        let mut out = super::sampling::blocks(self.width(), self.height(), size);
        for b in &mut out {
            b.left += self.left;
            b.top += self.top;
        }
        out
    }
}

/// Which bound, for messages.
#[derive(Clone, Copy)]
enum Bound {
    Start,
    End,
}

/// The pixel (from 0, possibly out of range) POV-Ray takes for `value` as a start or end
/// along a side of `size` pixels: `value` is single precision, the product double.
fn pixel(value: f64, size: u32, bound: Bound) -> i64 {
    let v = f64::from(value as f32);
    let p = match bound {
        Bound::Start if (0.0..1.0).contains(&v) => (f64::from(size) * v).trunc(),
        Bound::End if (0.0..=1.0).contains(&v) => (f64::from(size) * v).trunc() - 1.0,
        _ => (v - 1.0).trunc(),
    };
    p as i64
}

impl Region {
    /// Whether no bound is given (the whole image).
    pub fn is_whole(&self) -> bool {
        *self == Region::default()
    }

    /// The pixels of this region in a `width × height` image, or why it does not fit:
    /// a bound that is not a number, or before the first or past the last pixel.
    pub fn area(&self, width: u32, height: u32) -> Result<Area, String> {
        let side = |value: Option<f64>, size: u32, bound: Bound, what: &str, option: &str| {
            let Some(value) = value else {
                return Ok(match bound {
                    Bound::Start => 0,
                    Bound::End => size,
                });
            };
            let p = if value.is_finite() {
                pixel(value, size, bound)
            } else {
                -1
            };
            let end = matches!(bound, Bound::End);
            if p < 0 || p >= i64::from(size) {
                let hint = if end && (0.0..=1.0).contains(&value) {
                    " (a value from 0 to 1 is a fraction of the image, and this one leaves \
                     no pixel)"
                } else {
                    ""
                };
                return Err(format!(
                    "{what} {value} ({option}) is outside the image: it must be a fraction \
                     from 0 to 1 or a pixel number from 1 to {size}{hint}"
                ));
            }
            // An end is kept as the pixel after the last.
            Ok(p as u32 + u32::from(end))
        };
        let left = side(
            self.start_column,
            width,
            Bound::Start,
            "start column",
            "+SC, Start_Column, --columns",
        )?;
        let right = side(
            self.end_column,
            width,
            Bound::End,
            "end column",
            "+EC, End_Column, --columns",
        )?;
        let top = side(
            self.start_row,
            height,
            Bound::Start,
            "start row",
            "+SR, Start_Row, --rows",
        )?;
        let bottom = side(
            self.end_row,
            height,
            Bound::End,
            "end row",
            "+ER, End_Row, --rows",
        )?;
        // A start after its end renders nothing, as in POV-Ray.
        Ok(Area {
            left,
            top,
            right: right.max(left),
            bottom: bottom.max(top),
        })
    }
}

/// Reads `START:END` of `povrs render --rows`/`--columns`: either side may be left out
/// (`:0.5`, `10:`), and each is a fraction or a pixel number as POV-Ray reads them.
pub fn parse_range(text: &str) -> Result<(Option<f64>, Option<f64>), String> {
    let (start, end) = text.split_once(':').ok_or_else(|| {
        format!("`{text}`: expected START:END (a fraction from 0 to 1 or a pixel number from 1)")
    })?;
    let num = |s: &str| -> Result<Option<f64>, String> {
        let s = s.trim();
        if s.is_empty() {
            return Ok(None);
        }
        s.parse::<f64>()
            .ok()
            .filter(|v| v.is_finite())
            .map(Some)
            .ok_or_else(|| format!("`{text}`: `{s}` is not a number"))
    };
    Ok((num(start)?, num(end)?))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn area(
        sr: Option<f64>,
        er: Option<f64>,
        sc: Option<f64>,
        ec: Option<f64>,
    ) -> Result<Area, String> {
        Region {
            start_row: sr,
            end_row: er,
            start_column: sc,
            end_column: ec,
        }
        .area(160, 120)
    }

    fn rows(sr: Option<f64>, er: Option<f64>) -> Result<(u32, u32), String> {
        area(sr, er, None, None).map(|a| (a.top, a.bottom))
    }

    #[test]
    fn fractions_and_pixel_numbers() {
        // povray +W160 +H120 +SR0.25 +ER0.5 +SC10 +EC100: rows 31 to 60, columns 10 to 100.
        let a = area(Some(0.25), Some(0.5), Some(10.0), Some(100.0)).unwrap();
        assert_eq!((a.left, a.right, a.top, a.bottom), (9, 100, 30, 60));
        assert_eq!(rows(None, None), Ok((0, 120)));
        // 1 starts at the first pixel; as an end it is the whole side.
        assert_eq!(rows(Some(1.0), Some(1.0)), Ok((0, 120)));
        assert_eq!(rows(Some(0.0), Some(0.999)), Ok((0, 119)));
        assert_eq!(rows(Some(2.0), Some(2.0)), Ok((1, 2)));
        // Pixel numbers are truncated.
        assert_eq!(rows(Some(1.5), Some(1.5)), Ok((0, 1)));
        assert_eq!(rows(Some(120.0), Some(120.5)), Ok((119, 120)));
        assert_eq!(rows(Some(0.5), None), Ok((60, 120)));
    }

    #[test]
    fn fractions_are_single_precision() {
        // 0.35 as a float is just under 0.35: POV-Ray starts 100 rows at row 35 (from 1).
        let r = Region {
            start_row: Some(0.35),
            end_row: Some(0.7),
            ..Default::default()
        };
        let a = r.area(100, 100).unwrap();
        assert_eq!((a.top, a.bottom), (34, 69));
        let r = Region {
            start_row: Some(0.29),
            ..Default::default()
        };
        assert_eq!(r.area(100, 100).unwrap().top, 28);
    }

    #[test]
    fn outside_the_image_is_refused() {
        for (sr, er) in [
            (Some(-5.0), None),
            (Some(-0.5), None),
            (Some(121.0), None),
            (Some(160.0), None),
            (None, Some(121.0)),
            (None, Some(-5.0)),
            (None, Some(0.0)),
            (None, Some(0.001)),
            (Some(f64::NAN), None),
        ] {
            let e = rows(sr, er).unwrap_err();
            assert!(e.contains("row") && e.contains("from 1 to 120"), "{e}");
        }
        let e = area(None, None, Some(161.0), None).unwrap_err();
        assert!(e.contains("start column") && e.contains("+SC"), "{e}");
        let e = area(None, None, None, Some(0.0)).unwrap_err();
        assert!(e.contains("fraction of the image"), "{e}");
    }

    #[test]
    fn a_start_after_its_end_renders_nothing() {
        let a = area(Some(50.0), Some(40.0), None, None).unwrap();
        assert!(a.is_empty());
        assert!(a.blocks(32).is_empty());
    }

    #[test]
    fn blocks_start_at_the_corner_and_shrink_to_the_longer_side() {
        let a = Area {
            left: 9,
            top: 30,
            right: 100,
            bottom: 60,
        };
        let b = a.blocks(32);
        assert_eq!(b.len(), 3);
        assert_eq!(
            (b[0].left, b[0].top, b[0].width, b[0].height),
            (9, 30, 32, 30)
        );
        assert_eq!((b[2].left, b[2].width), (73, 27));
        let small = Area {
            left: 5,
            top: 7,
            right: 25,
            bottom: 17,
        };
        let b = small.blocks(32);
        assert_eq!(b.len(), 1);
        assert_eq!((b[0].width, b[0].height), (20, 10));
        let column = Area {
            left: 3,
            top: 0,
            right: 4,
            bottom: 70,
        };
        let b = column.blocks(32);
        assert_eq!(b.len(), 3);
        assert_eq!((b[0].width, b[0].height, b[2].top), (1, 32, 64));
        // The whole image: the image's blocks.
        assert_eq!(
            Area::whole(70, 33).blocks(32),
            super::super::sampling::blocks(70, 33, 32)
        );
    }

    #[test]
    fn ranges() {
        assert_eq!(parse_range("0.25:0.5"), Ok((Some(0.25), Some(0.5))));
        assert_eq!(parse_range("10:"), Ok((Some(10.0), None)));
        assert_eq!(parse_range(":100"), Ok((None, Some(100.0))));
        for bad in ["10", "a:1", "1:b", "1:inf"] {
            assert!(parse_range(bad).is_err(), "{bad}");
        }
    }
}
