//! The directives, carried out in the token layer as POV-Ray's `Parse_Directive` does:
//! conditionals and loops (with the conditional stack of [`crate::sdl::stream`]), macro
//! definitions and calls, `#include`, `#declare`/`#local`/`#undef`, `#version`,
//! `#debug`/`#warning`/`#error`.

use std::sync::Arc;

use super::*;
use crate::sdl::keywords::is_unsupported_directive;
use crate::sdl::stream::{Cond, CondKind};
use crate::sdl::value::MacroDef;

/// Where a skip over a false branch stopped.
enum Stop<'a> {
    /// At the matching `#end` (the byte where it starts).
    End(usize),
    /// At an `#else` of the same level.
    Else,
    /// At an `#elseif` of the same level.
    Elseif,
    /// At a `#case` or `#range` of the same level (the token says which).
    Case(Token<'a>),
}

/// What a skip looks for besides the matching `#end`.
#[derive(Clone, Copy, PartialEq, Eq)]
enum SkipMode {
    /// Only `#end`.
    ToEnd,
    /// `#else`, `#elseif` or `#end` of a false `#if`.
    IfBranch,
    /// `#case`, `#range`, `#else` or `#end` of a `#switch` whose case did not match.
    Case,
}

/// POV-Ray's threshold for a condition to count as true (`fabs(v) > EPSILON`).
const COND_EPSILON: f64 = 1e-10;

/// Most include files open at once, as POV-Ray (`MAX_INCLUDE_FILES`).
pub const MAX_INCLUDE_DEPTH: usize = 32;

impl<'a> Parser<'a> {
    /// Carries out the directive `#name` read as token `t`.
    pub(super) fn directive(&mut self, name: &'a str, t: Token<'a>) -> PResult<()> {
        // The directives of loop and macro bodies first, without the frame of the rest.
        let r = match name {
            "declare" => self.declare(false, t),
            "local" => self.declare(true, t),
            "end" => self.end_directive(t),
            _ => self.directive_inner(name, t),
        };
        r.map_err(|mut e| {
            e.in_directive = true;
            e
        })
    }

