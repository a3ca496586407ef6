//! What became of a scene: the status of povrs's render and the reason it stopped, worded
//! so that scenes that stop for the same cause share one reason.

use super::process::Exit;

/// Where a scene of the suite ended.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Status {
    /// povrs ran longer than the time limit.
    Timeout,
    /// povrs crashed, wrote no image, or failed without naming a place in the scene.
    RenderError,
    /// povrs stopped at a place in the scene that it cannot read.
    ParseError,
    /// povrs stopped at a POV-Ray keyword or directive it does not implement yet.
    Unsupported,
    /// povrs wrote an image, compared with POV-Ray's.
    Rendered,
    /// POV-Ray itself failed on the scene: not counted.
    PovrayFailed,
    /// POV-Ray ran out of time on the scene: not counted.
    PovrayTimeout,
    /// An animation left out of the suite, as its ini leaves no frame to render (the
    /// frames of the others are scenes of their own).
    Animation,
}

impl Status {
    /// Every status, in the order tables list them.
    pub const ALL: [Status; 8] = [
        Status::Rendered,
        Status::Unsupported,
        Status::ParseError,
        Status::RenderError,
        Status::Timeout,
        Status::PovrayFailed,
        Status::PovrayTimeout,
        Status::Animation,
    ];

    /// The words of the results table.
    pub fn as_str(self) -> &'static str {
        match self {
            Status::Rendered => "rendered",
            Status::ParseError => "parse error",
            Status::Unsupported => "unsupported feature",
            Status::RenderError => "render error",
            Status::Timeout => "timeout",
            Status::PovrayFailed => "povray failed",
            Status::PovrayTimeout => "povray timeout",
            Status::Animation => "animation",
        }
    }

    /// The status named by [`Status::as_str`].
    pub fn parse(s: &str) -> Option<Status> {
        Status::ALL.into_iter().find(|st| st.as_str() == s)
    }

    /// Whether POV-Ray rendered the scene, so that it counts in the suite.
    pub fn counts(self) -> bool {
        !matches!(
            self,
            Status::PovrayFailed | Status::PovrayTimeout | Status::Animation
        )
    }
}

/// Finds `FILE:LINE:COLUMN: ` at the start of `message`; returns the rest.
pub fn strip_location(message: &str) -> Option<&str> {
    // The file name may itself contain `:`; the location is the first `:L:C: ` that
    // follows it.
    let bytes = message.as_bytes();
    let mut i = 0;
    while let Some(off) = message[i..].find(':') {
        let colon = i + off;
        let mut j = colon + 1;
        let digits = |j: &mut usize| {
            let start = *j;
            while *j < bytes.len() && bytes[*j].is_ascii_digit() {
                *j += 1;
            }
            *j > start
        };
        if colon > 0
            && digits(&mut j)
            && bytes.get(j) == Some(&b':')
            && {
                j += 1;
                digits(&mut j)
            }
            && bytes.get(j) == Some(&b':')
        {
            return Some(message[j + 1..].trim_start());
        }
        i = colon + 1;
    }
    None
}

/// The word between the first pair of backticks (`` `box` is … `` → `box`).
fn first_quoted(message: &str) -> Option<&str> {
    let start = message.find('`')? + 1;
    let len = message[start..].find('`')?;
    Some(&message[start..start + len])
}

/// Whether a back-quoted piece of a message is a name (a word that varies from scene to
/// scene) rather than punctuation such as `` `,` `` or `` `}` ``.
fn is_name(quoted: &str) -> bool {
    quoted
        .chars()
        .next()
        .is_some_and(|c| c.is_alphabetic() || c == '_' || c == '#')
        || quoted.chars().any(|c| c.is_ascii_digit())
}

