//! `text { ttf "font.ttf" "string" thickness, <offset> }`, as POV-Ray's
//! `Parser::Parse_TrueType` reads it; the string is decoded as its `Parse_String` does
//! for the `charset` in effect.

use super::*;
use crate::sdl::ast::TextNode;

/// The characters of `s` as POV-Ray 3.7 hands a string to its text object: with
/// `charset ascii` every byte above 127 becomes a space (a character of several UTF-8
/// bytes becomes as many spaces), with `utf8` each character is its code point kept to
/// 16 bits (POV-Ray's `UCS2`).
pub(crate) fn decode_string(s: &str, utf8: bool) -> Vec<u32> {
    if utf8 {
        s.chars().map(|c| u32::from(c) & 0xffff).collect()
    } else {
        s.bytes()
            .map(|b| {
                if b > 127 {
                    u32::from(b' ')
                } else {
                    u32::from(b)
                }
            })
            .collect()
    }
}

impl<'a> Parser<'a> {
    /// `text { ttf "font" [,] "string" [,] thickness [,] <offset> modifiers… }`.
    pub(super) fn parse_text(&mut self) -> PResult<ObjectNode> {
        self.expect_punct('{', "after `text`")?;
        let t = self.next()?;
        match t.kind {
            TokenKind::Ident("ttf") => {}
            TokenKind::Ident("internal") => {
                return Err(self.error(
                    t.span,
                    "POV-Ray's built-in fonts (`internal`) are not supported; name a font file with `ttf`",
                    "not supported",
                ));
            }
            _ => return Err(self.expected(t, "ttf")),
        }
        let (font, font_span) = self.parse_string_spanned()?;
        self.eat_punct(',')?;
        let string = self.parse_string()?;
        self.eat_punct(',')?;
        let thickness = self.parse_float()?;
        self.eat_punct(',')?;
        let offset = self.parse_vector()?;
        let node = TextNode {
            font,
            font_span,
            chars: decode_string(&string, self.utf8_strings),
            utf8: self.utf8_strings,
            thickness,
            offset,
        };
        self.finish_shape(ShapeNode::Text(std::sync::Arc::new(node)), "text")
    }
}

#[cfg(test)]
mod tests {
    use super::decode_string;

    #[test]
    fn ascii_strings_turn_high_bytes_into_spaces() {
        assert_eq!(decode_string("aé", false), vec![97, 32, 32]);
        assert_eq!(decode_string("aé", true), vec![97, 0xe9]);
    }
}