    fn directive_inner(&mut self, name: &'a str, t: Token<'a>) -> PResult<()> {
        match name {
            "if" => {
                let v = self.parse_cond()?;
                if v.abs() > COND_EPSILON {
                    self.open(CondKind::IfTrue, t.span);
                    Ok(())
                } else {
                    self.false_if(t.span)
                }
            }
            "ifdef" | "ifndef" => {
                let defined = self.parse_ifdef()?;
                if defined == (name == "ifdef") {
                    self.open(CondKind::IfTrue, t.span);
                    Ok(())
                } else {
                    self.false_if(t.span)
                }
            }
            "else" => match self.top_cond(t)? {
                CondKind::IfTrue => {
                    let opened = self.close_cond();
                    self.skip(opened, SkipMode::ToEnd).map(|_| ())
                }
                CondKind::CaseTrue(_) => Ok(()),
                _ => Err(self.error(t.span, "`#else` without `#if`", "mismatched `#else`")),
            },
            "elseif" => match self.top_cond(t)? {
                CondKind::IfTrue => {
                    let opened = self.close_cond();
                    self.skip(opened, SkipMode::ToEnd).map(|_| ())
                }
                _ => Err(self.error(t.span, "`#elseif` without `#if`", "mismatched `#elseif`")),
            },
            "end" => self.end_directive(t),
            "while" => {
                let bookmark = self.stream.bookmark();
                let v = self.parse_cond()?;
                if v.abs() > COND_EPSILON {
                    self.open(CondKind::While(bookmark), t.span);
                    Ok(())
                } else {
                    self.skip(t.span, SkipMode::ToEnd).map(|_| ())
                }
            }
            "for" => self.for_directive(t),
            "switch" => self.switch_directive(t),
            "case" | "range" => match self.top_cond(t)? {
                // A matching case already runs: the next label falls through, as POV-Ray.
                CondKind::CaseTrue(v) => {
                    self.case_matches(t, v)?;
                    Ok(())
                }
                _ => Err(self.error(
                    t.span,
                    format!("`#{name}` outside `#switch`"),
                    "mismatched label",
                )),
            },
            "break" => self.break_directive(t),
            "macro" => self.macro_definition(t),
            "include" => self.include(t),
            "fopen" => self.fopen(t),
            "fclose" => self.fclose(),
            "read" => self.fread(),
            "write" => self.fwrite(),
            "default" => self.default_directive(),
            "declare" | "local" => self.declare(name == "local", t),
            "undef" => {
                let id = self.raw()?;
                let TokenKind::Ident(w) = id.kind else {
                    return Err(self.expected(id, "an identifier after `#undef`"));
                };
                if !self.symbols.undef(w) {
                    self.warn(id.span, format!("`#undef` of `{w}`, which is not declared"));
                }
                Ok(())
            }
            "version" => {
                let v = self.without_directives(|p| {
                    let v = p.parse_float()?;
                    p.eat_punct(';')?;
                    Ok(v)
                })?;
                if v > 3.7 + 1e-9 {
                    return Err(self.error(
                        t.span.to(self.last_span),
                        format!("this scene needs POV-Ray version {v} or later; povrs reads 3.7"),
                        "too recent",
                    ));
                }
                self.version = v;
                self.scene.version = Some(v);
                if t.span.file == 0 {
                    self.scene.version_span = t.span.to(self.last_span);
                }
                Ok(())
            }
            "debug" | "warning" | "error" | "render" | "statistics" => {
                let (text, span) = self.parse_string_spanned()?;
                let text = text.to_string();
                match name {
                    "error" => Err(self.error(
                        t.span.to(span),
                        format!("parse halted by #error directive: {text}"),
                        "#error",
                    )),
                    "warning" => {
                        self.warn(t.span.to(span), text);
                        Ok(())
                    }
                    _ => {
                        if self.ctx.echo_debug {
                            eprint!("{text}");
                        }
                        self.scene.debug.push_str(&text);
                        Ok(())
                    }
                }
            }
            _ if is_unsupported_directive(name) => Err(self.error(
                t.span,
                format!("`#{name}` is a POV-Ray directive that povrs does not support yet"),
                "not supported yet",
            )),
            _ => Err(self.error(
                t.span,
                format!("unknown directive `#{name}`"),
                "unknown directive",
            )),
        }
    }

    /// `( float )` of `#if`, `#while`, `#switch`, `#case`.
    fn parse_cond(&mut self) -> PResult<f64> {
        // POV-Ray's `Parse_Cond_Param`: `( expression )`, macros called inside as
        // anywhere, and nothing read past the `)`, so that a directive after it runs only
        // once this one has been carried out.
        if let Some(v) = self.try_compiled_cond() {
            return Ok(v);
        }
        let open = *self.peek()?;
        if open.kind != TokenKind::Punct('(') {
            return self.without_directives(|p| p.parse_float());
        }
        self.next()?;
        let start = self.peek()?.span;
        // Inside the parentheses relations are allowed, as in any parenthesised
        // expression.
        let v = self.parse_full_expr()?;
        if v.n != 1 {
            return Err(self.error(
                start.to(self.last_span),
                format!("expected a float, found {}", v.kind_name()),
                "expected a float",
            ));
        }
        self.expect_punct(')', "to close the condition")?;
        Ok(v.v[0])
    }

    /// `( identifier )` of `#ifdef`/`#ifndef`, read without running a macro it names;
    /// an array element (`A[2]`) asks whether that element is set.
    fn parse_ifdef(&mut self) -> PResult<bool> {
        self.expect_punct('(', "after `#ifdef`")?;
        let id = self.raw()?;
        let TokenKind::Ident(w) = id.kind else {
            return Err(self.expected(id, "an identifier"));
        };
        let mut defined = self.symbols.contains(w);
        if self.peek()?.kind.is_punct('[') {
            let v = self.symbol_value(w);
            let mut indices = Vec::new();
            while self.eat_punct('[')? {
                indices.push(self.parse_float()?);
                self.expect_punct(']', "to close the array index")?;
            }
            defined = match v {
                Some(Value::Array(a)) => {
                    a.flat_index(&indices).is_some_and(|i| a.items[i].is_some())
                }
                _ => false,
            };
        }
        self.expect_punct(')', "to close `#ifdef (`")?;
        Ok(defined)
    }