/// Rewrites a message so that equal causes read the same: numbers become `N`, quoted
/// strings `"…"`, back-quoted names `` `…` `` (back-quoted punctuation stays), paths their
/// last component, and a trailing "(and N more errors)" goes.
pub fn normalise(message: &str) -> String {
    let mut message = message.trim();
    if let Some(i) = message.rfind(" (and ")
        && message.ends_with(" more errors)") | message.ends_with(" more error)")
    {
        message = &message[..i];
    }
    let mut out = String::with_capacity(message.len());
    // A leading file name (`scene.pov: cannot …`) names the scene, not the cause.
    if let Some((first, rest)) = message.split_once(": ")
        && !first.contains(' ')
        && (first.contains('.') || first.contains('/'))
    {
        out.push_str("…: ");
        message = rest;
    }
    let chars: Vec<char> = message.chars().collect();
    let mut i = 0;
    while i < chars.len() {
        let c = chars[i];
        let prev = if i > 0 { Some(chars[i - 1]) } else { None };
        // `mesh2` keeps its digit, `160x120` loses both numbers.
        let dimension = prev == Some('x') && i >= 2 && chars[i - 2].is_ascii_digit();
        let word_before = prev.is_some_and(|p| p.is_alphanumeric() || p == '_') && !dimension;
        match c {
            '`' | '"' | '\'' => {
                let close = chars[i + 1..].iter().position(|&d| d == c);
                // An apostrophe inside a word ("POV-Ray's") is no quote.
                match close {
                    Some(n) if !(c == '\'' && word_before) => {
                        let inner: String = chars[i + 1..i + 1 + n].iter().collect();
                        if c == '`' && !is_name(&inner) {
                            out.push('`');
                            out.push_str(&inner);
                            out.push('`');
                        } else {
                            out.push(c);
                            out.push('…');
                            out.push(c);
                        }
                        i += n + 2;
                        continue;
                    }
                    _ => out.push(c),
                }
            }
            '0'..='9' if !word_before => {
                // A number: digits, a fraction, an exponent, or hexadecimal.
                let mut j = i;
                if c == '0' && chars.get(i + 1).is_some_and(|&x| x == 'x' || x == 'X') {
                    j += 2;
                    while j < chars.len() && chars[j].is_ascii_hexdigit() {
                        j += 1;
                    }
                } else {
                    while j < chars.len() && chars[j].is_ascii_digit() {
                        j += 1;
                    }
                    if chars.get(j) == Some(&'.')
                        && chars.get(j + 1).is_some_and(|d| d.is_ascii_digit())
                    {
                        j += 1;
                        while j < chars.len() && chars[j].is_ascii_digit() {
                            j += 1;
                        }
                    }
                    if chars.get(j).is_some_and(|&e| e == 'e' || e == 'E')
                        && chars
                            .get(j + 1)
                            .is_some_and(|d| d.is_ascii_digit() || *d == '-')
                    {
                        j += 2;
                        while j < chars.len() && chars[j].is_ascii_digit() {
                            j += 1;
                        }
                    }
                }
                out.push('N');
                i = j;
                continue;
            }
            '/' if prev.is_none_or(|p| p.is_whitespace() || p == '(') => {
                // A path: keep what follows the last `/` of this word.
                let end = chars[i..]
                    .iter()
                    .position(|d| d.is_whitespace() || *d == ':' || *d == ')' || *d == ',')
                    .map_or(chars.len(), |n| i + n);
                let word: String = chars[i..end].iter().collect();
                out.push('…');
                out.push('/');
                out.push_str(word.rsplit('/').next().unwrap_or(""));
                i = end;
                continue;
            }
            _ => out.push(c),
        }
        i += 1;
    }
    out
}

/// povrs's status for a scene and the reason it stopped (empty when it rendered).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Verdict {
    /// The status.
    pub status: Status,
    /// The reason, shared by scenes that stop for the same cause: `` `box` keyword ``,
    /// `` `#include` directive ``, or a [normalised](normalise) message.
    pub reason: String,
    /// The error as povrs said it (the first error line, without `povrs: error: `).
    pub message: String,
}

