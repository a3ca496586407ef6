//! Tokeniser for POV-Ray's scene description language: a byte-level reader of each
//! token (every token starts with an ASCII character), with nom combinators for the
//! rarer parts (block comments, string bodies).
//!
//! The lexer is pulled one token at a time by the parser, so a large file is never turned
//! into a token vector, and a later `#include` can push a second lexer on a stack.

use nom::{IResult, Parser, bytes::complete::take_until};
use rayon::prelude::*;

use super::token::{Span, Token, TokenKind};

/// Where POV-Ray accepts characters outside ASCII, for messages.
pub const NON_ASCII_RULE: &str = "outside comments and strings only ASCII is allowed";

/// Why the lexer could not produce a token.
#[derive(Debug, Clone, PartialEq)]
pub struct LexError {
    /// Where the problem starts.
    pub span: Span,
    /// What went wrong, for the user.
    pub message: String,
}

/// A pull tokeniser over one source text.
#[derive(Debug, Clone)]
pub struct Lexer<'a> {
    src: &'a str,
    pos: usize,
    file: super::token::FileId,
}

/// A string literal body between double quotes (backslash escapes kept verbatim).
fn string_body(i: &str) -> IResult<&str, &str> {
    let mut end = 0;
    let bytes = i.as_bytes();
    while end < bytes.len() {
        match bytes[end] {
            b'"' => return Ok((&i[end..], &i[..end])),
            b'\\' if end + 1 < bytes.len() => end += 2,
            b'\n' => break,
            _ => end += 1,
        }
    }
    Err(nom::Err::Error(nom::error::Error::new(
        i,
        nom::error::ErrorKind::Char,
    )))
}

impl<'a> Lexer<'a> {
    /// Starts tokenising `src` at its beginning.
    pub fn new(src: &'a str) -> Self {
        Lexer::in_file(src, 0)
    }

    /// Starts tokenising `src`, source text number `file` of the parse, at its beginning.
    pub fn in_file(src: &'a str, file: super::token::FileId) -> Self {
        Lexer { src, pos: 0, file }
    }

    /// The source text this lexer reads, as a file id.
    pub fn file(&self) -> super::token::FileId {
        self.file
    }

    /// The read position (a byte offset).
    pub fn pos(&self) -> usize {
        self.pos
    }

    fn span(&self, start: usize, end: usize) -> Span {
        Span::in_file(self.file, start, end)
    }

