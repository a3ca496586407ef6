//! The language stage: POV-Ray scene text → syntax tree.
//!
//! [`lexer`] (nom combinators) cuts the text into tokens on demand; [`parser`] evaluates
//! expressions and directives while it reads, as POV-Ray does, and produces an
//! [`ast::SceneFile`]. Every error is a [`diagnostic::SyntaxError`] naming file, line and
//! column.

pub mod ast;
pub mod diagnostic;
pub mod expr;
pub mod keywords;
pub mod lexer;
pub mod parser;
pub mod token;

pub use diagnostic::{SourceFile, SyntaxError};
pub use parser::{ParseContext, parse_scene};

#[cfg(test)]
mod tests;
