//! `#fopen`, `#read`, `#write`, `#close`: the scene's own data files (POV-Ray's
//! `Parse_Fopen`, `Parse_Read`, `Parse_Write`), every path checked against the file rules
//! of [`crate::file_access`] before it is opened.

use std::io::Write;

use super::strings::format_g;
use super::*;
use crate::file_access::Access;

/// An open data file.
#[derive(Debug)]
pub(super) enum UserFile<'a> {
    /// Opened with `read`: a lexer over its text (kept in the source map, so that errors in
    /// it are located).
    Read(super::super::lexer::Lexer<'a>),
    /// Opened with `write` or `append`.
    Write(std::io::BufWriter<std::fs::File>, String),
}

impl<'a> Parser<'a> {
    /// `#fopen Name "file" read | write | append`.
    pub(super) fn fopen(&mut self, t: Token<'a>) -> PResult<()> {
        let id = self.raw()?;
        let TokenKind::Ident(name) = id.kind else {
            return Err(self.expected(id, "a file identifier after `#fopen`"));
        };
        self.refuse_reserved(name, id.span, "name a file")?;
        let (path_text, path_span) = self.parse_string_spanned()?;
        let mode = self.next()?;
        let access = match mode.kind {
            TokenKind::Ident("read") | TokenKind::Directive("read") => Access::Read,
            TokenKind::Ident("write" | "append") | TokenKind::Directive("write" | "append") => {
                Access::Write
            }
            _ => return Err(self.expected(mode, "`read`, `write` or `append`")),
        };
        let append = matches!(
            mode.kind,
            TokenKind::Ident("append") | TokenKind::Directive("append")
        );
        let at = t.span.to(path_span);
        let path = self.user_file_path(&path_text, access);
        let resolved = self
            .ctx
            .file_access
            .check(&path, access)
            .map_err(|refusal| {
                self.error(
                    at,
                    format!("cannot open \"{path_text}\": {refusal}"),
                    "not permitted",
                )
            })?;
        let file = match access {
            Access::Read => {
                let bytes = std::fs::read(&resolved).map_err(|e| {
                    self.error(
                        at,
                        format!("cannot open user file \"{path_text}\" (read): {e}"),
                        "cannot open",
                    )
                })?;
                let shown = resolved.display().to_string();
                let id = self.add_source(SourceFile::from_bytes(shown, bytes));
                UserFile::Read(super::super::lexer::Lexer::in_file(
                    &self.sources.get(id).text,
                    id,
                ))
            }
            Access::Write => {
                let f = std::fs::OpenOptions::new()
                    .write(true)
                    .create(true)
                    .append(append)
                    .truncate(!append)
                    .open(&resolved)
                    .map_err(|e| {
                        self.error(
                            at,
                            format!("cannot open user file \"{path_text}\" (write): {e}"),
                            "cannot open",
                        )
                    })?;
                UserFile::Write(std::io::BufWriter::new(f), resolved.display().to_string())
            }
        };
        let handle = self.user_files.len();
        self.user_files.push(Some(file));
        self.symbols
            .declare_global(name, Value::File(handle), id.span);
        Ok(())
    }

    /// Where `#fopen` finds a file: for reading, as `file_exists` does (the scene's folder,
    /// the current folder, the library paths); for writing, the current folder.
    fn user_file_path(&self, name: &str, access: Access) -> std::path::PathBuf {
        let p = std::path::Path::new(name);
        if p.is_absolute() || access == Access::Write {
            return p.to_path_buf();
        }
        self.data_file_dirs()
            .iter()
            .map(|d| d.join(name))
            .find(|c| c.is_file())
            .unwrap_or_else(|| p.to_path_buf())
    }

    /// The folders a data file's relative name is looked for in, as POV-Ray's
    /// `Locate_File` does: the scene's folder, the current folder, the library paths.
    pub(super) fn data_file_dirs(&self) -> Vec<std::path::PathBuf> {
        let mut dirs: Vec<std::path::PathBuf> = self.ctx.scene_dir.iter().cloned().collect();
        dirs.push(".".into());
        dirs.extend(self.ctx.library_paths.iter().cloned());
        dirs
    }

