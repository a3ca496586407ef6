//! String expressions (POV-Ray's `Parse_String`): literals with their escapes, string
//! identifiers, `concat`, `str`, `vstr`, `chr`, `substr`, `strupr`, `strlwr`.

use super::*;

/// Words that begin a string expression.
pub(super) const STRING_FUNCTIONS: &[&str] = &[
    "concat", "str", "vstr", "chr", "substr", "strupr", "strlwr", "datetime",
];

impl<'a> Parser<'a> {
    /// Whether token `t` begins a string expression.
    pub(super) fn starts_string(&self, t: Token<'a>) -> bool {
        match t.kind {
            TokenKind::Str(_) => true,
            TokenKind::Ident(w) => match self.symbols.lookup(w) {
                Some(e) => matches!(e.borrow().value, Value::Str(_)),
                None => STRING_FUNCTIONS.contains(&w),
            },
            _ => false,
        }
    }

    /// A string expression.
    pub(super) fn parse_string(&mut self) -> PResult<String> {
        Ok(self.parse_string_spanned()?.0)
    }

    /// A string expression and where it was written.
    pub(super) fn parse_string_spanned(&mut self) -> PResult<(String, Span)> {
        let t = self.next()?;
        let s = match t.kind {
            TokenKind::Str(body) => unescape(body).map_err(|(off, msg)| {
                let at = t.span.start + 1 + off;
                self.error(Span::in_file(t.span.file, at, at + 2), msg, "bad escape")
            })?,
            TokenKind::Ident(w) => {
                if let Some(v) = self.identifier_value(w)? {
                    match v {
                        Value::Str(s) => s,
                        other => {
                            return Err(self.error(
                                t.span.to(self.last_span),
                                format!(
                                    "expected a string, found `{w}`, which is {}",
                                    other.kind_name()
                                ),
                                "not a string",
                            ));
                        }
                    }
                } else {
                    self.string_function(w, t)?
                }
            }
            _ => return Err(self.expected(t, "a string")),
        };
        Ok((s, t.span.to(self.last_span)))
    }

    fn string_function(&mut self, name: &str, t: Token<'a>) -> PResult<String> {
        if !STRING_FUNCTIONS.contains(&name) {
            return Err(self.expected(t, "a string"));
        }
        self.expect_punct_with('(', || format!("after `{name}`"))?;
        let s = match name {
            "concat" => {
                let mut s = self.parse_string()?;
                while self.eat_punct(',')? {
                    s.push_str(&self.parse_string()?);
                }
                s
            }
            "str" => {
                let v = self.parse_float()?;
                self.eat_punct(',')?;
                let width = self.parse_float()? as i32;
                self.eat_punct(',')?;
                let prec = self.parse_float()? as i32;
                format_f(v, width, prec)
            }
            "vstr" => {
                let dims = (self.parse_float()? as i32).clamp(2, 5) as usize;
                self.eat_punct(',')?;
                let v = self.parse_expr()?;
                self.eat_punct(',')?;
                let sep = self.parse_string()?;
                self.eat_punct(',')?;
                let width = self.parse_float()? as i32;
                self.eat_punct(',')?;
                let prec = self.parse_float()? as i32;
                let comps = if v.n == 1 { [v.v[0]; 5] } else { v.v };
                comps[..dims]
                    .iter()
                    .map(|&c| format_f(c, width, prec))
                    .collect::<Vec<_>>()
                    .join(&sep)
            }
            "chr" => {
                let at = self.peek()?.span;
                let d = self.parse_float()? as i64;
                match u32::try_from(d).ok().and_then(char::from_u32) {
                    Some(c) if d <= 0xFFFF => c.to_string(),
                    _ => {
                        return Err(self.error(
                            at.to(self.last_span),
                            format!("value {d} cannot be used in chr(…) (0 to 65535)"),
                            "out of range",
                        ));
                    }
                }
            }
            "substr" => {
                let s = self.parse_string()?;
                self.eat_punct(',')?;
                let start = self.parse_float()? as i64;
                self.eat_punct(',')?;
                let len = self.parse_float()? as i64;
                let chars: Vec<char> = s.chars().collect();
                if start + len - 1 > chars.len() as i64 || start < 1 || len < 0 {
                    return Err(self.error(
                        t.span.to(self.last_span),
                        format!(
                            "illegal parameters in substr: start {start}, length {len} of a string of {} character(s)",
                            chars.len()
                        ),
                        "out of range",
                    ));
                }
                chars[(start - 1) as usize..(start - 1 + len) as usize]
                    .iter()
                    .collect()
            }
            "strupr" => self.parse_string()?.to_uppercase(),
            "strlwr" => self.parse_string()?.to_lowercase(),
            _ => {
                return Err(self.error(
                    t.span,
                    format!("`{name}` is a POV-Ray keyword that povrs does not support yet"),
                    "not supported yet",
                ));
            }
        };
        self.expect_punct_with(')', || format!("to close `{name}(`"))?;
        Ok(s)
    }
}

