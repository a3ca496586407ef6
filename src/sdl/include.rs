//! Where POV-Ray itself looks for include files: the `Library_Path` entries of the
//! `povray.ini` it would read and its standard include folders.

use std::path::PathBuf;

/// POV-Ray 3.7's standard include folders on Unix, as installed by its packages.
const STANDARD_INCLUDE_DIRS: &[&str] = &[
    "/usr/share/povray-3.7/include",
    "/usr/local/share/povray-3.7/include",
];

/// The `povray.ini` POV-Ray would read (the first found of `$POVINI`, `./povray.ini`,
/// `~/.povray/3.7/povray.ini`, `/etc/povray/3.7/povray.ini`, `/usr/local/etc/povray/3.7/povray.ini`).
pub fn default_ini() -> Option<PathBuf> {
    let mut candidates: Vec<PathBuf> = Vec::new();
    if let Some(p) = std::env::var_os("POVINI") {
        candidates.push(p.into());
    }
    candidates.push("povray.ini".into());
    if let Some(h) = std::env::var_os("HOME") {
        candidates.push(PathBuf::from(h).join(".povray/3.7/povray.ini"));
    }
    candidates.push("/etc/povray/3.7/povray.ini".into());
    candidates.push("/usr/local/etc/povray/3.7/povray.ini".into());
    candidates.into_iter().find(|p| p.is_file())
}

/// The `Library_Path` (and `+L`) entries of an ini file's text, in order; `%INSTALLDIR%`
/// and `~` are not expanded beyond `HOME`.
pub fn ini_library_paths(text: &str) -> Vec<PathBuf> {
    let mut out = Vec::new();
    for line in text.lines() {
        let line = line.split(';').next().unwrap_or("").trim();
        let value = if let Some((k, v)) = line.split_once('=') {
            if !k.trim().eq_ignore_ascii_case("library_path") {
                continue;
            }
            v.trim()
        } else if let Some(v) = line.strip_prefix("+L") {
            v.trim()
        } else {
            continue;
        };
        let value = value.trim_matches('"');
        if value.is_empty() {
            continue;
        }
        let path = match value.strip_prefix("~/") {
            Some(rest) => match std::env::var_os("HOME") {
                Some(h) => PathBuf::from(h).join(rest),
                None => PathBuf::from(value),
            },
            None => PathBuf::from(value),
        };
        out.push(path);
    }
    out
}

/// The folders POV-Ray would search after the scene's own: its ini's library paths, then
/// the standard include folders that exist.
pub fn system_library_paths() -> Vec<PathBuf> {
    let mut out = Vec::new();
    if let Some(ini) = default_ini()
        && let Ok(text) = std::fs::read_to_string(&ini)
    {
        out.extend(ini_library_paths(&text));
    }
    for d in STANDARD_INCLUDE_DIRS {
        let p = PathBuf::from(d);
        if p.is_dir() {
            out.push(p);
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reads_library_paths_of_an_ini() {
        let ini = "; comment\nLibrary_Path=/a/b\nlibrary_path = \"/c d\" ; note\nWidth=3\n+L/e\n";
        assert_eq!(
            ini_library_paths(ini),
            vec![
                PathBuf::from("/a/b"),
                PathBuf::from("/c d"),
                PathBuf::from("/e")
            ]
        );
    }
}