    /// The open file `word` names.
    fn user_file_handle(&self, t: Token<'a>) -> PResult<usize> {
        if let TokenKind::Ident(w) = t.kind
            && let Some(Value::File(h)) = self.symbol_value(w)
            && self.user_files.get(h).is_some_and(|f| f.is_some())
        {
            return Ok(h);
        }
        Err(self.expected(t, "a file identifier opened with `#fopen`"))
    }

    /// `#close Name`.
    pub(super) fn fclose(&mut self) -> PResult<()> {
        let t = self.raw()?;
        if let TokenKind::Ident(w) = t.kind
            && let Some(Value::File(h)) = self.symbol_value(w)
        {
            if let Some(Some(UserFile::Write(mut f, name))) =
                self.user_files.get_mut(h).map(Option::take)
            {
                f.flush().map_err(|e| {
                    self.error(t.span, format!("cannot write {name}: {e}"), "write failed")
                })?;
            }
            self.symbols.undef(w);
        }
        // POV-Ray ignores `#close` of a name that is not an open file.
        Ok(())
    }

    /// `#read (Name, Var, Var, …)`: one value (a signed float, a vector or a string) for
    /// each identifier; at the end of the file the file is closed and its name undeclared.
    pub(super) fn fread(&mut self) -> PResult<()> {
        self.expect_punct('(', "after `#read`")?;
        let ft = self.raw()?;
        let h = self.user_file_handle(ft)?;
        let TokenKind::Ident(fname) = ft.kind else {
            unreachable!("checked")
        };
        self.eat_punct(',')?;
        let mut ended = false;
        loop {
            let t = self.raw()?;
            match t.kind {
                TokenKind::Punct(')') => break,
                TokenKind::Punct(',') => continue,
                TokenKind::Ident(var) if !ended => {
                    self.refuse_reserved(var, t.span, "be read into")?;
                    match self.read_data_value(h)? {
                        Some(v) => self.symbols.declare(var, v, t.span),
                        None => ended = true,
                    }
                }
                TokenKind::Ident(_) => {}
                _ => return Err(self.expected(t, "an identifier to read into, `,` or `)`")),
            }
        }
        if ended {
            self.user_files[h] = None;
            self.symbols.undef(fname);
        }
        Ok(())
    }

    /// The next value of a data file, `None` at its end.
    fn read_data_value(&mut self, h: usize) -> PResult<Option<Value>> {
        let Some(Some(UserFile::Read(lexer))) = self.user_files.get_mut(h) else {
            return Err(self.error(
                self.last_span,
                "this file is open for writing only",
                "not readable",
            ));
        };
        let mut lexer = lexer.clone();
        let next = |lx: &mut super::super::lexer::Lexer<'a>| -> Result<Token<'a>, super::super::lexer::LexError> {
            loop {
                let t = lx.next_token()?;
                if !t.kind.is_punct(',') {
                    return Ok(t);
                }
            }
        };
        let signed = |lx: &mut super::super::lexer::Lexer<'a>,
                      first: Token<'a>|
         -> Result<Option<f64>, super::super::lexer::LexError> {
            Ok(match first.kind {
                TokenKind::Number(v) => Some(v),
                TokenKind::Punct(s @ ('-' | '+')) => match lx.next_token()?.kind {
                    TokenKind::Number(v) => Some(if s == '-' { -v } else { v }),
                    _ => None,
                },
                _ => None,
            })
        };
        let t = next(&mut lexer).map_err(|e| self.lex_error(e))?;
        let value = match t.kind {
            TokenKind::Eof => None,
            TokenKind::Str(body) => Some(Value::Str(
                super::strings::unescape(body).unwrap_or_else(|_| body.to_string()),
            )),
            TokenKind::Punct('<') => {
                let mut comps = Vec::new();
                loop {
                    let c = next(&mut lexer).map_err(|e| self.lex_error(e))?;
                    if c.kind.is_punct('>') {
                        break;
                    }
                    match signed(&mut lexer, c).map_err(|e| self.lex_error(e))? {
                        Some(v) if comps.len() < 5 => comps.push(v),
                        _ => {
                            return Err(self.error(
                                c.span,
                                "expected a number or `>` in a vector of the data file",
                                "bad vector",
                            ));
                        }
                    }
                }
                if comps.len() < 2 {
                    return Err(self.error(
                        t.span,
                        "a vector in a data file needs 2 to 5 components",
                        "bad vector",
                    ));
                }
                let mut v = [0.0; 5];
                v[..comps.len()].copy_from_slice(&comps);
                Some(Value::Num(Numeric {
                    n: comps.len(),
                    v,
                    colour: false,
                }))
            }
            _ => match signed(&mut lexer, t).map_err(|e| self.lex_error(e))? {
                Some(v) => Some(Value::float(v)),
                None => {
                    return Err(self.error(
                        t.span,
                        format!(
                            "expected a number, vector or string in the data file, found {}",
                            t.kind.describe()
                        ),
                        "bad data",
                    ));
                }
            },
        };
        if let Some(Some(UserFile::Read(lx))) = self.user_files.get_mut(h) {
            *lx = lexer;
        }
        Ok(value)
    }

