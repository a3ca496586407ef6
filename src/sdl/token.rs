//! Tokens of the scene language and the byte spans that locate them in the source.

/// A half-open byte range `start..end` in one source text.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct Span {
    /// First byte.
    pub start: usize,
    /// One past the last byte.
    pub end: usize,
}

impl Span {
    /// A span from `start` to `end` (bytes).
    pub fn new(start: usize, end: usize) -> Self {
        Span { start, end }
    }

    /// The smallest span covering both.
    pub fn to(self, other: Span) -> Span {
        Span::new(self.start.min(other.start), self.end.max(other.end))
    }
}

/// What a token is.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum TokenKind<'a> {
    /// A numeric literal (POV-Ray numbers are all floats).
    Number(f64),
    /// A keyword or a user identifier.
    Ident(&'a str),
    /// `#word`: a directive such as `#declare` or `#version`.
    Directive(&'a str),
    /// A string literal, without its quotes.
    Str(&'a str),
    /// One punctuation character.
    Punct(char),
    /// End of the text.
    Eof,
}

/// A token with its location.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Token<'a> {
    /// What was read.
    pub kind: TokenKind<'a>,
    /// Where it was read.
    pub span: Span,
}

impl TokenKind<'_> {
    /// How the token reads in a message: ``found `foo` ``.
    pub fn describe(&self) -> String {
        match self {
            TokenKind::Number(v) => format!("number `{v}`"),
            TokenKind::Ident(s) => format!("`{s}`"),
            TokenKind::Directive(s) => format!("`#{s}`"),
            TokenKind::Str(s) => format!("string \"{s}\""),
            TokenKind::Punct(c) => format!("`{c}`"),
            TokenKind::Eof => "end of file".to_string(),
        }
    }
}