    /// A reserved word cannot be declared, read into, or name a macro, loop variable or
    /// file: `what` says which (`be declared`, `name a macro`, …).
    pub(super) fn refuse_reserved(&self, word: &str, at: Span, what: &str) -> PResult<()> {
        if self.symbols.keyword(word).is_none() {
            return Ok(());
        }
        Err(self.error(
            at,
            format!("`{word}` is a reserved word and cannot {what}"),
            "reserved word",
        ))
    }

    fn open(&mut self, kind: CondKind<'a>, at: Span) {
        self.stream.conds.push(Cond {
            kind,
            opened_at: at,
        });
    }

    /// Pops the innermost conditional and returns where it was opened.
    fn close_cond(&mut self) -> Span {
        self.stream
            .conds
            .pop()
            .map(|c| c.opened_at)
            .unwrap_or_default()
    }

    /// The state of the innermost conditional opened in the current frame.
    fn top_cond(&self, t: Token<'a>) -> PResult<CondKind<'a>> {
        let base = self.stream.top().cond_base;
        match self.stream.conds.last() {
            Some(c) if self.stream.conds.len() > base => Ok(c.kind),
            _ => {
                let word = match t.kind {
                    TokenKind::Directive(d) => d,
                    _ => "end",
                };
                let opener = match word {
                    "end" => "`#if`, `#while`, `#for`, `#switch` or `#macro`",
                    "case" | "range" => "`#switch`",
                    "break" => "`#while`, `#for`, `#switch` or a macro",
                    _ => "`#if`",
                };
                Err(self.error(
                    t.span,
                    format!("`#{word}` without an opening {opener}"),
                    format!("mismatched `#{word}`"),
                ))
            }
        }
    }

    /// A false `#if`: skips to its `#else` (then reads that branch), to an `#elseif`
    /// whose condition holds, or to its `#end`.
    fn false_if(&mut self, opened: Span) -> PResult<()> {
        loop {
            match self.skip(opened, SkipMode::IfBranch)? {
                Stop::End(_) => return Ok(()),
                Stop::Else => {
                    self.open(CondKind::Else, opened);
                    return Ok(());
                }
                Stop::Elseif => {
                    let v = self.parse_cond()?;
                    if v.abs() > COND_EPSILON {
                        self.open(CondKind::IfTrue, opened);
                        return Ok(());
                    }
                }
                Stop::Case(_) => unreachable!("not looked for"),
            }
        }
    }

    /// Reads raw tokens of the current frame up to the directive that ends a skipped
    /// part, counting the directives nested in it.
    fn skip(&mut self, opened: Span, mode: SkipMode) -> PResult<Stop<'a>> {
        let mut depth = 0usize;
        let macro_end = match self.stream.top().kind {
            FrameKind::Macro { end, .. } => Some(end),
            _ => None,
        };
        loop {
            // A token a lookahead gave back is the first one skipped.
            let t = match self.peeked.take() {
                Some(t) => t,
                None => self.raw()?,
            };
            if macro_end.is_some_and(|end| t.span.start >= end) {
                return Err(self.unclosed_at(t, opened, "the end of the macro"));
            }
            let TokenKind::Directive(d) = t.kind else {
                if t.kind == TokenKind::Eof {
                    return Err(self.unclosed_at(t, opened, "the end of the file"));
                }
                continue;
            };
            match d {
                "if" | "ifdef" | "ifndef" | "while" | "for" | "switch" | "macro" => depth += 1,
                "end" if depth == 0 => return Ok(Stop::End(t.span.start)),
                "end" => depth -= 1,
                "else" if depth == 0 && mode != SkipMode::ToEnd => return Ok(Stop::Else),
                "elseif" if depth == 0 && mode == SkipMode::IfBranch => return Ok(Stop::Elseif),
                "case" | "range" if depth == 0 && mode == SkipMode::Case => {
                    return Ok(Stop::Case(t));
                }
                _ => {}
            }
        }
    }

