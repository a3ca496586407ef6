//! Located error messages for scene files, rendered by miette with the offending line
//! underlined.

use std::fmt;
use std::sync::Arc;

use miette::{LabeledSpan, NamedSource, SourceSpan};

use super::token::Span;

/// One source text with its display name, shared by every diagnostic about it.
#[derive(Debug, Clone)]
pub struct SourceFile {
    /// Name shown in messages (usually the path as given by the user).
    pub name: String,
    /// The whole text.
    pub text: Arc<String>,
    /// Whether the file was not UTF-8 and was read as Latin-1 (one character per byte).
    pub latin1: bool,
    /// The encoding the file's first bytes announce when POV-Ray cannot read it
    /// (`"UTF-16 little-endian"`, …): the lexer refuses such a file at 1:1, saying so.
    pub foreign_encoding: Option<&'static str>,
}

impl SourceFile {
    /// Wraps a text and its name.
    pub fn new(name: impl Into<String>, text: impl Into<String>) -> Self {
        SourceFile {
            name: name.into(),
            text: Arc::new(text.into()),
            latin1: false,
            foreign_encoding: None,
        }
    }

    /// Decodes a file's bytes: UTF-8 when they are valid UTF-8, otherwise Latin-1 (each
    /// byte is the character of the same code), as POV-Ray files often are. Either way
    /// only comments and strings may hold characters outside ASCII; the lexer reports
    /// them elsewhere, as a byte when the file was read as Latin-1.
    ///
    /// A UTF-8 byte order mark at the start is dropped, as POV-Ray skips it, so that
    /// columns count from after it. A UTF-16 or UTF-32 mark is kept and noted in
    /// [`SourceFile::foreign_encoding`]: POV-Ray refuses such files too.
    pub fn from_bytes(name: impl Into<String>, mut bytes: Vec<u8>) -> Self {
        let foreign_encoding = match bytes.as_slice() {
            [0xFF, 0xFE, 0, 0, ..] => Some("UTF-32 little-endian"),
            [0, 0, 0xFE, 0xFF, ..] => Some("UTF-32 big-endian"),
            [0xFF, 0xFE, ..] => Some("UTF-16 little-endian"),
            [0xFE, 0xFF, ..] => Some("UTF-16 big-endian"),
            _ => None,
        };
        if bytes.starts_with(&[0xEF, 0xBB, 0xBF]) {
            bytes.drain(..3);
        }
        let mut file = SourceFile::decode(name, bytes);
        file.foreign_encoding = foreign_encoding;
        file
    }

    fn decode(name: impl Into<String>, bytes: Vec<u8>) -> Self {
        match String::from_utf8(bytes) {
            Ok(text) => SourceFile::new(name, text),
            Err(e) => {
                let text: String = e.into_bytes().iter().map(|&b| b as char).collect();
                SourceFile {
                    latin1: true,
                    ..SourceFile::new(name, text)
                }
            }
        }
    }

    /// 1-based line and column (in characters) of a byte offset.
    pub fn line_col(&self, offset: usize) -> (usize, usize) {
        let offset = offset.min(self.text.len());
        let before = &self.text[..offset];
        let line = before.matches('\n').count() + 1;
        let line_start = before.rfind('\n').map_or(0, |i| i + 1);
        let col = before[line_start..].chars().count() + 1;
        (line, col)
    }
}

/// What a span is looked up in to find its text: one file (every span is in it), or the
/// source texts of a parse indexed by file id.
pub trait Locate {
    /// The source text `span` is in.
    fn file_for(&self, span: Span) -> &SourceFile;
}

impl Locate for SourceFile {
    fn file_for(&self, _span: Span) -> &SourceFile {
        self
    }
}

impl Locate for Vec<SourceFile> {
    fn file_for(&self, span: Span) -> &SourceFile {
        self.as_slice().file_for(span)
    }
}

