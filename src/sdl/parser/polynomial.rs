//! The polynomial shapes' parameters (`torus`, `quadric`, `poly`, `cubic`, `quartic`), as
//! POV-Ray's `Parse_Torus`, `Parse_Quadric` and `Parse_Poly` read them.

use super::*;
use crate::scene::polysolve::MAX_ORDER;
use crate::scene::shape::poly::term_count;

impl<'a> Parser<'a> {
    /// `torus`, `quadric`, `poly`, `cubic` or `quartic { … }`, `word` being the keyword
    /// already read.
    pub(super) fn parse_polynomial_shape(&mut self, word: &str) -> PResult<ObjectNode> {
        self.expect_punct_with('{', || format!("after `{word}`"))?;
        let shape = match word {
            "torus" => self.parse_torus()?,
            "quadric" => self.parse_quadric()?,
            "cubic" => self.parse_poly(3, word)?,
            "quartic" => self.parse_poly(4, word)?,
            _ => {
                let start = self.peek()?.span;
                let order = self.parse_float()?;
                let span = start.to(self.last_span);
                // POV-Ray truncates the order to an integer before checking its range.
                let order = order.trunc();
                if !(2.0..=MAX_ORDER as f64).contains(&order) {
                    return Err(self.error(
                        span,
                        format!("the order of a poly must be 2 to {MAX_ORDER}, not {order}"),
                        "order out of range",
                    ));
                }
                self.eat_punct(',')?;
                self.parse_poly(order as usize, word)?
            }
        };
        self.finish_shape(shape, word)
    }

    /// `major, minor` (POV-Ray `Parse_Torus`, which takes any radii).
    fn parse_torus(&mut self) -> PResult<ShapeNode> {
        let major = self.parse_float()?;
        self.eat_punct(',')?;
        let minor = self.parse_float()?;
        Ok(ShapeNode::Torus { major, minor })
    }

    /// `<A, E, H>, <B, C, F>, <D, G, I>, J` (POV-Ray `Parse_Quadric`).
    fn parse_quadric(&mut self) -> PResult<ShapeNode> {
        let square = self.parse_vector()?;
        self.eat_punct(',')?;
        let mixed = self.parse_vector()?;
        self.eat_punct(',')?;
        let linear = self.parse_vector()?;
        self.eat_punct(',')?;
        let constant = self.parse_float()?;
        Ok(ShapeNode::Quadric {
            square,
            mixed,
            linear,
            constant,
        })
    }

    /// `<c₀, c₁, …>` with exactly as many coefficients as a polynomial of degree `order`
    /// has terms, commas optional (POV-Ray `Parse_Coeffs`); a wrong count is an error.
    fn parse_poly(&mut self, order: usize, word: &str) -> PResult<ShapeNode> {
        let open =
            self.expect_punct_with('<', || format!("before the coefficients of `{word}`"))?;
        let want = term_count(order);
        let mut coeffs = Vec::with_capacity(want);
        loop {
            if self.peek()?.kind.is_punct('>') && !coeffs.is_empty() {
                self.next()?;
                break;
            }
            coeffs.push(self.parse_float_in_vector()?);
            self.eat_punct(',')?;
        }
        if coeffs.len() != want {
            return Err(self.error(
                open.to(self.last_span),
                format!(
                    "a `{word}` of order {order} takes {want} coefficients, this one has {}",
                    coeffs.len()
                ),
                format!("{} coefficients", coeffs.len()),
            ));
        }
        Ok(ShapeNode::Poly { order, coeffs })
    }
}