    fn unclosed_at(&self, t: Token<'a>, opened: Span, place: &str) -> Box<SyntaxError> {
        let what = self.directive_text(opened);
        self.error(
            t.span,
            format!("{place} reached but `#end` expected: `{what}` is still open"),
            "missing `#end`",
        )
        .with_note_at(opened, || self.sources.location(opened), "opened here")
    }

    /// The text of a directive token (`#while`), for messages.
    pub(super) fn directive_text(&self, span: Span) -> String {
        let f = self.sources.file_of(span);
        f.text
            .get(span.start..span.end)
            .unwrap_or("#")
            .split_whitespace()
            .collect()
    }

    fn end_directive(&mut self, t: Token<'a>) -> PResult<()> {
        if let FrameKind::Macro { end, .. } = self.stream.top().kind
            && t.span.start >= end
        {
            return self.return_from_macro(t);
        }
        match self.top_cond(t)? {
            CondKind::IfTrue | CondKind::Else | CondKind::CaseTrue(_) => {
                self.close_cond();
                Ok(())
            }
            CondKind::While(bookmark) => {
                let opened = self.stream.conds.last().expect("open").opened_at;
                self.count_step(opened)?;
                if !self.stream.seek(bookmark) {
                    return Err(self.error(
                        t.span,
                        "`#while` loop did not end in the file where it started",
                        "mismatched `#end`",
                    ));
                }
                let v = self.parse_cond()?;
                if v.abs() > COND_EPSILON {
                    Ok(())
                } else {
                    self.close_cond();
                    self.skip(opened, SkipMode::ToEnd).map(|_| ())
                }
            }
            CondKind::For {
                body,
                var,
                end,
                step,
            } => {
                let opened = self.stream.conds.last().expect("open").opened_at;
                self.count_step(opened)?;
                let current = match self.symbols.lookup(var) {
                    Some(e) => match &e.borrow().value {
                        Value::Num(n) if n.n == 1 => Some(n.v[0]),
                        _ => None,
                    },
                    None => None,
                };
                let Some(current) = current else {
                    return Err(self.error(
                        t.span,
                        format!(
                            "the `#for` loop variable `{var}` must remain declared and a float during the loop"
                        ),
                        "loop variable lost",
                    ));
                };
                let next = current + step;
                let at = self
                    .symbols
                    .lookup(var)
                    .expect("found")
                    .borrow()
                    .declared_at;
                self.symbols.local(var, Value::float(next), at);
                let done = (step > 0.0 && next > end + COND_EPSILON)
                    || (step < 0.0 && next < end - COND_EPSILON);
                if done {
                    self.close_cond();
                    return Ok(());
                }
                if !self.stream.seek(body) {
                    return Err(self.error(
                        t.span,
                        "`#for` loop did not end in the file where it started",
                        "mismatched `#end`",
                    ));
                }
                Ok(())
            }
            CondKind::Macro => self.return_from_macro(t),
        }
    }

    /// Counts one loop iteration or macro call against the parse's budget
    /// ([`ParseContext::max_loop_iterations`]), so that a loop that never ends, or
    /// macros that call each other without end, stop with an error.
    fn count_step(&mut self, at: Span) -> PResult<()> {
        self.steps += 1;
        if self.steps < self.ctx.max_loop_iterations {
            return Ok(());
        }
        Err(self.error(
            at,
            format!(
                "loops and macro calls ran {} times in all without the scene ending (raise the limit with --max-loop-iterations if it is meant to)",
                self.ctx.max_loop_iterations
            ),
            "runaway loop",
        ))
    }

    /// `#for (Identifier, Start, End [, Step])`.
    fn for_directive(&mut self, t: Token<'a>) -> PResult<()> {
        self.expect_punct('(', "after `#for`")?;
        let id = self.raw()?;
        let TokenKind::Ident(var) = id.kind else {
            return Err(self.expected(id, "the loop variable's name"));
        };
        self.refuse_reserved(var, id.span, "be a loop variable")?;
        self.eat_punct(',')?;
        let start = self.parse_float()?;
        self.eat_punct(',')?;
        let end = self.parse_float()?;
        let step = if self.eat_punct(',')? {
            self.parse_float()?
        } else {
            1.0
        };
        if step.abs() < COND_EPSILON {
            return Err(self.error(
                t.span.to(self.last_span),
                "the `#for` loop increment must not be zero",
                "zero step",
            ));
        }
        self.expect_punct(')', "to close `#for (`")?;
        self.symbols.local(var, Value::float(start), id.span);
        let runs = (step > 0.0 && start < end + COND_EPSILON)
            || (step < 0.0 && start > end - COND_EPSILON);
        if runs {
            let body = self.stream.bookmark();
            self.open(
                CondKind::For {
                    body,
                    var,
                    end,
                    step,
                },
                t.span,
            );
            Ok(())
        } else {
            self.skip(t.span, SkipMode::ToEnd).map(|_| ())
        }
    }