/// Resolves POV-Ray's escapes in a string literal's body (`\n`, `\t`, `\\`, `\uXXXX`, …);
/// the error gives the escape's byte offset in the body.
pub(crate) fn unescape(body: &str) -> Result<String, (usize, String)> {
    if !body.contains('\\') {
        return Ok(body.to_string());
    }
    let mut out = String::with_capacity(body.len());
    let mut chars = body.char_indices();
    while let Some((i, c)) = chars.next() {
        if c != '\\' {
            out.push(c);
            continue;
        }
        let Some((_, e)) = chars.next() else {
            out.push('\\');
            break;
        };
        out.push(match e {
            'a' => '\x07',
            'b' => '\x08',
            'f' => '\x0c',
            'n' => '\n',
            'r' => '\r',
            't' => '\t',
            'v' => '\x0b',
            '\'' => '\'',
            '"' => '"',
            '\\' => '\\',
            'u' => {
                let hex: String = (0..4)
                    .filter_map(|_| chars.next().map(|(_, h)| h))
                    .collect();
                match u32::from_str_radix(&hex, 16).ok().and_then(char::from_u32) {
                    Some(c) if hex.len() == 4 => c,
                    _ => return Err((i, format!("illegal escape sequence `\\u{hex}` in string"))),
                }
            }
            other => {
                return Err((i, format!("illegal escape sequence `\\{other}` in string")));
            }
        });
    }
    Ok(out)
}

/// C's `printf("%W.Pf")` as POV-Ray's `str()` builds it: a positive width pads with
/// spaces, a negative one with zeros; a negative precision leaves C's default of 6.
pub(crate) fn format_f(v: f64, width: i32, prec: i32) -> String {
    let prec = if prec >= 0 { prec as usize } else { 6 };
    let s = format!("{v:.prec$}");
    let w = width.unsigned_abs() as usize;
    if s.len() >= w {
        return s;
    }
    if width > 0 {
        format!("{s:>w$}")
    } else {
        // Zero padding goes after the sign.
        let (sign, digits) = match s.strip_prefix('-') {
            Some(d) => ("-", d),
            None => ("", s.as_str()),
        };
        format!("{sign}{}{digits}", "0".repeat(w - s.len()))
    }
}

/// C's `printf("%g")`: six significant digits, trailing zeros dropped, exponent form
/// below 1e-4 and from 1e6 on.
pub(crate) fn format_g(v: f64) -> String {
    if v == 0.0 {
        return if v.is_sign_negative() {
            "-0".into()
        } else {
            "0".into()
        };
    }
    if !v.is_finite() {
        return format!("{v}");
    }
    let exp = v.abs().log10().floor() as i32;
    // Rounding to 6 digits can carry into the next power of ten.
    let rounded: f64 = format!("{v:.5e}").parse().unwrap_or(v);
    let exp = if rounded.abs() >= 10f64.powi(exp + 1) {
        exp + 1
    } else {
        exp
    };
    let trim = |s: String| -> String {
        if s.contains('.') {
            s.trim_end_matches('0').trim_end_matches('.').to_string()
        } else {
            s
        }
    };
    if !(-4..6).contains(&exp) {
        let m = format!("{v:.5e}");
        let (mant, e) = m.split_once('e').unwrap_or((&m, "0"));
        let e: i32 = e.parse().unwrap_or(0);
        format!(
            "{}e{}{:02}",
            trim(mant.to_string()),
            if e < 0 { '-' } else { '+' },
            e.abs()
        )
    } else {
        let decimals = (5 - exp).max(0) as usize;
        trim(format!("{v:.decimals$}"))
    }
}

#[cfg(test)]
mod tests {
    #[test]
    fn g_formats_as_printf() {
        use super::format_g;
        assert_eq!(format_g(1.0), "1");
        assert_eq!(format_g(0.5), "0.5");
        assert_eq!(format_g(123456.0), "123456");
        assert_eq!(format_g(1234567.0), "1.23457e+06");
        assert_eq!(format_g(0.0001), "0.0001");
        assert_eq!(format_g(0.00001234), "1.234e-05");
        assert_eq!(format_g(-2.5), "-2.5");
        assert_eq!(format_g(1.23456789), "1.23457");
    }

    use super::*;

    #[test]
    fn str_formats_as_printf() {
        assert_eq!(format_f(1.23456, 0, 2), "1.23");
        assert_eq!(format_f(1.23456, 0, -1), "1.234560");
        assert_eq!(format_f(7.0, 5, 1), "  7.0");
        assert_eq!(format_f(-7.0, -6, 1), "-007.0");
        assert_eq!(format_f(12.0, -3, 0), "012");
    }

    #[test]
    fn escapes() {
        assert_eq!(unescape(r"a\nb\t\\").unwrap(), "a\nb\t\\");
        assert_eq!(unescape(r"\u0041").unwrap(), "A");
        assert!(unescape(r"\q").is_err());
    }
}
