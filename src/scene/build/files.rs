//! Where the files a scene names are found.

use std::path::{Path, PathBuf};

/// Where the files a scene names (image maps) are looked for: the scene's folder, the
/// current folder, the library paths, then a table of embedded files (matched by file
/// name), in that order. Absolute names are only read as they are.
#[derive(Debug, Clone, Copy, Default)]
pub struct FileResolver<'a> {
    /// Folder of the scene file, if it came from a file.
    pub base_dir: Option<&'a Path>,
    /// `+L` / `-L` folders.
    pub library_paths: &'a [PathBuf],
    /// Files compiled into the binary: (file name, contents).
    pub embedded: &'a [(&'a str, &'a [u8])],
    /// The rules a file must pass before it is read (`None`: any file).
    pub access: Option<&'a crate::file_access::FileAccess>,
}

impl FileResolver<'_> {
    /// The contents of the file `name`, or why it could not be read.
    pub fn read(&self, name: &str) -> Result<Vec<u8>, String> {
        let path = Path::new(name);
        let mut candidates: Vec<PathBuf> = Vec::new();
        if path.is_absolute() {
            candidates.push(path.to_path_buf());
        } else {
            if let Some(b) = self.base_dir {
                candidates.push(b.join(path));
            }
            candidates.push(path.to_path_buf());
            candidates.extend(self.library_paths.iter().map(|l| l.join(path)));
        }
        // The scene's own folder may be the current one: look there once.
        let mut seen = std::collections::HashSet::new();
        candidates.retain(|c| seen.insert(c.clone()));
        let mut first_error = None;
        for c in &candidates {
            if let Some(access) = self.access
                && c.is_file()
                && let Err(refusal) = access.check(c, crate::file_access::Access::Read)
            {
                first_error.get_or_insert_with(|| refusal.to_string());
                continue;
            }
            match std::fs::read(c) {
                Ok(b) => return Ok(b),
                Err(e) if e.kind() == std::io::ErrorKind::NotFound => {}
                Err(e) => {
                    first_error.get_or_insert_with(|| format!("{}: {e}", c.display()));
                }
            }
        }
        let base = path.file_name().and_then(|f| f.to_str()).unwrap_or(name);
        if let Some((_, bytes)) = self.embedded.iter().find(|(n, _)| *n == base || *n == name) {
            return Ok(bytes.to_vec());
        }
        Err(first_error.unwrap_or_else(|| {
            let places: Vec<String> = candidates.iter().map(|c| c.display().to_string()).collect();
            format!("file not found (looked for {})", places.join(", "))
        }))
    }
}