    /// `#switch (v)`, which must be followed by `#case` or `#range`.
    fn switch_directive(&mut self, t: Token<'a>) -> PResult<()> {
        let value = self.parse_cond()?;
        let first = match self.peeked.take() {
            Some(t) => t,
            None => self.raw()?,
        };
        if !matches!(first.kind, TokenKind::Directive("case" | "range")) {
            return Err(self.expected(first, "`#case` or `#range` after `#switch (…)`"));
        }
        let mut label = first;
        loop {
            if self.case_matches(label, value)? {
                self.open(CondKind::CaseTrue(value), t.span);
                return Ok(());
            }
            match self.skip(t.span, SkipMode::Case)? {
                Stop::End(_) => return Ok(()),
                Stop::Else => {
                    self.open(CondKind::CaseTrue(value), t.span);
                    return Ok(());
                }
                Stop::Case(next) => label = next,
                Stop::Elseif => unreachable!("not looked for"),
            }
        }
    }

    /// Reads the parameter of a `#case (v)` or `#range (lo, hi)` label and says whether
    /// the switch value matches it.
    fn case_matches(&mut self, label: Token<'a>, value: f64) -> PResult<bool> {
        if label.kind == TokenKind::Directive("case") {
            let v = self.parse_cond()?;
            Ok((v - value).abs() < COND_EPSILON)
        } else {
            self.expect_punct('(', "after `#range`")?;
            let lo = self.parse_float()?;
            self.eat_punct(',')?;
            let hi = self.parse_float()?;
            self.expect_punct(')', "to close `#range (`")?;
            Ok(value >= lo && value <= hi)
        }
    }

    /// `#break`: leaves the innermost `#while`, `#for`, `#switch` case or macro,
    /// skipping what is left of it.
    fn break_directive(&mut self, t: Token<'a>) -> PResult<()> {
        loop {
            match self.top_cond(t)? {
                CondKind::While(..) | CondKind::For { .. } | CondKind::CaseTrue(_) => {
                    let opened = self.close_cond();
                    return self.skip(opened, SkipMode::ToEnd).map(|_| ());
                }
                CondKind::Macro => return self.return_from_macro(t),
                CondKind::IfTrue | CondKind::Else => {
                    let opened = self.close_cond();
                    self.skip(opened, SkipMode::ToEnd)?;
                }
            }
        }
    }

    /// `#macro Name(P1, optional P2, …) … #end`: records where the body is and skips it.
    fn macro_definition(&mut self, t: Token<'a>) -> PResult<()> {
        let id = self.raw()?;
        let TokenKind::Ident(name) = id.kind else {
            return Err(self.expected(id, "the macro's name after `#macro`"));
        };
        self.refuse_reserved(name, id.span, "name a macro")?;
        let open = self.raw()?;
        if open.kind != TokenKind::Punct('(') {
            return Err(self.expected(open, "`(` after the macro's name"));
        }
        let mut params: Vec<(Arc<str>, bool)> = Vec::new();
        loop {
            let p = self.raw()?;
            match p.kind {
                TokenKind::Punct(')') => break,
                TokenKind::Punct(',') if !params.is_empty() => {}
                TokenKind::Ident("optional") => {
                    let q = self.raw()?;
                    let TokenKind::Ident(w) = q.kind else {
                        return Err(self.expected(q, "a parameter name after `optional`"));
                    };
                    params.push((w.into(), true));
                }
                TokenKind::Ident(w) => params.push((w.into(), false)),
                _ => return Err(self.expected(p, "a parameter name, `,` or `)`")),
            }
        }
        let body_start = self.stream.bookmark();
        let file = body_start.file;
        // The body runs to the matching `#end`: skip it, noting where that is.
        let Stop::End(end) = self.skip(t.span, SkipMode::ToEnd)? else {
            unreachable!("a skip to the end stops only there");
        };
        let param_syms = params.iter().map(|(p, _)| self.symbols.intern(p)).collect();
        let def = MacroDef {
            name: name.into(),
            params,
            param_syms,
            body: Span::in_file(file, body_start.pos, end),
            declared_at: t.span.to(id.span),
        };
        self.symbols
            .declare_global(name, Value::Macro(Arc::new(def)), t.span.to(id.span));
        Ok(())
    }

