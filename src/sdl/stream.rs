//! The token layer between the lexer and the grammar, as POV-Ray's tokenizer is: a stack
//! of frames, each a lexer over one source text (the scene file, an include file being
//! read, a macro body being run), and the stack of open conditional directives
//! (`#if`, `#while`, `#for`, `#switch`, macro calls), whose entries hold bookmarks (file
//! id + byte offset) that loops rewind to. The directives themselves are carried out by
//! the parser (`parser/directive.rs`), which pulls tokens through this layer; they
//! therefore work between any two tokens.
//!
//! Loops and macro bodies read the same text again and again: each text has a small
//! cache of the tokens read at each byte offset ([`TokenCache`]), so that a rewound read
//! position finds its tokens without lexing them anew.

use super::lexer::{LexError, Lexer};
use super::source::SourceMap;
use super::token::{FileId, Span, Token};

/// Why a frame was entered.
#[derive(Debug, Clone)]
pub enum FrameKind {
    /// The scene file.
    Scene,
    /// An include file, and the `#include` that opened it.
    Include {
        /// Where `#include` was written.
        at: Span,
    },
    /// A macro body being run.
    Macro {
        /// The macro's name.
        name: std::sync::Arc<str>,
        /// Where it was called.
        at: Span,
        /// Byte offset of the body's `#end` in the macro's file.
        end: usize,
    },
}

/// One source being read.
#[derive(Debug, Clone)]
pub struct Frame<'a> {
    /// The lexer, at the read position.
    pub lexer: Lexer<'a>,
    /// Why it is read.
    pub kind: FrameKind,
    /// How many conditional entries were open when the frame was entered.
    pub cond_base: usize,
}

/// A place to come back to: a text and a byte offset in it.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Bookmark {
    /// The source text.
    pub file: FileId,
    /// The byte offset.
    pub pos: usize,
    /// Depth of the frame stack when it was taken (a loop must end in its own frame).
    pub depth: usize,
}

/// What an open conditional directive is doing (POV-Ray's `COND_TYPE`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum CondKind<'a> {
    /// `#if`/`#ifdef`/`#ifndef`/`#elseif` whose branch is being read.
    IfTrue,
    /// The `#else` branch of an `#if` is being read.
    Else,
    /// `#while`: the condition's bookmark.
    While(Bookmark),
    /// `#for`: the body's bookmark, the loop variable, the end value and the step.
    For {
        /// Where the body starts.
        body: Bookmark,
        /// The loop variable (its name as the scene text writes it).
        var: &'a str,
        /// Last value.
        end: f64,
        /// Increment.
        step: f64,
    },
    /// `#switch` whose matching `#case` is being read (the switch value).
    CaseTrue(f64),
    /// A macro being run.
    Macro,
}

/// An open conditional directive.
#[derive(Debug, Clone)]
pub struct Cond<'a> {
    /// Its state.
    pub kind: CondKind<'a>,
    /// The directive that opened it.
    pub opened_at: Span,
}

/// The tokens lately read in one text, by the byte offset the lexer started from (the
/// end of the token before): a direct-mapped table, so that the body of a loop or a macro
/// shorter than [`CACHE_SLOTS`] bytes or so is lexed once however often it runs. The
/// lexer reads a token from the text and the offset alone, so a cached token is the one
/// it would read.
struct TokenCache<'a> {
    /// By slot: the offset read from ([`EMPTY`] for none) and the token read.
    slots: Box<[(usize, Token<'a>)]>,
}

/// Slots of a [`TokenCache`] (a power of two).
const CACHE_SLOTS: usize = 2048;

/// The offset of a [`TokenCache`] slot that holds no token.
const EMPTY: usize = usize::MAX;

impl<'a> TokenCache<'a> {
    fn new() -> Self {
        let none = Token {
            kind: super::token::TokenKind::Eof,
            span: Span::default(),
        };
        TokenCache {
            slots: vec![(EMPTY, none); CACHE_SLOTS].into_boxed_slice(),
        }
    }

    #[inline]
    fn slot(pos: usize) -> usize {
        pos & (CACHE_SLOTS - 1)
    }

    /// The token read from offset `pos`, if cached.
    #[inline]
    fn get(&self, pos: usize) -> Option<&Token<'a>> {
        let (p, t) = &self.slots[Self::slot(pos)];
        (*p == pos).then_some(t)
    }

    #[inline]
    fn put(&mut self, pos: usize, t: Token<'a>) {
        self.slots[Self::slot(pos)] = (pos, t);
    }
}

/// The include stack, the conditional stack and the read position.
pub struct TokenStream<'a> {
    /// Every text read so far.
    pub sources: &'a SourceMap,
    frames: Vec<Frame<'a>>,
    /// Open conditional directives, innermost last.
    pub conds: Vec<Cond<'a>>,
    /// The token cache of each text, by file id (made when the text is first read).
    caches: Vec<Option<TokenCache<'a>>>,
}

impl std::fmt::Debug for TokenStream<'_> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("TokenStream")
            .field("frames", &self.frames)
            .field("conds", &self.conds)
            .finish_non_exhaustive()
    }
}

/// Deepest nesting of include files and macro calls (POV-Ray allows 32 nested
/// includes; macro recursion is bounded here so that runaway recursion is an error).
pub const MAX_FRAMES: usize = 512;

impl<'a> TokenStream<'a> {
    /// A stream reading source text 0 (the scene file) from its start.
    pub fn new(sources: &'a SourceMap) -> Self {
        let text = sources.get(0).text.as_str();
        TokenStream {
            sources,
            frames: vec![Frame {
                lexer: Lexer::in_file(text, 0),
                kind: FrameKind::Scene,
                cond_base: 0,
            }],
            conds: Vec::new(),
            caches: Vec::new(),
        }
    }

