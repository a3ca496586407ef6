//! Running the `povray` binary that povrs is compared with.

use std::path::Path;
use std::process::Command;

/// The version line of `povray --version`: the first line that starts with "POV-Ray",
/// else the first that names it.
pub fn banner(povray: &Path) -> std::io::Result<String> {
    let out = Command::new(povray).arg("--version").output()?;
    let text = format!(
        "{}{}",
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr)
    );
    Ok(text
        .lines()
        .find(|l| l.starts_with("POV-Ray"))
        .or_else(|| text.lines().find(|l| l.contains("POV-Ray")))
        .unwrap_or("POV-Ray (version unknown)")
        .trim()
        .to_string())
}