    /// A macro call `Name(args)`: the arguments are evaluated in the caller's scope, then
    /// the body is read from its file with a new symbol table holding the parameters.
    /// A bare identifier argument is passed by reference, as in POV-Ray.
    #[inline(never)]
    pub(super) fn invoke_macro(&mut self, m: Arc<MacroDef>, t: Token<'a>) -> PResult<()> {
        self.count_step(t.span)?;
        if self.stream.depth() >= crate::sdl::stream::MAX_FRAMES {
            return Err(self.error(
                t.span,
                format!(
                    "macro calls and include files nested more than {} deep (runaway recursion in `{}`?)",
                    crate::sdl::stream::MAX_FRAMES,
                    m.name
                ),
                "too deep",
            ));
        }
        let open = self.next()?;
        if open.kind != TokenKind::Punct('(') {
            return Err(self.expected(open, &format!("`(` to call macro `{}`", m.name)));
        }
        let mut bound: smallvec::SmallVec<[(usize, crate::sdl::symbols::SymbolRef); 8]> =
            smallvec::SmallVec::new();
        let n = m.params.len();
        let mut i = 0;
        loop {
            let p = *self.peek()?;
            if p.kind.is_punct(')') {
                break;
            }
            if i >= n {
                return Err(self
                    .error(
                        p.span,
                        format!("macro `{}` takes {n} parameter(s), more are given", m.name),
                        "one too many",
                    )
                    .with_note_at(
                        m.declared_at,
                        || self.sources.location(m.declared_at),
                        "declared here",
                    ));
            }
            if p.kind.is_punct(',') && m.params[i].1 {
                // An optional parameter left out.
                self.next()?;
                i += 1;
                continue;
            }
            if let Some(entry) = self.by_reference_argument()? {
                self.next()?;
                bound.push((i, entry));
            } else if let TokenKind::Number(x) = p.kind
                && x.is_finite()
                && self
                    .raw_after(p)
                    .is_some_and(|a| matches!(a.kind, TokenKind::Punct(',' | ')')))
            {
                // A number alone: the value the expression would give, without reading it
                // as one.
                self.next()?;
                let c = self.symbols.new_cell(Value::float(x), p.span);
                bound.push((i, c));
            } else {
                let at = self.peek()?.span;
                let v = self.parse_rvalue()?;
                let c = self.symbols.new_cell(v, at.to(self.last_span));
                bound.push((i, c));
            }
            i += 1;
            self.eat_punct(',')?;
        }
        let close = self.next()?;
        let given = i;
        let required = m.params.iter().skip(given).filter(|p| !p.1).count();
        if required > 0 {
            return Err(self
                .error(
                    t.span.to(close.span),
                    format!("macro `{}` takes {n} parameter(s), {given} given", m.name),
                    "wrong number of arguments",
                )
                .with_note_at(
                    m.declared_at,
                    || self.sources.location(m.declared_at),
                    "declared here",
                ));
        }
        self.open(CondKind::Macro, t.span);
        self.stream.push(
            m.body.file,
            m.body.start,
            FrameKind::Macro {
                name: m.name.clone(),
                at: t.span,
                end: m.body.end,
            },
        );
        self.symbols.push();
        for (i, entry) in bound {
            self.symbols.bind_sym(m.param_syms[i], entry);
        }
        Ok(())
    }