    /// The whole source text this lexer reads.
    pub fn source(&self) -> &'a str {
        self.src
    }

    /// Moves the read position to byte `pos` (the start of a token read before).
    pub fn set_pos(&mut self, pos: usize) {
        self.pos = pos;
    }

    /// Fast path for the bulk data of meshes: reads `<a, b, c>` made of three plain
    /// numeric literals (optionally signed) at the current position, if that is what is
    /// there and no operator follows; otherwise leaves the position unchanged and returns
    /// `None`, and the caller parses the text as a general expression.
    pub fn try_number_vector3(&mut self) -> Option<([f64; 3], Span)> {
        self.try_data_vector(false)
    }

    /// [`Lexer::try_number_vector3`], optionally preceded by one `,` (the separator of the
    /// previous item in a mesh data list).
    pub fn try_data_vector(&mut self, leading_comma: bool) -> Option<([f64; 3], Span)> {
        let (v, start, end) = plain_vector(self.src.as_bytes(), self.pos, leading_comma)?;
        self.pos = end;
        Some((v, self.span(start, end)))
    }

    /// The `count` items of a mesh data list at once, each turned into a `T` by `convert`,
    /// when every one is what [`Lexer::try_data_vector`] reads and nothing else comes
    /// before the list's `}` but white space and a trailing comma: the text up to the `}`
    /// is split at item boundaries, the items of each piece are counted (one `<` each) and
    /// the pieces are read in parallel straight into their places in the result. Positions
    /// the lexer after the last item, as `count` calls of [`Lexer::try_data_vector`] would.
    /// `None` (the lexer unmoved) when the list is short, holds anything else, has another
    /// count, or `convert` refuses an item: the item-by-item path then reads it and
    /// reports what is wrong.
    pub fn try_data_block<T: Copy + Default + Send>(
        &mut self,
        count: usize,
        convert: impl Fn([f64; 3]) -> Option<T> + Sync,
    ) -> Option<Vec<T>> {
        if count < BLOCK_ITEMS {
            return None;
        }
        let b = self.src.as_bytes();
        let start = self.pos;
        let close = start + b[start..].iter().position(|&c| c == b'}')?;
        let region = &b[start..close];
        let plain = |c: &u8| {
            matches!(
                c,
                b'0'..=b'9' | b'.' | b'e' | b'E' | b'+' | b'-' | b'<' | b'>' | b','
            ) || c.is_ascii_whitespace()
        };
        if !region
            .par_chunks(1 << 16)
            .all(|chunk| chunk.iter().all(plain))
        {
            return None;
        }
        // Piece boundaries: just after a `>`, so that every piece but the first starts with
        // the `,` separating it from the previous item.
        let pieces = 4 * rayon::current_num_threads().max(1);
        let mut bounds = vec![start];
        for k in 1..pieces {
            let nominal = (start + region.len() * k / pieces).max(*bounds.last()?);
            match b[nominal..close].iter().position(|&c| c == b'>') {
                Some(off) => bounds.push(nominal + off + 1),
                None => break,
            }
        }
        bounds.push(close);
        bounds.dedup();
        let counts: Vec<usize> = bounds
            .par_windows(2)
            .map(|w| b[w[0]..w[1]].iter().filter(|&&c| c == b'<').count())
            .collect();
        if counts.iter().sum::<usize>() != count {
            return None;
        }
        let mut out = vec![T::default(); count];
        let mut slices = Vec::with_capacity(counts.len());
        let mut rest = out.as_mut_slice();
        for &c in &counts {
            let (piece, tail) = rest.split_at_mut(c);
            slices.push(piece);
            rest = tail;
        }
        let last = counts.len() - 1;
        // Each piece: its items, then nothing but white space (and, for the last piece, a
        // comma); the end of its last item.
        let ends: Option<Vec<usize>> = slices
            .into_par_iter()
            .zip(bounds.par_windows(2))
            .enumerate()
            .map(|(k, (slots, w))| {
                let (mut i, end) = (w[0], w[1]);
                let mut last_item = i;
                for (n, slot) in slots.iter_mut().enumerate() {
                    let (v, _, after) = plain_vector(&b[..end], i, k > 0 || n > 0)?;
                    *slot = convert(v)?;
                    i = after;
                    last_item = after;
                }
                let rest = b[i..end].trim_ascii();
                (rest.is_empty() || (k == last && rest == b",")).then_some(last_item)
            })
            .collect();
        let ends = ends?;
        // After the last item's `>`, as the item-by-item path leaves it.
        self.pos = *ends.iter().rev().find(|&&e| e > start)?;
        Some(out)
    }

    /// Skips white space and comments; `/* */` comments nest, as in POV-Ray.
    #[inline]
    fn skip_trivia(&mut self) -> Result<(), LexError> {
        let bytes = self.src.as_bytes();
        loop {
            // White space is C's isspace: the ASCII white space and vertical tab; other
            // Unicode white space is not, as in POV-Ray.
            while self.pos < bytes.len() && matches!(bytes[self.pos], b' ' | b'\t'..=b'\r') {
                self.pos += 1;
            }
            if bytes.get(self.pos) != Some(&b'/') {
                return Ok(());
            }
            match bytes.get(self.pos + 1) {
                Some(b'/') => {
                    // A `//` comment, up to (not including) the end of the line.
                    self.pos = match bytes[self.pos..].iter().position(|&c| c == b'\n') {
                        Some(n) => self.pos + n,
                        None => bytes.len(),
                    };
                }
                Some(b'*') => self.skip_block_comment()?,
                _ => return Ok(()),
            }
        }
    }

    fn skip_block_comment(&mut self) -> Result<(), LexError> {
        let start = self.pos;
        let mut depth = 0usize;
        loop {
            let rest = &self.src[self.pos..];
            if rest.starts_with("/*") {
                depth += 1;
                self.pos += 2;
                continue;
            }
            if rest.starts_with("*/") {
                depth -= 1;
                self.pos += 2;
                if depth == 0 {
                    return Ok(());
                }
                continue;
            }
            // Jump to the next comment delimiter.
            let next_open: IResult<&str, &str> = take_until("/*").parse(rest);
            let next_close: IResult<&str, &str> = take_until("*/").parse(rest);
            let skip = match (next_open, next_close) {
                (Ok((_, a)), Ok((_, b))) => a.len().min(b.len()),
                (Err(_), Ok((_, b))) => b.len(),
                (Ok((_, a)), Err(_)) => a.len(),
                (Err(_), Err(_)) => {
                    return Err(LexError {
                        span: self.span(start, start + 2),
                        message: "unterminated block comment: `/*` has no matching `*/`".into(),
                    });
                }
            };
            self.pos += skip;
        }
    }

    /// Produces the next token, or `TokenKind::Eof` at the end of the text.
    ///
    /// Reads bytes: every token starts with an ASCII character, and only the messages
    /// about other characters decode one.
    pub fn next_token(&mut self) -> Result<Token<'a>, LexError> {
        self.skip_trivia()?;
        let start = self.pos;
        let bytes = self.src.as_bytes();
        let Some(&b) = bytes.get(start) else {
            return Ok(Token {
                kind: TokenKind::Eof,
                span: self.span(start, start),
            });
        };
        let (len, kind) = match b {
            b'0'..=b'9' => self.number_at(start)?,
            b'.' if bytes.get(start + 1).is_some_and(u8::is_ascii_digit) => {
                self.number_at(start)?
            }
            b'a'..=b'z' | b'A'..=b'Z' | b'_' => {
                let len = ident_len(&bytes[start..]);
                (len, TokenKind::Ident(&self.src[start..start + len]))
            }
            b'#' => {
                // POV-Ray reads the token after `#` (white space and line breaks between
                // are allowed); a `#` before anything but a word stands alone.
                let after = &self.src[start + 1..];
                let ws = match after.as_bytes().first() {
                    Some(c) if c.is_ascii_alphabetic() || *c == b'_' => 0,
                    _ => after.len() - after.trim_start().len(),
                };
                match ident_len(&after.as_bytes()[ws..]) {
                    0 => (1, TokenKind::Punct('#')),
                    n => (1 + ws + n, TokenKind::Directive(&after[ws..ws + n])),
                }
            }
            b'"' => match string_body(&self.src[start + 1..]) {
                Ok((_, body)) => (body.len() + 2, TokenKind::Str(body)),
                Err(_) => {
                    return Err(LexError {
                        span: self.span(start, start + 1),
                        message: "unterminated string: `\"` has no closing quote on this line"
                            .into(),
                    });
                }
            },
            b'<' | b'>' | b'!' if bytes.get(start + 1) == Some(&b'=') => (
                2,
                TokenKind::Op(match b {
                    b'<' => "<=",
                    b'>' => ">=",
                    _ => "!=",
                }),
            ),
            b'{' | b'}' | b'(' | b')' | b'<' | b'>' | b',' | b';' | b'+' | b'-' | b'*' | b'/'
            | b'=' | b'!' | b'?' | b':' | b'.' | b'&' | b'|' | b'[' | b']' => {
                (1, TokenKind::Punct(b as char))
            }
            _ => return Err(self.bad_character(start)),
        };
        self.pos = start + len;
        Ok(Token {
            kind,
            span: self.span(start, start + len),
        })
    }

    /// The number literal at byte `start`: its length and value.
    fn number_at(&self, start: usize) -> Result<(usize, TokenKind<'a>), LexError> {
        let b = &self.src.as_bytes()[start..];
        let digits =
            |from: usize| from + b[from..].iter().take_while(|c| c.is_ascii_digit()).count();
        let int_end = digits(0);
        let mut end = int_end;
        if b.get(end) == Some(&b'.') {
            end = digits(end + 1);
        }
        if matches!(b.get(end), Some(b'e' | b'E')) {
            let mut e = end + 1;
            if matches!(b.get(e), Some(b'+' | b'-')) {
                e += 1;
            }
            let exp_end = digits(e);
            if exp_end > e {
                end = exp_end;
            }
        }
        // Up to 15 digits and nothing else: the integer is exact as a float.
        if end == int_end && int_end <= 15 {
            let v = b[..end]
                .iter()
                .fold(0u64, |acc, &c| acc * 10 + u64::from(c - b'0'));
            return Ok((end, TokenKind::Number(v as f64)));
        }
        let text = &self.src[start..start + end];
        let value: f64 = fast_float2::parse(text).map_err(|_| LexError {
            span: self.span(start, start + text.len()),
            message: format!("`{text}` is not a valid number"),
        })?;
        if !value.is_finite() {
            return Err(LexError {
                span: self.span(start, start + text.len()),
                message: format!("number `{text}` is out of range (the largest is about 1.8e308)"),
            });
        }
        Ok((end, TokenKind::Number(value)))
    }

    /// The error for a character that starts no token, at byte `start`.
    #[cold]
    fn bad_character(&self, start: usize) -> LexError {
        let c = self.src[start..].chars().next().expect("not at the end");
        let span = self.span(start, start + c.len_utf8());
        let message = if c == '\u{FEFF}' {
            "a byte order mark (U+FEFF) is only allowed at the very start of a file".into()
        } else if !c.is_ascii() {
            format!(
                "character `{c}` (U+{:04X}) is not valid here: {NON_ASCII_RULE}",
                c as u32
            )
        } else {
            format!("unexpected character `{}`", c.escape_default())
        };
        LexError { span, message }
    }
}