impl Locate for [SourceFile] {
    fn file_for(&self, span: Span) -> &SourceFile {
        self.get(span.file as usize).unwrap_or(&self[0])
    }
}

/// An error in a scene file: where it is, what was found and what was expected.
#[derive(Debug, miette::Diagnostic)]
pub struct SyntaxError {
    /// What is wrong, in one sentence (found … / expected …).
    pub message: String,
    /// Display name of the file.
    pub file: String,
    /// 1-based line of the start of the offending text.
    pub line: usize,
    /// 1-based column of the start of the offending text.
    pub column: usize,
    /// The file, for the snippet.
    #[source_code]
    pub src: NamedSource<Arc<String>>,
    /// The offending text.
    #[label("{label}")]
    pub span: SourceSpan,
    /// Short text under the underline.
    pub label: String,
    /// Other places worth pointing at (where a count was declared, ...).
    #[label(collection)]
    pub related: Vec<LabeledSpan>,
    /// Optional hint.
    #[help]
    pub help: Option<String>,
    /// Further independent errors found after this one (the parser recovers at
    /// statement boundaries); shown after it.
    #[related]
    pub others: Vec<SyntaxError>,
    /// Which source text of the parse the error is in (0: the scene file).
    pub file_id: u32,
    /// The include files and macro calls that led to the error, innermost first ("in
    /// macro `Ball` called at scene.pov:12:3").
    pub chain: Vec<String>,
    /// Whether the error happened while a directive was carried out (the parser does
    /// not try to go on after it).
    pub in_directive: bool,
}

impl SyntaxError {
    /// Builds an error about `span` of `file`.
    pub fn new<L: Locate + ?Sized>(
        file: &L,
        span: Span,
        message: impl Into<String>,
        label: impl Into<String>,
    ) -> Self {
        let file = file.file_for(span);
        let (line, column) = file.line_col(span.start);
        let len = span.end.saturating_sub(span.start);
        SyntaxError {
            message: message.into(),
            file: file.name.clone(),
            line,
            column,
            src: NamedSource::new(file.name.clone(), file.text.clone()),
            span: SourceSpan::new(span.start.into(), len),
            label: label.into(),
            related: Vec::new(),
            help: None,
            others: Vec::new(),
            file_id: span.file,
            chain: Vec::new(),
            in_directive: false,
        }
    }

    /// Points at a second place, with a short note. A place in another source text than
    /// the error's cannot be drawn in the same snippet: use
    /// [`SyntaxError::with_note_at`] for it.
    pub fn with_related(mut self: Box<Self>, span: Span, note: &str) -> Box<Self> {
        if span.file != self.file_id {
            return self;
        }
        self.related.push(LabeledSpan::new(
            Some(note.to_string()),
            span.start,
            span.end.saturating_sub(span.start),
        ));
        self
    }

    /// Points at a second place of any source text: drawn in the snippet when it is in
    /// the error's file, otherwise named in a note (`note: … at file:line:col`).
    pub fn with_note_at(
        self: Box<Self>,
        span: Span,
        location: impl FnOnce() -> String,
        note: &str,
    ) -> Box<Self> {
        if span.file == self.file_id {
            return self.with_related(span, note);
        }
        let mut e = self;
        e.chain.insert(0, format!("{note}: {}", location()));
        e
    }

    /// Adds a hint.
    pub fn with_help(mut self, help: impl Into<String>) -> Self {
        self.help = Some(help.into());
        self
    }
}

impl SyntaxError {
    /// The one-line form `file:line:column: message`.
    pub fn headline(&self) -> String {
        format!(
            "{}:{}:{}: {}",
            self.file, self.line, self.column, self.message
        )
    }

    /// The headline, then one indented line per step of the include/macro chain.
    pub fn headline_with_chain(&self) -> String {
        let mut s = self.headline();
        for c in &self.chain {
            s.push_str("\n  ");
            s.push_str(c);
        }
        s
    }
}

