//! Colours in all of POV-Ray's forms.

use super::*;

impl<'a> Parser<'a> {
    /// A colour in any of POV-Ray's forms: `color`/`colour` (optional), then `rgb`, `rgbf`,
    /// `rgbt`, `rgbft` with a vector or float, or an expression (declared colour, vector,
    /// float), followed by any number of `red`/`green`/`blue`/`filter`/`transmit` F.
    pub(super) fn parse_colour(&mut self) -> PResult<ColourValue> {
        let start = self.peek()?.span;
        if matches!(self.peek_ident()?, Some("color" | "colour")) {
            self.next()?;
        }
        let mut colour = ColourValue::default();
        let mut any = false;
        loop {
            let word = self.peek_ident()?;
            match word {
                Some(kw @ ("rgb" | "rgbf" | "rgbt" | "rgbft")) => {
                    // A second `rgb…` starts the next colour (POV-Ray's `Parse_Colour`).
                    if any {
                        break;
                    }
                    let kw_tok = self.next()?;
                    let v_start = self.peek()?.span;
                    let v = self.parse_expr()?;
                    let want = match kw {
                        "rgb" => 3,
                        "rgbft" => 5,
                        _ => 4,
                    };
                    // POV-Ray promotes a shorter vector to the keyword's size, the missing
                    // components 0 (`rgb <1, 0.5>` is `rgb <1, 0.5, 0>`).
                    if v.n > want {
                        return Err(self.error(
                            v_start.to(self.last_span),
                            format!(
                                "`{kw}` needs a {want}-component vector or a float, found {}",
                                v.kind_name()
                            ),
                            format!("expected <{want} components>"),
                        ));
                    }
                    let c = match v.n {
                        1 => [v.v[0]; 5],
                        n => {
                            let mut c = [0.0; 5];
                            c[..n].copy_from_slice(&v.v[..n]);
                            c
                        }
                    };
                    let mut out = [c[0], c[1], c[2], 0.0, 0.0];
                    match kw {
                        "rgbf" => out[3] = c[3],
                        "rgbt" => out[4] = c[3],
                        "rgbft" => {
                            out[3] = c[3];
                            out[4] = c[4];
                        }
                        _ => {}
                    }
                    let _ = kw_tok;
                    colour = ColourValue(out);
                }
                Some(ch @ ("red" | "green" | "blue" | "filter" | "transmit")) => {
                    self.next()?;
                    let x = self.parse_float()?;
                    let i = ["red", "green", "blue", "filter", "transmit"]
                        .iter()
                        .position(|c| *c == ch)
                        .expect("listed");
                    colour.0[i] = x;
                }
                _ => {
                    if any {
                        break;
                    }
                    let t = *self.peek()?;
                    let starts_expr = match t.kind {
                        TokenKind::Number(_) => true,
                        TokenKind::Punct('<' | '(' | '-' | '+') => true,
                        TokenKind::Ident(w) => self.is_numeric_symbol(w) || w == "pi",
                        _ => false,
                    };
                    if !starts_expr {
                        return Err(self.expected(
                            t,
                            "a colour (rgb <r,g,b>, color red R ..., a declared colour)",
                        ));
                    }
                    let v = self.parse_expr()?;
                    if v.n == 2 {
                        return Err(self.error(
                            start.to(self.last_span),
                            "expected a colour, found a 2-D vector",
                            "expected a colour",
                        ));
                    }
                    colour = v.as_colour();
                }
            }
            any = true;
        }
        Ok(colour)
    }

    /// `ambient`/`emission` take a colour or a float (grey); only red, green, blue are kept.
    pub(super) fn parse_rgb_or_float(&mut self) -> PResult<[f64; 3]> {
        let c = match self.peek_ident()? {
            Some(w) if COLOUR_WORDS.contains(&w) => self.parse_colour()?,
            _ => {
                let start = self.peek()?.span;
                let v = self.parse_expr()?;
                if v.n == 2 {
                    return Err(self.error(
                        start.to(self.last_span),
                        "expected a float or colour, found a 2-D vector",
                        "expected a colour",
                    ));
                }
                v.as_colour()
            }
        };
        Ok([c.0[0], c.0[1], c.0[2]])
    }
}