/// Length of the identifier or keyword at the start of `b` (0: none there): a letter or
/// underscore, then letters, digits and underscores.
#[inline]
fn ident_len(b: &[u8]) -> usize {
    match b.first() {
        Some(c) if c.is_ascii_alphabetic() || *c == b'_' => {
            1 + b[1..]
                .iter()
                .take_while(|c| c.is_ascii_alphanumeric() || **c == b'_')
                .count()
        }
        _ => 0,
    }
}

/// Lists shorter than this are read item by item.
const BLOCK_ITEMS: usize = 4096;

/// A plain `<n, n, n>` (numbers with optional signs, white space between tokens) at byte
/// `i`, optionally after one `,`: the vector, where its `<` is and the end of its `>`.
/// `None` when the text there is anything else, or when an operator follows that would
/// make the vector part of an expression.
fn plain_vector(b: &[u8], i: usize, leading_comma: bool) -> Option<([f64; 3], usize, usize)> {
    let skip_ws = |mut i: usize| {
        while i < b.len() && matches!(b[i], b' ' | b'\t' | b'\n' | b'\r') {
            i += 1;
        }
        i
    };
    let mut i = skip_ws(i);
    if leading_comma && b.get(i) == Some(&b',') {
        i = skip_ws(i + 1);
    }
    let start = i;
    if b.get(i) != Some(&b'<') {
        return None;
    }
    i += 1;
    let mut out = [0.0; 3];
    for (k, slot) in out.iter_mut().enumerate() {
        i = skip_ws(i);
        let negative = match b.get(i) {
            Some(b'-') => {
                i += 1;
                true
            }
            Some(b'+') => {
                i += 1;
                false
            }
            _ => false,
        };
        if !matches!(b.get(i), Some(b'0'..=b'9' | b'.')) {
            return None;
        }
        let (x, len) = fast_float2::parse_partial::<f64, _>(&b[i..]).ok()?;
        i += len;
        // A number glued to a letter (an identifier, `1x`) is not plain data.
        if matches!(b.get(i), Some(c) if c.is_ascii_alphabetic() || *c == b'_') {
            return None;
        }
        *slot = if negative { -x } else { x };
        i = skip_ws(i);
        let want = if k < 2 { b',' } else { b'>' };
        if b.get(i) != Some(&want) {
            return None;
        }
        i += 1;
    }
    let after = skip_ws(i);
    if matches!(b.get(after), Some(b'*' | b'/' | b'+' | b'-' | b'.')) {
        return None;
    }
    Some((out, start, i))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn kinds(src: &str) -> Vec<TokenKind<'_>> {
        let mut lx = Lexer::new(src);
        let mut out = Vec::new();
        loop {
            let t = lx.next_token().unwrap();
            if t.kind == TokenKind::Eof {
                return out;
            }
            out.push(t.kind);
        }
    }

    #[test]
    fn numbers_identifiers_punctuation() {
        assert_eq!(
            kinds("sphere{<1,.5,2.>,1e-3}"),
            vec![
                TokenKind::Ident("sphere"),
                TokenKind::Punct('{'),
                TokenKind::Punct('<'),
                TokenKind::Number(1.0),
                TokenKind::Punct(','),
                TokenKind::Number(0.5),
                TokenKind::Punct(','),
                TokenKind::Number(2.0),
                TokenKind::Punct('>'),
                TokenKind::Punct(','),
                TokenKind::Number(1e-3),
                TokenKind::Punct('}'),
            ]
        );
    }

    #[test]
    fn comments_nest_and_directives() {
        assert_eq!(
            kinds("// a\n/* b /* c */ d */ # declare X_1=2;"),
            vec![
                TokenKind::Directive("declare"),
                TokenKind::Ident("X_1"),
                TokenKind::Punct('='),
                TokenKind::Number(2.0),
                TokenKind::Punct(';'),
            ]
        );
    }

    #[test]
    fn spans_are_byte_offsets() {
        let mut lx = Lexer::new("  rgb 1");
        let t = lx.next_token().unwrap();
        assert_eq!((t.span.start, t.span.end), (2, 5));
        let t = lx.next_token().unwrap();
        assert_eq!((t.span.start, t.span.end), (6, 7));
    }

    #[test]
    fn fast_vector_path() {
        let mut lx = Lexer::new(" < 1, -2.5e1 ,.5> , <3,4,5>*2 <a,1,2>");
        let (v, span) = lx.try_number_vector3().unwrap();
        assert_eq!(v, [1.0, -25.0, 0.5]);
        assert_eq!((span.start, span.end), (1, 17));
        assert_eq!(lx.next_token().unwrap().kind, TokenKind::Punct(','));
        // Followed by an operator: not taken, position unchanged.
        assert_eq!(lx.try_number_vector3(), None);
        assert_eq!(lx.next_token().unwrap().kind, TokenKind::Punct('<'));
        // Identifiers inside: not taken.
        let mut lx = Lexer::new("<a,1,2>");
        assert_eq!(lx.try_number_vector3(), None);
        let mut lx = Lexer::new("<1,2>");
        assert_eq!(lx.try_number_vector3(), None);
    }

    #[test]
    fn unterminated_comment_is_an_error() {
        let mut lx = Lexer::new("x /* never closed");
        lx.next_token().unwrap();
        let e = lx.next_token().unwrap_err();
        assert_eq!(e.span.start, 2);
        assert!(e.message.contains("unterminated"));
    }

    #[test]
    fn strings_and_bad_characters() {
        assert_eq!(kinds("\"map.gif\""), vec![TokenKind::Str("map.gif")]);
        let mut lx = Lexer::new("  @");
        assert_eq!(lx.next_token().unwrap_err().span.start, 2);
    }
}