/// The first line of `output` that is an error, without the `povrs: error: ` prefix.
pub fn error_line(output: &str) -> Option<&str> {
    output.lines().find_map(|l| {
        let l = l.strip_prefix("povrs: ").unwrap_or(l);
        l.strip_prefix("error: ")
    })
}

/// Classifies povrs's run of a scene: how the process ended, what it printed, and
/// whether it left a readable image of the right size (`image`: `Ok(())`, or why not).
pub fn classify(exit: &Exit, output: &str, image: Result<(), String>, limit_s: f64) -> Verdict {
    let verdict = |status, reason: String, message: String| Verdict {
        status,
        reason,
        message,
    };
    match exit {
        Exit::TimedOut => {
            return verdict(
                Status::Timeout,
                "timeout".into(),
                format!("ran longer than {limit_s} s"),
            );
        }
        Exit::NotStarted(e) => {
            return verdict(
                Status::RenderError,
                format!("cannot run povrs: {}", normalise(e)),
                e.clone(),
            );
        }
        Exit::Code(0) => {
            return match image {
                Ok(()) => verdict(Status::Rendered, String::new(), String::new()),
                Err(e) => verdict(Status::RenderError, normalise(&e), e),
            };
        }
        _ => {}
    }
    if let Some(panic) = output.lines().position(|l| l.contains("panicked at")) {
        let what = output
            .lines()
            .nth(panic + 1)
            .unwrap_or("")
            .trim()
            .to_string();
        return verdict(
            Status::RenderError,
            format!("panic: {}", normalise(&what)),
            format!("panic: {what}"),
        );
    }
    if output.contains("has overflowed its stack") {
        return verdict(
            Status::RenderError,
            "stack overflow".into(),
            "stack overflow".into(),
        );
    }
    if let Exit::Signal(s) = exit {
        return verdict(
            Status::RenderError,
            format!("killed by signal {s}"),
            format!("killed by signal {s}"),
        );
    }
    let Some(message) = error_line(output) else {
        let last = output
            .lines()
            .rev()
            .find(|l| !l.trim().is_empty())
            .unwrap_or("")
            .trim();
        let code = match exit {
            Exit::Code(c) => *c,
            _ => -1,
        };
        return verdict(
            Status::RenderError,
            format!("exit status {code} without an error message"),
            format!("exit status {code}: {last}"),
        );
    };
    let message = message.trim().to_string();
    let located = strip_location(&message);
    let text = located.unwrap_or(&message);
    if text.contains("does not support yet") {
        let reason = match first_quoted(text) {
            Some(w) if text.contains("is a POV-Ray directive") => format!("`{w}` directive"),
            Some(w) if text.contains("is a POV-Ray keyword") => format!("`{w}` keyword"),
            _ => normalise(text),
        };
        return verdict(Status::Unsupported, reason, message);
    }
    match located {
        Some(rest) => verdict(Status::ParseError, normalise(rest), message.clone()),
        None => verdict(Status::RenderError, normalise(&message), message.clone()),
    }
}

