//! Scratch folders under `/tmp` (where POV-Ray's default rules let it write), removed when
//! dropped.

use std::path::{Path, PathBuf};

use crate::Error;

/// A scratch folder, removed with its contents when dropped.
pub struct Scratch(pub PathBuf);

impl Scratch {
    /// A new folder `/tmp/povrs-PREFIX-PID-NANOS`.
    pub fn new(prefix: &str) -> Result<Scratch, Error> {
        let nanos = std::time::SystemTime::now()
            .duration_since(std::time::UNIX_EPOCH)
            .map_or(0, |d| d.subsec_nanos());
        let dir = Path::new("/tmp").join(format!("povrs-{prefix}-{}-{nanos}", std::process::id()));
        std::fs::create_dir_all(&dir).map_err(|e| Error::io(&dir, e))?;
        Ok(Scratch(dir))
    }
}

impl Drop for Scratch {
    fn drop(&mut self) {
        let _ = std::fs::remove_dir_all(&self.0);
    }
}