/// Displays the message alone; the location is in [`SyntaxError::headline`] and in the
/// snippet miette draws.
impl fmt::Display for SyntaxError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.message)
    }
}

impl std::error::Error for SyntaxError {}

/// A non-fatal message about a place in a file: one line `file:line:column: warning: …`
/// as POV-Ray's warnings, and a miette diagnostic of severity warning with the same
/// snippet as errors ([`Warning::snippet`]).
#[derive(Debug, Clone)]
pub struct Warning {
    /// `file:line:column` of the place.
    pub location: String,
    /// The warning text.
    pub message: String,
    /// The file, for the snippet.
    pub src: Option<NamedSource<Arc<String>>>,
    /// The place the warning is about, and the text under the underline.
    pub span: Option<(SourceSpan, String)>,
}

impl Warning {
    /// A warning about `span` of `file`, with `label` under the underline.
    pub fn new<L: Locate + ?Sized>(
        file: &L,
        span: Span,
        message: impl Into<String>,
        label: &str,
    ) -> Self {
        let file = file.file_for(span);
        let (line, col) = file.line_col(span.start);
        Warning {
            location: format!("{}:{}:{}", file.name, line, col),
            message: message.into(),
            src: Some(NamedSource::new(file.name.clone(), file.text.clone())),
            span: Some((
                SourceSpan::new(span.start.into(), span.end.saturating_sub(span.start)),
                label.to_string(),
            )),
        }
    }
}

impl PartialEq for Warning {
    fn eq(&self, other: &Self) -> bool {
        self.location == other.location && self.message == other.message
    }
}

impl fmt::Display for Warning {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}: warning: {}", self.location, self.message)
    }
}

impl Warning {
    /// The miette drawing of this warning: `⚠ message` and the snippet.
    pub fn snippet(&self) -> String {
        render_diagnostic(&WarningReport(self))
    }
}

/// A warning as miette shows it: the message alone (the location is in the snippet).
#[derive(Debug)]
struct WarningReport<'w>(&'w Warning);

impl fmt::Display for WarningReport<'_> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.0.message)
    }
}

impl std::error::Error for WarningReport<'_> {}

impl miette::Diagnostic for WarningReport<'_> {
    fn severity(&self) -> Option<miette::Severity> {
        Some(miette::Severity::Warning)
    }

    fn source_code(&self) -> Option<&dyn miette::SourceCode> {
        self.0.src.as_ref().map(|s| s as &dyn miette::SourceCode)
    }

    fn labels(&self) -> Option<Box<dyn Iterator<Item = LabeledSpan> + '_>> {
        let (span, label) = self.0.span.as_ref()?;
        Some(Box::new(std::iter::once(LabeledSpan::new_with_span(
            Some(label.clone()),
            *span,
        ))))
    }
}

/// Draws a diagnostic (error or warning) as miette does: the message, then the offending
/// line with the place underlined and labelled, without colours.
pub fn render_diagnostic(d: &dyn miette::Diagnostic) -> String {
    let handler =
        miette::GraphicalReportHandler::new().with_theme(miette::GraphicalTheme::unicode_nocolor());
    let mut out = String::new();
    if handler.render_report(&mut out, d).is_err() {
        out.clear();
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn line_and_column_are_one_based() {
        let f = SourceFile::new("a.pov", "ab\ncdé f\n");
        assert_eq!(f.line_col(0), (1, 1));
        assert_eq!(f.line_col(3), (2, 1));
        // 'f' is after a two-byte character: column counts characters.
        assert_eq!(f.line_col(8), (2, 5));
    }

    #[test]
    fn display_names_file_line_column() {
        let f = SourceFile::new("s.pov", "sphere {\n  foo\n}");
        let e = SyntaxError::new(&f, Span::new(11, 14), "unknown keyword `foo`", "here");
        assert_eq!(e.headline(), "s.pov:2:3: unknown keyword `foo`");
        assert_eq!(e.to_string(), "unknown keyword `foo`");
    }
}
