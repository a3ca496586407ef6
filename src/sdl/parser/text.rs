//! `text { ttf "font.ttf" | internal N  "string" thickness, <offset> }`, as POV-Ray's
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

/// The font file behind POV-Ray's built-in font `internal n`: POV-Ray 3.7 compiles four
/// of the fonts its include folder ships into its binary and picks one by number
/// (`IMemStream::IMemStream(font_id)` in `base/fileinputoutput.cpp`): 1 `timrom`,
/// 2 `cyrvetic`, 3 `crystal`, any other number `povlogo`.
pub(crate) fn builtin_font(n: i32) -> &'static str {
    match n {
        1 => "timrom.ttf",
        2 => "cyrvetic.ttf",
        3 => "crystal.ttf",
        _ => "povlogo.ttf",
    }
}

impl<'a> Parser<'a> {
    /// `text { ttf "font" | internal N [,] "string" [,] thickness [,] <offset> modifiers… }`.
    pub(super) fn parse_text(&mut self) -> PResult<ObjectNode> {
        self.expect_punct('{', "after `text`")?;
        let t = self.next()?;
        let (font, font_span, builtin) = match t.kind {
            TokenKind::Ident("ttf") => {
                let (font, span) = self.parse_string_spanned()?;
                (font, span, None)
            }
            TokenKind::Ident("internal") => {
                let start = self.peek()?.span;
                let n = self.parse_float()? as i32;
                let span = start.to(self.last_span);
                (builtin_font(n).to_string(), span, Some(n))
            }
            _ => return Err(self.expected(t, "ttf or internal")),
        };
        self.eat_punct(',')?;
        let string = self.parse_string()?;
        self.eat_punct(',')?;
        let thickness = self.parse_float()?;
        self.eat_punct(',')?;
        let offset = self.parse_vector()?;
        let node = TextNode {
            font,
            font_span,
            builtin,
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