    /// When the next argument is a declared identifier alone (followed by `,` or `)`),
    /// its symbol cell, for passing by reference.
    fn by_reference_argument(&mut self) -> PResult<Option<crate::sdl::symbols::SymbolRef>> {
        let p = *self.peek()?;
        let TokenKind::Ident(w) = p.kind else {
            return Ok(None);
        };
        let Some(entry) = self.symbols.lookup(w).cloned() else {
            return Ok(None);
        };
        let after = self.raw_after(p);
        Ok(after
            .is_some_and(|a| matches!(a.kind, TokenKind::Punct(',' | ')')))
            .then_some(entry))
    }

    /// Leaves the macro body being run, back to just after its call.
    fn return_from_macro(&mut self, t: Token<'a>) -> PResult<()> {
        let base = self.stream.top().cond_base;
        if self.stream.conds.len() > base {
            let open = self.stream.conds[base].opened_at;
            return Err(self.unclosed_at(t, open, "the end of the macro"));
        }
        self.stream.pop();
        self.symbols.pop();
        // The macro's own entry on the conditional stack.
        if matches!(
            self.stream.conds.last().map(|c| &c.kind),
            Some(CondKind::Macro)
        ) {
            self.stream.conds.pop();
        }
        Ok(())
    }

    /// `#include "file"`.
    fn include(&mut self, t: Token<'a>) -> PResult<()> {
        let (name, span) = self.parse_string_spanned()?;
        let includes = self.stream.include_depth();
        if includes >= MAX_INCLUDE_DEPTH {
            return Err(self.error(
                t.span.to(span),
                format!(
                    "include files nested more than {MAX_INCLUDE_DEPTH} deep (does a file include itself?)"
                ),
                "too deep",
            ));
        }
        let id = self.load_include(&name, t.span.to(span))?;
        self.stream.push(
            id,
            0,
            FrameKind::Include {
                at: t.span.to(span),
            },
        );
        self.symbols.push();
        Ok(())
    }

    /// `#default { texture { } | pigment { } | normal { } | finish { } }`: what the
    /// textures of the objects that follow start from.
    pub(super) fn default_directive(&mut self) -> PResult<()> {
        self.expect_punct('{', "after `#default`")?;
        let mut tex = self.default_texture.as_deref().cloned().unwrap_or_default();
        loop {
            let t = self.next()?;
            let item = match t.kind {
                TokenKind::Punct('}') => break,
                TokenKind::Ident("texture") => {
                    tex = self.parse_texture()?;
                    if !tex.under.is_empty() {
                        // POV-Ray `Parse_Default`: "Default texture cannot be layered."
                        return Err(self.error(
                            t.span.to(self.last_span),
                            "the default texture cannot be layered",
                            "layered texture",
                        ));
                    }
                    continue;
                }
                TokenKind::Ident("pigment") => TextureItem::Pigment(self.parse_pigment()?),
                TokenKind::Ident("normal") => TextureItem::Normal(self.parse_normal()?),
                TokenKind::Ident("finish") => TextureItem::Finish(self.parse_finish()?),
                _ => {
                    return Err(
                        self.expected(t, "texture, pigment, normal, finish or `}` in `#default`")
                    );
                }
            };
            tex.items
                .push(Spanned::new(item, t.span.to(self.last_span)));
        }
        self.default_texture = Some(std::sync::Arc::new(tex));
        Ok(())
    }

