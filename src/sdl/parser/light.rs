//! `light_source { }`.

use super::*;

impl<'a> Parser<'a> {
    pub(super) fn parse_light(&mut self) -> PResult<LightSourceNode> {
        self.expect_punct('{', "after `light_source`")?;
        let mut light = match self.leading_identifier(|v| matches!(v, Value::Light(_)))? {
            Some(Value::Light(l)) => l,
            _ => {
                let location = self.parse_vector()?;
                self.eat_punct(',')?;
                // POV-Ray reads the colour right after the location; any colour
                // expression (`1`, `<1, 0.5, 0>`, `White * 2`) is one.
                let colour = match self.peek()?.kind {
                    TokenKind::Number(_) | TokenKind::Punct('<' | '(' | '-' | '+') => {
                        self.parse_colour()?
                    }
                    _ => ColourValue::rgb(1.0, 1.0, 1.0),
                };
                LightSourceNode {
                    location,
                    colour,
                    fade_distance: None,
                    fade_power: None,
                    shadowless: false,
                    transforms: Vec::new(),
                }
            }
        };
        loop {
            let Some(word) = self.peek_ident()? else {
                self.close_or_expected("light_source", || expected(Role::LightItem))?;
                return Ok(light);
            };
            match word {
                w if COLOUR_WORDS.contains(&w) || self.is_numeric_symbol(w) => {
                    light.colour = self.parse_colour()?
                }
                "fade_distance" => {
                    self.next()?;
                    light.fade_distance = Some(self.parse_float()?);
                }
                "fade_power" => {
                    self.next()?;
                    light.fade_power = Some(self.parse_float()?);
                }
                "shadowless" => {
                    self.next()?;
                    light.shadowless = true;
                }
                w => match self.parse_transform(w)? {
                    Some(op) => light.transforms.push(op),
                    None => {
                        let t = *self.peek()?;
                        return Err(
                            self.expected(t, &format!("{} or `}}`", expected(Role::LightItem)))
                        );
                    }
                },
            }
        }
    }
}
