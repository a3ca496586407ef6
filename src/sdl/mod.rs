//! The language stage: POV-Ray scene text → syntax tree.
//!
//! [`lexer`] (nom combinators) cuts the text into tokens on demand; [`stream`] is the
//! token layer between it and the grammar (include files, macro bodies, the conditional
//! stack with its loop bookmarks); [`parser`] carries out directives in that layer and
//! evaluates expressions and declarations while it reads, as POV-Ray does, and produces
//! an [`ast::SceneFile`]. Declared names live in [`symbols`] and hold a [`value::Value`].
//! Every error is a [`diagnostic::SyntaxError`] naming file, line and column, and the
//! include/macro chain that led there.

pub mod ast;
pub mod diagnostic;
pub mod include;
pub mod keywords;
pub mod lexer;
pub mod numeric;
pub mod parser;
pub mod source;
pub mod stream;
pub mod symbols;
pub mod token;
pub mod value;

pub use diagnostic::{SourceFile, SyntaxError};
pub use parser::{ParseContext, parse_scene};

#[cfg(test)]
mod tests;