    /// `#write (Name, item, item, …)`: strings as they are, floats and vectors as C's
    /// `%g` (vectors `<x,y,z> `), as POV-Ray writes them.
    pub(super) fn fwrite(&mut self) -> PResult<()> {
        self.expect_punct('(', "after `#write`")?;
        let ft = self.next()?;
        let h = self.user_file_handle(ft)?;
        let mut out: Vec<u8> = Vec::new();
        loop {
            let t = *self.peek()?;
            match t.kind {
                TokenKind::Punct(')') => {
                    self.next()?;
                    break;
                }
                TokenKind::Punct(',') => {
                    self.next()?;
                }
                TokenKind::Ident(w) if binary_format(w).is_some() => {
                    // `uint8 V`, `sint16le V`, …: each component as an integer of that size,
                    // rounded and clamped, as POV-Ray writes them.
                    self.next()?;
                    let (min, max, bytes, big_endian) = binary_format(w).expect("checked");
                    let v = self.parse_full_expr()?;
                    for &c in &v.v[..v.n.max(1)] {
                        let n = if c <= min as f64 {
                            min
                        } else if c >= max as f64 {
                            max
                        } else {
                            (c + 0.5).floor() as i64
                        };
                        for j in 0..bytes {
                            let shift = if big_endian { bytes - 1 - j } else { j } * 8;
                            out.push(((n >> shift) & 0xFF) as u8);
                        }
                    }
                }
                _ if self.starts_string(t) => {
                    out.extend_from_slice(self.parse_string()?.as_bytes())
                }
                _ => {
                    let v = self.parse_full_expr()?;
                    let g: Vec<String> = v.v[..v.n.max(1)].iter().map(|&c| format_g(c)).collect();
                    if v.n == 1 {
                        out.extend_from_slice(g[0].as_bytes());
                    } else {
                        out.extend_from_slice(format!("<{}> ", g.join(",")).as_bytes());
                    }
                }
            }
        }
        match self.user_files.get_mut(h) {
            Some(Some(UserFile::Write(f, name))) => {
                let name = name.clone();
                f.write_all(&out).map_err(|e| {
                    self.error(ft.span, format!("cannot write {name}: {e}"), "write failed")
                })
            }
            _ => Err(self.error(
                ft.span,
                "this file is open for reading only",
                "not writable",
            )),
        }
    }
}

/// The range, size in bytes and byte order of `#write`'s binary formats.
fn binary_format(w: &str) -> Option<(i64, i64, usize, bool)> {
    Some(match w {
        "sint8" => (-128, 127, 1, false),
        "uint8" => (0, 255, 1, false),
        "sint16le" => (-32768, 32767, 2, false),
        "sint16be" => (-32768, 32767, 2, true),
        "uint16le" => (0, 65535, 2, false),
        "uint16be" => (0, 65535, 2, true),
        "sint32le" => (-2_147_483_648, 2_147_483_647, 4, false),
        "sint32be" => (-2_147_483_648, 2_147_483_647, 4, true),
        _ => return None,
    })
}
