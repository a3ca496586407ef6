//! The library's error type.

use std::fmt;
use std::path::{Path, PathBuf};

use crate::sdl::SyntaxError;

/// Why povrs could not render.
#[derive(Debug)]
pub enum Error {
    /// The scene text is wrong at a known place.
    Syntax(Box<SyntaxError>),
    /// A file could not be read or written.
    Io {
        /// The file.
        path: PathBuf,
        /// What the system said.
        source: std::io::Error,
    },
    /// The options cannot be used (for example a zero image size).
    Options(String),
    /// The image could not be encoded.
    Encode(String),
}

impl Error {
    /// An I/O error about `path`.
    pub fn io(path: &Path, source: std::io::Error) -> Self {
        Error::Io {
            path: path.to_path_buf(),
            source,
        }
    }
}

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Error::Syntax(e) => {
                f.write_str(&e.headline())?;
                match e.others.len() {
                    0 => Ok(()),
                    1 => f.write_str(" (and 1 more error)"),
                    n => write!(f, " (and {n} more errors)"),
                }
            }
            Error::Io { path, source } => write!(f, "{}: {}", path.display(), source),
            Error::Options(m) => f.write_str(m),
            Error::Encode(m) => write!(f, "cannot encode the image: {m}"),
        }
    }
}

impl std::error::Error for Error {
    fn source(&self) -> Option<&(dyn std::error::Error + 'static)> {
        match self {
            Error::Syntax(e) => Some(e.as_ref()),
            Error::Io { source, .. } => Some(source),
            _ => None,
        }
    }
}