    /// The next token of the innermost frame, directives not carried out; `Eof` at the
    /// end of that frame's text (the caller decides whether to leave the frame).
    #[inline]
    pub fn raw_next(&mut self) -> Result<Token<'a>, LexError> {
        match self.cached_next() {
            Some(t) => Ok(t),
            None => self.lex_next(),
        }
    }

    /// The next token of the innermost frame if it is in the text's cache (the read
    /// position moves past it), else `None` (the position stays).
    #[inline]
    pub fn cached_next(&mut self) -> Option<Token<'a>> {
        let lexer = &mut self.frames.last_mut().expect("the scene frame").lexer;
        let (file, pos) = (lexer.file() as usize, lexer.pos());
        let t = *self.caches.get(file)?.as_ref()?.get(pos)?;
        lexer.set_pos(t.span.end);
        Some(t)
    }

    /// [`TokenStream::raw_next`] into `out`, so that a cached token is copied once.
    #[inline]
    pub fn raw_next_into(&mut self, out: &mut Option<Token<'a>>) -> Result<(), LexError> {
        let lexer = &mut self.frames.last_mut().expect("the scene frame").lexer;
        let (file, pos) = (lexer.file() as usize, lexer.pos());
        if let Some(Some(cache)) = self.caches.get(file)
            && let Some(t) = cache.get(pos)
        {
            lexer.set_pos(t.span.end);
            *out = Some(*t);
            return Ok(());
        }
        *out = Some(self.lex_next()?);
        Ok(())
    }

    /// [`TokenStream::raw_next`] when the token is not cached: lexes it and caches it.
    #[inline(never)]
    fn lex_next(&mut self) -> Result<Token<'a>, LexError> {
        let lexer = &mut self.frames.last_mut().expect("the scene frame").lexer;
        let (file, pos) = (lexer.file() as usize, lexer.pos());
        let t = lexer.next_token()?;
        if self.caches.len() <= file {
            self.caches.resize_with(file + 1, || None);
        }
        self.caches[file]
            .get_or_insert_with(TokenCache::new)
            .put(pos, t);
        Ok(t)
    }

    /// The raw token after `t`, the token just read, without moving; `None` when the
    /// innermost frame no longer reads right after `t` or cannot read on.
    pub fn raw_after(&self, t: Token<'a>) -> Option<Token<'a>> {
        let lexer = &self.top().lexer;
        if lexer.file() != t.span.file || lexer.pos() != t.span.end {
            return None;
        }
        if let Some(Some(cache)) = self.caches.get(lexer.file() as usize)
            && let Some(next) = cache.get(lexer.pos())
        {
            return Some(*next);
        }
        lexer.clone().next_token().ok()
    }

    /// The innermost frame.
    pub fn top(&self) -> &Frame<'a> {
        self.frames.last().expect("the scene frame")
    }

    /// The innermost frame, to move its lexer.
    pub fn top_mut(&mut self) -> &mut Frame<'a> {
        self.frames.last_mut().expect("the scene frame")
    }

    /// Number of frames (1: the scene file alone).
    pub fn depth(&self) -> usize {
        self.frames.len()
    }

    /// Number of include files being read.
    pub fn include_depth(&self) -> usize {
        self.frames
            .iter()
            .filter(|f| matches!(f.kind, FrameKind::Include { .. }))
            .count()
    }

    /// Enters source text `file` at byte `pos`.
    pub fn push(&mut self, file: FileId, pos: usize, kind: FrameKind) {
        let text = self.sources.get(file).text.as_str();
        let mut lexer = Lexer::in_file(text, file);
        lexer.set_pos(pos);
        self.frames.push(Frame {
            lexer,
            kind,
            cond_base: self.conds.len(),
        });
    }

    /// Leaves the innermost frame (never the scene's).
    pub fn pop(&mut self) -> Option<Frame<'a>> {
        if self.frames.len() > 1 {
            self.frames.pop()
        } else {
            None
        }
    }

    /// Where the innermost frame reads now.
    pub fn bookmark(&self) -> Bookmark {
        let top = self.top();
        Bookmark {
            file: top.lexer.file(),
            pos: top.lexer.pos(),
            depth: self.frames.len(),
        }
    }

    /// Moves the innermost frame's read position back to `b`, which must be in its text.
    pub fn seek(&mut self, b: Bookmark) -> bool {
        if b.depth != self.frames.len() || b.file != self.top().lexer.file() {
            return false;
        }
        self.top_mut().lexer.set_pos(b.pos);
        true
    }

    /// The chain of include files and macro calls that led to the current position,
    /// innermost first: "in macro `Ball` called at scene.pov:12:3". A deep chain keeps
    /// its first and last steps.
    pub fn chain(&self) -> Vec<String> {
        let mut steps = self.all_steps();
        if steps.len() > 8 {
            let hidden = steps.len() - 6;
            let tail = steps.split_off(steps.len() - 2);
            steps.truncate(4);
            steps.push(format!("… {hidden} more"));
            steps.extend(tail);
        }
        steps
    }

    fn all_steps(&self) -> Vec<String> {
        self.frames
            .iter()
            .rev()
            .filter_map(|f| match &f.kind {
                FrameKind::Scene => None,
                FrameKind::Include { at } => Some(format!(
                    "in file {} included at {}",
                    self.sources.get(f.lexer.file()).name,
                    self.sources.location(*at)
                )),
                FrameKind::Macro { name, at, .. } => Some(format!(
                    "in macro `{name}` called at {}",
                    self.sources.location(*at)
                )),
            })
            .collect()
    }
}