/// POV-Ray's reason for failing on a scene, from what it printed: among its
/// `File '…' line N: … Error: …` statements (each joined with its continuation lines),
/// the last that names a file it cannot find, else the last definite `Parse Error`, else
/// the last one; then the fatal error that ended the parse. Without such statements, the
/// last line it printed.
pub fn povray_failure(output: &str) -> String {
    let lines: Vec<&str> = output.lines().collect();
    let mut statements: Vec<String> = Vec::new();
    for (i, l) in lines.iter().enumerate() {
        if l.starts_with("File '") && l.contains("Error") {
            let mut s = l.trim().to_string();
            for more in &lines[i + 1..] {
                if more.starts_with(' ') && !more.trim().is_empty() {
                    s.push(' ');
                    s.push_str(more.trim());
                } else {
                    break;
                }
            }
            statements.push(s);
        }
    }
    let cause = statements
        .iter()
        .rev()
        .find(|s| s.contains("Cannot find file"))
        .or_else(|| {
            statements
                .iter()
                .rev()
                .find(|s| s.contains("Parse Error") && !s.contains("Possible Parse Error"))
        })
        .or(statements.last());
    let fatal = lines
        .iter()
        .find(|l| l.starts_with("Fatal error"))
        .map(|l| l.trim().to_string());
    match (cause, fatal) {
        (Some(c), Some(f)) => format!("{c} {f}"),
        (Some(c), None) => c.clone(),
        (None, Some(f)) => f,
        (None, None) => lines
            .iter()
            .rev()
            .map(|l| l.trim())
            .find(|l| !l.is_empty() && *l != "Render failed")
            .unwrap_or("no image and no message")
            .to_string(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn failed(output: &str) -> Verdict {
        classify(&Exit::Code(1), output, Err("no image".into()), 120.0)
    }

    #[test]
    fn unsupported_keywords_and_directives_are_named() {
        let v = failed(
            "povrs: error: /x/u.pov:3:1: `box` is a POV-Ray keyword that povrs does not support \
             yet (expected a scene statement (camera, light_source))\n  × `box` …\n",
        );
        assert_eq!(v.status, Status::Unsupported);
        assert_eq!(v.reason, "`box` keyword");
        assert!(
            v.message.starts_with("/x/u.pov:3:1: `box`"),
            "{}",
            v.message
        );
        let v = failed(
            "povrs: error: glass.pov:12:1: `#include` is a POV-Ray directive that povrs does \
             not support yet (and 3 more errors)\n",
        );
        assert_eq!(v.status, Status::Unsupported);
        assert_eq!(v.reason, "`#include` directive");
        // A warning before the error does not hide it.
        let v = failed(
            "povrs: a.pov:1:1: warning: no assumed_gamma\n\nerror: a.pov:2:5: `leopard` is a \
             POV-Ray keyword that povrs does not support yet\n",
        );
        assert_eq!(v.reason, "`leopard` keyword");
        let v = failed(
            "povrs: error: m.pov:4:9: a texture on one triangle of a mesh needs a declared \
             texture, which povrs does not support yet\n",
        );
        assert_eq!(v.status, Status::Unsupported);
        assert_eq!(
            v.reason,
            "a texture on one triangle of a mesh needs a declared texture, which povrs does \
             not support yet"
        );
    }

    #[test]
    fn located_errors_are_parse_errors_that_group() {
        let a = failed("povrs: error: a.pov:7:3: undeclared identifier `Foo` (expected a number)");
        let b = failed(
            "povrs: error: dir/b.pov:70:13: undeclared identifier `Bar_2` (expected a number)",
        );
        assert_eq!(a.status, Status::ParseError);
        assert_eq!(a.reason, "undeclared identifier `…` (expected a number)");
        assert_eq!(a.reason, b.reason);
        let c = failed(
            "povrs: error: c.pov:5:21: vertex index 5 is out of range: there are 3 (valid: 0 to 2)",
        );
        assert_eq!(
            c.reason,
            "vertex index N is out of range: there are N (valid: N to N)"
        );
        let d =
            failed("povrs: error: d.pov:3:16: expected `,` or `>` in a vector, found number `0`");
        assert_eq!(
            d.reason,
            "expected `,` or `>` in a vector, found number `…`"
        );
        let e = failed(
            r#"povrs: error: e.pov:3:41: cannot read image file "missing.png": file not found"#,
        );
        assert_eq!(e.reason, r#"cannot read image file "…": file not found"#);
    }

    #[test]
    fn crashes_timeouts_and_unlocated_errors_are_render_errors() {
        let v = classify(&Exit::TimedOut, "", Err("none".into()), 120.0);
        assert_eq!((v.status, v.reason.as_str()), (Status::Timeout, "timeout"));
        let v = classify(
            &Exit::Code(101),
            "thread 'main' panicked at src/render/trace.rs:88:9:\nindex out of bounds: the len is 3 but the index is 7\n",
            Err("none".into()),
            120.0,
        );
        assert_eq!(v.status, Status::RenderError);
        assert_eq!(
            v.reason,
            "panic: index out of bounds: the len is N but the index is N"
        );
        let v = classify(&Exit::Signal(11), "", Err("none".into()), 120.0);
        assert_eq!(v.reason, "killed by signal 11");
        let v =
            failed("povrs: error: /usr/share/doc/x/y.pov: No such file or directory (os error 2)");
        assert_eq!(v.status, Status::RenderError);
        assert_eq!(v.reason, "…: No such file or directory (os error N)");
        assert_eq!(
            normalise("cannot open /tmp/a/b.png (busy)"),
            "cannot open …/b.png (busy)"
        );
        let v = failed("something went wrong\n");
        assert_eq!(v.reason, "exit status 1 without an error message");
        let v = classify(
            &Exit::Code(0),
            "",
            Err("image size 8x8, POV-Ray's is 160x120".into()),
            1.0,
        );
        assert_eq!(v.status, Status::RenderError);
        assert_eq!(v.reason, "image size NxN, POV-Ray's is NxN");
        let v = classify(&Exit::Code(0), "povrs: warning: x", Ok(()), 1.0);
        assert_eq!((v.status, v.reason.as_str()), (Status::Rendered, ""));
    }

    #[test]
    fn normalising_keeps_words_and_punctuation() {
        assert_eq!(
            normalise("number `1e999` is out of range (the largest is about 1.8e308)"),
            "number `…` is out of range (the largest is about N)"
        );
        assert_eq!(
            normalise("byte 0x89 is not valid here"),
            "byte N is not valid here"
        );
        assert_eq!(normalise("a mesh2 with 3 faces"), "a mesh2 with N faces");
        assert_eq!(normalise("POV-Ray's rule"), "POV-Ray's rule");
        assert_eq!(
            normalise("missing `}` after `sphere`"),
            "missing `}` after `…`"
        );
        assert_eq!(strip_location("C:/a.pov:1:2: x"), Some("x"));
        assert_eq!(strip_location("a.pov: no such file"), None);
    }

    #[test]
    fn status_words_round_trip() {
        for s in Status::ALL {
            assert_eq!(Status::parse(s.as_str()), Some(s));
        }
        assert!(Status::Rendered.counts() && Status::Timeout.counts());
        assert!(!Status::PovrayFailed.counts() && !Status::Animation.counts());
    }

    #[test]
    fn pov_ray_failures_give_the_cause() {
        let out = "File 'cliche.pov' line 105: Possible Parse Error: PNG input image default \
                   gamma\n handling has changed for pre POV-Ray 3.7 scenes.\nFile 'cliche.pov' \
                   line 105: Possible Parse Error: Cannot find file 'sign', even\n after \
                   trying to append file type extension.\nFile 'cliche.pov' line 105: \
                   Possible Parse Error: Cannot find image file.\nFatal error in parser: \
                   Cannot open file.\nRender failed\n";
        assert_eq!(
            povray_failure(out),
            "File 'cliche.pov' line 105: Possible Parse Error: Cannot find file 'sign', even \
             after trying to append file type extension. Fatal error in parser: Cannot open file."
        );
        assert_eq!(
            povray_failure("a\nsomething odd\nRender failed\n"),
            "something odd"
        );
        let out = "File 'a.pov' line 3: Possible Parse Error: Suspicious identifier\nFile \
                   'a.pov' line 9: Parse Error: Expected 'object', } found instead\nFatal \
                   error in parser: Cannot parse input.\n";
        assert_eq!(
            povray_failure(out),
            "File 'a.pov' line 9: Parse Error: Expected 'object', } found instead Fatal error \
             in parser: Cannot parse input."
        );
    }
}
