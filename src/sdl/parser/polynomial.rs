//! The polynomial shapes' parameters (`torus`, `quadric`, `poly`, `cubic`, `quartic`,
//! `polynomial`), as POV-Ray's `Parse_Torus`, `Parse_Quadric`, `Parse_Poly` and
//! `Parse_Polynom` read them.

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
                let order = self.parse_order(word)?;
                self.eat_punct(',')?;
                if word == "polynomial" {
                    self.parse_polynomial_terms(order)?
                } else {
                    self.parse_poly(order, word)?
                }
            }
        };
        self.finish_shape(shape, word)
    }

    /// The order of a `poly` or `polynomial`: POV-Ray truncates it to an integer before
    /// checking that it is 2 to [`MAX_ORDER`].
    fn parse_order(&mut self, word: &str) -> PResult<usize> {
        let start = self.peek()?.span;
        let order = self.parse_float()?;
        let span = start.to(self.last_span);
        let order = order.trunc();
        if !(2.0..=MAX_ORDER as f64).contains(&order) {
            return Err(self.error(
                span,
                format!("the order of a {word} must be 2 to {MAX_ORDER}, not {order}"),
                "order out of range",
            ));
        }
        Ok(order as usize)
    }

    /// `xyz(i, j, k): c, …` (POV-Ray `Parse_Polynom`): the coefficient of `xⁱ yʲ zᵏ`, the
    /// terms in any order, a term written twice keeping its last value, the others 0; a
    /// term of degree above `order` is an error.
    fn parse_polynomial_terms(&mut self, order: usize) -> PResult<ShapeNode> {
        let mut coeffs = vec![0.0; term_count(order)];
        while self.peek_ident()? == Some("xyz") {
            let start = self.next()?.span;
            self.expect_punct('(', "after `xyz`")?;
            let mut power = [0.0; 3];
            for (k, p) in power.iter_mut().enumerate() {
                if k > 0 {
                    self.eat_punct(',')?;
                }
                *p = self.parse_float()?;
            }
            self.expect_punct(')', "to close the powers of `xyz(`")?;
            let span = start.to(self.last_span);
            self.expect_punct(':', "between a term `xyz(i, j, k)` and its coefficient")?;
            let value = self.parse_float()?;
            // POV-Ray converts each power to an unsigned integer (truncating).
            let [i, j, k] = power.map(|p| p.trunc());
            if i < 0.0 || j < 0.0 || k < 0.0 || i + j + k > order as f64 {
                return Err(self.error(
                    span,
                    format!(
                        "the term xyz({i}, {j}, {k}) is not one of a polynomial of order {order}: \
                         the powers must be whole numbers from 0 with a sum of at most {order}"
                    ),
                    "term out of range",
                ));
            }
            coeffs[term_index(order, i as usize, j as usize, k as usize)] = value;
            self.eat_punct(',')?;
        }
        Ok(ShapeNode::Poly { order, coeffs })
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

/// Where the coefficient of `xⁱ yʲ zᵏ` stands in POV-Ray's term order (`Poly::Set_Coeff`):
/// with `a = n − i`, `b = a − j`, `c = b − k`, the tetrahedral number of `a`, then the
/// triangular number of `b`, then `c`: `C(a+2, 3) + C(b+1, 2) + c`.
fn term_index(order: usize, i: usize, j: usize, k: usize) -> usize {
    let a = order - i;
    let b = a - j;
    let c = b - k;
    (a + 2) * (a + 1) * a / 6 + (b + 1) * b / 2 + c
}

#[cfg(test)]
mod tests {
    use super::term_index;
    use crate::scene::shape::poly::term_count;

    #[test]
    fn terms_in_povray_order() {
        // Order 2: x², xy, xz, x, y², yz, y, z², z, 1.
        let order2 = [
            (2, 0, 0),
            (1, 1, 0),
            (1, 0, 1),
            (1, 0, 0),
            (0, 2, 0),
            (0, 1, 1),
            (0, 1, 0),
            (0, 0, 2),
            (0, 0, 1),
            (0, 0, 0),
        ];
        for (n, &(i, j, k)) in order2.iter().enumerate() {
            assert_eq!(term_index(2, i, j, k), n);
        }
        assert_eq!(term_index(5, 0, 0, 0), term_count(5) - 1);
        assert_eq!(term_index(5, 5, 0, 0), 0);
    }
}
