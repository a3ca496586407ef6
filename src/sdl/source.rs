//! Every text a parse reads: the scene file, its include files and the files its macros
//! come from, each with a [`FileId`] that the spans of its tokens carry.

use elsa::FrozenVec;

use super::diagnostic::SourceFile;
use super::token::{FileId, Span};

/// The source texts of one parse, in the order they were first read; id 0 is the scene
/// file. Append-only: a text added stays where it is for as long as the map lives, so
/// tokens can borrow from it while later includes are added.
#[derive(Default)]
pub struct SourceMap {
    files: FrozenVec<Box<SourceFile>>,
}

impl std::fmt::Debug for SourceMap {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_list()
            .entries((0..self.files.len()).map(|i| &self.files[i].name))
            .finish()
    }
}

impl SourceMap {
    /// A map holding the scene file alone, as id 0.
    pub fn new(main: SourceFile) -> Self {
        let map = SourceMap::default();
        map.add(main);
        map
    }

    /// Adds a text and returns its id.
    pub fn add(&self, file: SourceFile) -> FileId {
        self.files.push(Box::new(file));
        (self.files.len() - 1) as FileId
    }

    /// The text of `id`; the scene file for an unknown id.
    pub fn get(&self, id: FileId) -> &SourceFile {
        self.files
            .get(id as usize)
            .unwrap_or_else(|| &self.files[0])
    }

    /// The text a span is in.
    pub fn file_of(&self, span: Span) -> &SourceFile {
        self.get(span.file)
    }

    /// The id of a text already read under `name`, if any.
    pub fn find(&self, name: &str) -> Option<FileId> {
        (0..self.files.len())
            .find(|&i| self.files[i].name == name)
            .map(|i| i as FileId)
    }

    /// The texts, in id order.
    pub fn into_files(self) -> Vec<SourceFile> {
        self.files.into_vec().into_iter().map(|b| *b).collect()
    }

    /// Number of texts.
    pub fn len(&self) -> usize {
        self.files.len()
    }

    /// Whether the map is empty (never, once made by [`SourceMap::new`]).
    pub fn is_empty(&self) -> bool {
        self.files.len() == 0
    }

    /// `file:line:column` of the start of a span.
    pub fn location(&self, span: Span) -> String {
        let f = self.file_of(span);
        let (line, col) = f.line_col(span.start);
        format!("{}:{}:{}", f.name, line, col)
    }
}

impl crate::sdl::diagnostic::Locate for SourceMap {
    fn file_for(&self, span: Span) -> &SourceFile {
        self.file_of(span)
    }
}
