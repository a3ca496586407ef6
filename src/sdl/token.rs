//! Tokens of the scene language and the byte spans that locate them in the source.

/// Which source text a span is in: an index into the parse's
/// [`SourceMap`](super::source::SourceMap); 0 is the scene file itself.
pub type FileId = u32;

/// A half-open byte range `start..end` in one source text, and which text.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct Span {
    /// First byte.
    pub start: usize,
    /// One past the last byte.
    pub end: usize,
    /// The source text (0: the scene file).
    pub file: FileId,
}

impl Span {
    /// A span from `start` to `end` (bytes) of the scene file itself.
    pub fn new(start: usize, end: usize) -> Self {
        Span {
            start,
            end,
            file: 0,
        }
    }

    /// A span from `start` to `end` (bytes) of source text `file`.
    pub fn in_file(file: FileId, start: usize, end: usize) -> Self {
        Span { start, end, file }
    }

    /// The smallest span covering both; a span of another file than `self` leaves `self`
    /// as it is (a statement that ends in a macro body is located at its start).
    pub fn to(self, other: Span) -> Span {
        if other.file != self.file {
            return self;
        }
        Span::in_file(
            self.file,
            self.start.min(other.start),
            self.end.max(other.end),
        )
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
    /// A two-character operator: `<=`, `>=` or `!=`.
    Op(&'static str),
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
    /// Whether this is the punctuation character `c` (what most tests of a token ask).
    #[inline]
    pub fn is_punct(&self, c: char) -> bool {
        matches!(self, TokenKind::Punct(p) if *p == c)
    }

    /// How the token reads in a message: ``found `foo` ``.
    pub fn describe(&self) -> String {
        match self {
            TokenKind::Number(v) => format!("number `{v}`"),
            TokenKind::Ident(s) => format!("`{s}`"),
            TokenKind::Directive(s) => format!("`#{s}`"),
            TokenKind::Str(s) => format!("string \"{s}\""),
            TokenKind::Punct(c) => format!("`{c}`"),
            TokenKind::Op(o) => format!("`{o}`"),
            TokenKind::Eof => "end of file".to_string(),
        }
    }
}