    /// `#declare` / `#local`: `NAME [= …]`, `NAME[i]… = …`.
    fn declare(&mut self, local: bool, t: Token<'a>) -> PResult<()> {
        if let Some((word, value)) = self.try_compiled_declare(t) {
            // What the grammar below does with a number read up to its `;` (the value
            // had no effect, so the entry found now is the one it would find first).
            let target = self.symbols.lookup(word).cloned();
            let depth = self.symbols.depth();
            let at = t.span.to(self.last_span);
            self.assign(local, word, target, depth, Value::Num(value), at);
            return Ok(());
        }
        let directive = if local { "#local" } else { "#declare" };
        let mut id = self.raw()?;
        if id.kind == TokenKind::Ident("deprecated") {
            // `#declare deprecated [once] "message" NAME = …`: the marks are accepted.
            let mut next = self.raw()?;
            if next.kind == TokenKind::Ident("once") {
                next = self.raw()?;
            }
            if let TokenKind::Str(_) = next.kind {
                id = self.raw()?;
            } else {
                id = next;
            }
        }
        let TokenKind::Ident(word) = id.kind else {
            return Err(self.expected(id, &format!("an identifier after `{directive}`")));
        };
        self.refuse_reserved(word, id.span, "be declared")?;
        let mut indices = Vec::new();
        if self.peek()?.kind.is_punct('[') {
            while self.eat_punct('[')? {
                let at = self.peek()?.span;
                indices.push((self.parse_float()?, at.to(self.last_span)));
                self.expect_punct(']', "to close the array index")?;
            }
        }
        self.expect_punct_with('=', || format!("after `{directive} {word}`"))?;
        // The entry is found before the value is read, as POV-Ray does: reading the value
        // can end a macro body (its `#end` is read while looking for an optional `;`), and
        // the assignment still goes where the name pointed inside the macro (a parameter
        // passed by reference, a local).
        let target = self.symbols.lookup(word).cloned();
        let depth = self.symbols.depth();
        let value = self.parse_rvalue()?;
        let numeric = matches!(value, Value::Num(_));
        if numeric {
            self.expect_punct(';', "after the declared value")?;
        } else {
            // `;` is optional after other values; look for it without carrying out a
            // directive that follows (it would run before this declaration is made).
            self.without_directives(|p| p.eat_punct(';'))?;
        }
        let at = t.span.to(self.last_span);
        if indices.is_empty() {
            self.assign(local, word, target, depth, value, at);
            return Ok(());
        }
        self.set_array_element(word, id.span, &indices, value)
    }

    /// Gives `word` its `value` (declared at `at`): `#local` in the table that was
    /// innermost when there were `depth` tables, `#declare` in the entry `target` found
    /// before the value was read, or a new global one.
    fn assign(
        &mut self,
        local: bool,
        word: &str,
        target: Option<crate::sdl::symbols::SymbolRef>,
        depth: usize,
        value: Value,
        at: Span,
    ) {
        match (local, target) {
            (true, _) => self.symbols.local_in(depth, word, value, at),
            (false, Some(cell)) => crate::sdl::symbols::set_cell(&cell, value, at),
            (false, None) => self.symbols.declare(word, value, at),
        }
    }

    /// `#declare A[i][j] = v`.
    fn set_array_element(
        &mut self,
        word: &str,
        at: Span,
        indices: &[(f64, Span)],
        value: Value,
    ) -> PResult<()> {
        let Some(entry) = self.symbols.lookup(word).cloned() else {
            return Err(self.error(
                at,
                format!("`{word}` is not declared (an array must be declared before its elements are set)"),
                "not declared",
            ));
        };
        let mut sym = entry.borrow_mut();
        let Value::Array(a) = &mut sym.value else {
            let kind = sym.value.kind_name();
            return Err(self.error(
                at,
                format!("`{word}` is {kind}, not an array"),
                "not an array",
            ));
        };
        let flat = self.array_index(a, indices, word)?;
        a.items[flat] = Some(value);
        Ok(())
    }

    /// The row-major position of an element, or a located error for an index out of
    /// range or a wrong number of indices.
    pub(super) fn array_index(
        &self,
        a: &crate::sdl::value::ArrayValue,
        indices: &[(f64, Span)],
        word: &str,
    ) -> PResult<usize> {
        if indices.len() != a.dims.len() {
            let span = indices[0].1.to(indices[indices.len() - 1].1);
            return Err(self.error(
                span,
                format!(
                    "`{word}` has {} dimension(s), {} index(es) given",
                    a.dims.len(),
                    indices.len()
                ),
                "wrong number of indices",
            ));
        }
        let mut flat = 0usize;
        for (k, &(i, span)) in indices.iter().enumerate() {
            let i = i.trunc();
            if i < 0.0 || i >= a.dims[k] as f64 {
                return Err(self.error(
                    span,
                    format!(
                        "array index {i} is out of range: `{word}` has {} element(s) in this dimension (0 to {})",
                        a.dims[k],
                        a.dims[k] - 1
                    ),
                    "out of range",
                ));
            }
            flat = flat * a.dims[k] + i as usize;
        }
        Ok(flat)
    }
}
