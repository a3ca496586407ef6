//! POV-Ray's file I/O security, as its `povray.conf` describes it: how restricted file
//! access is (`[File I/O Security]`: `none`, `read-only`, `restricted`), whether shell
//! commands may run (`[Shellout Security]`), and the folders a scene may read or read
//! and write (`[Permitted Paths]`, `read`/`read+write`, `*` for the folders below too).
//!
//! Every file a scene asks for (an `#include`, an image map, `file_exists`) is checked
//! here after its path is resolved (`..` and symbolic links followed), so that
//! `../../etc/passwd`, an absolute path or a link out of a permitted folder is refused.
//! Besides the configured folders, the scene's own folder and the library paths are
//! readable, as POV-Ray makes them.

use std::fmt;
use std::path::{Component, Path, PathBuf};

/// `[File I/O Security]`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
pub enum IoRestriction {
    /// `none`: any file may be read and written.
    None,
    /// `read-only`: any file may be read; writes only in `read+write` folders.
    ReadOnly,
    /// `restricted`: reads only in permitted folders, writes only in `read+write` ones.
    Restricted,
}

impl IoRestriction {
    /// The keyword of `povray.conf` and of `--io-restrictions`.
    pub fn name(self) -> &'static str {
        match self {
            IoRestriction::None => "none",
            IoRestriction::ReadOnly => "read-only",
            IoRestriction::Restricted => "restricted",
        }
    }

    /// The level a keyword names.
    pub fn from_name(s: &str) -> Option<Self> {
        match s.trim().to_ascii_lowercase().as_str() {
            "none" => Some(IoRestriction::None),
            "read-only" | "readonly" => Some(IoRestriction::ReadOnly),
            "restricted" => Some(IoRestriction::Restricted),
            _ => None,
        }
    }
}

/// One permitted folder.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct PermittedPath {
    /// The folder, resolved.
    pub dir: PathBuf,
    /// Whether the folders below it are permitted too (`read*`, `read+write*`).
    pub recursive: bool,
    /// Whether files may be written there (`read+write`).
    pub write: bool,
}

/// What is asked of a file.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Access {
    /// Reading.
    Read,
    /// Writing (creating, appending).
    Write,
}

/// The rules in force.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct FileAccess {
    /// How restricted access is.
    pub restriction: IoRestriction,
    /// Whether shell commands may run.
    pub shellout: bool,
    /// The permitted folders.
    pub paths: Vec<PermittedPath>,
    /// Where the rules came from (a `povray.conf`, or povrs's built-in copy of Debian's).
    pub origin: String,
}

/// A file the rules do not let a scene touch.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Refusal {
    /// The path as resolved.
    pub path: PathBuf,
    /// Read or write.
    pub access: Access,
    /// The level in force and where it came from.
    pub rule: String,
}

impl fmt::Display for Refusal {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let (what, flag) = match self.access {
            Access::Read => ("reading", "--allow-read"),
            Access::Write => ("writing", "--allow-write"),
        };
        write!(
            f,
            "{what} {} is not permitted: it is outside the permitted folders ({}); allow it with {flag} DIR or --io-restrictions",
            self.path.display(),
            self.rule
        )
    }
}

/// POV-Ray's installation folder on Debian, `%INSTALLDIR%` of `povray.conf`.
pub const INSTALL_DIR: &str = "/usr/share/povray-3.7";

/// The `povray.conf` files POV-Ray reads, system-wide first, then the user's.
fn conf_files() -> Vec<PathBuf> {
    let mut v = vec![
        PathBuf::from("/etc/povray/3.7/povray.conf"),
        PathBuf::from("/usr/local/etc/povray/3.7/povray.conf"),
    ];
    if let Some(h) = std::env::var_os("HOME") {
        v.push(PathBuf::from(h).join(".povray/3.7/povray.conf"));
    }
    v
}

/// Debian's shipped `povray.conf`, which povrs uses when no `povray.conf` exists.
pub const DEBIAN_DEFAULT: &str = "[File I/O Security]\nrestricted\n[Shellout Security]\nforbidden\n[Permitted Paths]\nread* = %INSTALLDIR%/include\nread* = /usr/share/doc/povray/examples\nread* = /etc/povray\nread* = %HOME%\nread+write* = /tmp\nread+write = .\n";

/// `path` made absolute against `cwd`, with `.` and `..` removed and symbolic links
/// followed as far as the path exists (the rest, a file to be created, kept as written).
pub fn resolve(path: &Path, cwd: &Path) -> PathBuf {
    let abs = if path.is_absolute() {
        path.to_path_buf()
    } else {
        cwd.join(path)
    };
    if let Ok(c) = abs.canonicalize() {
        return c;
    }
    // The longest existing ancestor, resolved, then the rest with `..` applied.
    let mut rest: Vec<Component> = Vec::new();
    let mut base = abs.as_path();
    let resolved_base = loop {
        match base.canonicalize() {
            Ok(c) => break c,
            Err(_) => match (base.parent(), base.components().next_back()) {
                (Some(p), Some(last)) => {
                    rest.push(last);
                    base = p;
                }
                _ => break PathBuf::from("/"),
            },
        }
    };
    let mut out = resolved_base;
    for c in rest.into_iter().rev() {
        match c {
            Component::ParentDir => {
                out.pop();
            }
            Component::CurDir => {}
            other => out.push(other.as_os_str()),
        }
    }
    out
}

impl Default for FileAccess {
    /// Debian's shipped rules (without reading any file), for the current folder.
    fn default() -> Self {
        let cwd = std::env::current_dir().unwrap_or_else(|_| PathBuf::from("/"));
        FileAccess::parse(DEBIAN_DEFAULT, "povrs's copy of Debian's povray.conf", &cwd)
    }
}

impl FileAccess {
    /// No restriction at all.
    pub fn unrestricted() -> Self {
        FileAccess {
            restriction: IoRestriction::None,
            shellout: true,
            paths: Vec::new(),
            origin: "no restriction".into(),
        }
    }

    /// Nothing may be read or written (beyond what is permitted afterwards).
    pub fn nothing(origin: &str) -> Self {
        FileAccess {
            restriction: IoRestriction::Restricted,
            shellout: false,
            paths: Vec::new(),
            origin: origin.to_string(),
        }
    }

    /// The rules of a `povray.conf` text; `origin` names it in messages, relative folders
    /// are taken from `cwd`.
    pub fn parse(text: &str, origin: &str, cwd: &Path) -> Self {
        let mut access = FileAccess {
            restriction: IoRestriction::Restricted,
            shellout: false,
            paths: Vec::new(),
            origin: origin.to_string(),
        };
        access.merge(text, cwd);
        access
    }

    /// Adds the rules of another `povray.conf` (the user's after the system's): its level
    /// counts only where it is stricter, its folders are added.
    fn merge(&mut self, text: &str, cwd: &Path) {
        let home = std::env::var_os("HOME").map(PathBuf::from);
        let mut section = String::new();
        for line in text.lines() {
            let line = line.split(';').next().unwrap_or("").trim();
            if line.is_empty() {
                continue;
            }
            if line.starts_with('[') {
                section = line.trim_matches(['[', ']']).trim().to_ascii_lowercase();
                continue;
            }
            match section.as_str() {
                "file i/o security" => {
                    if let Some(r) = IoRestriction::from_name(line) {
                        self.restriction = r;
                    }
                }
                "shellout security" => {
                    self.shellout = line.eq_ignore_ascii_case("allowed");
                }
                "permitted paths" => {
                    let Some((key, value)) = line.split_once('=') else {
                        continue;
                    };
                    let key = key.trim().to_ascii_lowercase();
                    let (kind, recursive) = match key.strip_suffix('*') {
                        Some(k) => (k.trim().to_string(), true),
                        None => (key, false),
                    };
                    let write = match kind.as_str() {
                        "read" => false,
                        "read+write" => true,
                        _ => continue,
                    };
                    let mut value = value.trim().trim_matches('"').to_string();
                    value = value.replace("%INSTALLDIR%", INSTALL_DIR);
                    if value.contains("%HOME%") {
                        match &home {
                            Some(h) => value = value.replace("%HOME%", &h.to_string_lossy()),
                            None => continue,
                        }
                    }
                    self.paths.push(PermittedPath {
                        dir: resolve(Path::new(&value), cwd),
                        recursive,
                        write,
                    });
                }
                _ => {}
            }
        }
    }

    /// The rules POV-Ray would apply here: its system `povray.conf`, then the user's;
    /// Debian's shipped rules when neither exists.
    pub fn load() -> Self {
        let cwd = std::env::current_dir().unwrap_or_else(|_| PathBuf::from("/"));
        let mut found: Option<FileAccess> = None;
        for f in conf_files() {
            let Ok(text) = std::fs::read_to_string(&f) else {
                continue;
            };
            match &mut found {
                None => found = Some(FileAccess::parse(&text, &f.display().to_string(), &cwd)),
                Some(a) => {
                    let before = a.restriction;
                    a.merge(&text, &cwd);
                    a.restriction = a.restriction.max(before);
                    a.origin = format!("{} and {}", a.origin, f.display());
                }
            }
        }
        found.unwrap_or_default()
    }

    /// Permits a folder (and the folders below it) for reading, or reading and writing.
    pub fn permit(&mut self, dir: &Path, write: bool) {
        self.push_path(dir, true, write);
    }

    /// Permits reading the files directly in `dir` (not the folders below it), as
    /// POV-Ray permits reading the folder its output goes to.
    pub fn permit_files_in(&mut self, dir: &Path) {
        self.push_path(dir, false, false);
    }

    /// Adds `dir`, resolved against the current folder, to the permitted paths.
    fn push_path(&mut self, dir: &Path, recursive: bool, write: bool) {
        let cwd = std::env::current_dir().unwrap_or_else(|_| PathBuf::from("/"));
        self.paths.push(PermittedPath {
            dir: resolve(dir, &cwd),
            recursive,
            write,
        });
    }

    /// Follows the link `dir/name` out of a folder installed with POV-Ray (its include
    /// folder holds its fonts as links into a system font folder on Debian): when `dir`
    /// may be read and `dir/name` is a symbolic link, the folder the link leads into may be
    /// read too. Only the caller decides which folders are trusted so: a scene cannot make
    /// links, but the folders a scene names may hold some.
    pub fn follow_link(&mut self, dir: &Path, name: &str) {
        let link = dir.join(name);
        if !self.folder_readable(dir) || !link.is_symlink() {
            return;
        }
        if let Some(target) = link
            .canonicalize()
            .ok()
            .and_then(|t| t.parent().map(Path::to_path_buf))
        {
            self.permit(&target, false);
        }
    }

    /// Whether files directly in `dir` may be read.
    fn folder_readable(&self, dir: &Path) -> bool {
        if self.restriction != IoRestriction::Restricted {
            return true;
        }
        let cwd = std::env::current_dir().unwrap_or_else(|_| PathBuf::from("/"));
        let dir = resolve(dir, &cwd);
        self.paths.iter().any(|p| {
            if p.recursive {
                dir.starts_with(&p.dir)
            } else {
                dir == p.dir
            }
        })
    }

    /// Whether `path` may be read or written; the path as resolved.
    pub fn check(&self, path: &Path, access: Access) -> Result<PathBuf, Refusal> {
        let cwd = std::env::current_dir().unwrap_or_else(|_| PathBuf::from("/"));
        let resolved = resolve(path, &cwd);
        let free = matches!(
            (self.restriction, access),
            (IoRestriction::None, _) | (IoRestriction::ReadOnly, Access::Read)
        );
        if free || self.permits(&resolved, access) {
            return Ok(resolved);
        }
        Err(Refusal {
            path: resolved,
            access,
            rule: format!(
                "File I/O Security `{}` of {}",
                self.restriction.name(),
                self.origin
            ),
        })
    }

    fn permits(&self, resolved: &Path, access: Access) -> bool {
        let parent = resolved.parent().unwrap_or(resolved);
        self.paths.iter().any(|p| {
            (access == Access::Read || p.write)
                && if p.recursive {
                    resolved.starts_with(&p.dir)
                } else {
                    parent == p.dir
                }
        })
    }

    /// One line for `-v`: the level, the shell-out rule, the folders, where they came from.
    pub fn summary(&self) -> String {
        let dirs: Vec<String> = self
            .paths
            .iter()
            .map(|p| {
                format!(
                    "{}{} {}",
                    if p.write { "read+write" } else { "read" },
                    if p.recursive { "*" } else { "" },
                    p.dir.display()
                )
            })
            .collect();
        format!(
            "file I/O {}, shell-out {} ({}); permitted: {}",
            self.restriction.name(),
            if self.shellout {
                "allowed"
            } else {
                "forbidden"
            },
            self.origin,
            if dirs.is_empty() {
                "none".into()
            } else {
                dirs.join(", ")
            }
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn scratch(name: &str) -> PathBuf {
        let d = std::env::temp_dir().join(format!("povrs-access-{name}-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&d);
        std::fs::create_dir_all(&d).unwrap();
        d.canonicalize().unwrap()
    }

    #[test]
    fn an_empty_folder_is_the_current_one() {
        let cwd = std::env::current_dir().unwrap();
        assert_eq!(resolve(Path::new(""), &cwd), resolve(Path::new("."), &cwd));
        assert_eq!(resolve(Path::new(""), &cwd), cwd.canonicalize().unwrap());
    }

    #[test]
    fn reads_povray_conf() {
        let cwd = scratch("conf");
        let a = FileAccess::parse(DEBIAN_DEFAULT, "test", &cwd);
        assert_eq!(a.restriction, IoRestriction::Restricted);
        assert!(!a.shellout);
        assert!(
            a.paths
                .iter()
                .any(|p| p.dir == Path::new("/usr/share/povray-3.7/include")
                    && p.recursive
                    && !p.write)
        );
        assert!(
            a.paths
                .iter()
                .any(|p| p.dir == cwd && !p.recursive && p.write)
        );
        let b = FileAccess::parse(
            "[File I/O Security]\nnone\n[Shellout Security]\nallowed\n",
            "t",
            &cwd,
        );
        assert_eq!(b.restriction, IoRestriction::None);
        assert!(b.shellout);
    }

    #[cfg(unix)]
    #[test]
    fn a_link_is_followed_only_out_of_a_readable_folder_asked_for() {
        let root = scratch("follow");
        let (fonts, elsewhere, hidden) = (
            root.join("fonts"),
            root.join("include"),
            root.join("hidden"),
        );
        for d in [&fonts, &elsewhere, &hidden] {
            std::fs::create_dir_all(d).unwrap();
        }
        std::fs::write(fonts.join("a.ttf"), "x").unwrap();
        std::os::unix::fs::symlink(fonts.join("a.ttf"), elsewhere.join("a.ttf")).unwrap();
        std::os::unix::fs::symlink(fonts.join("a.ttf"), hidden.join("a.ttf")).unwrap();
        let mut a = FileAccess::parse("[File I/O Security]\nrestricted\n", "t", &root);
        a.permit(&elsewhere, false);
        assert!(a.check(&elsewhere.join("a.ttf"), Access::Read).is_err());
        // A folder that may not be read gives no right through its links.
        a.follow_link(&hidden, "a.ttf");
        assert!(a.check(&fonts.join("a.ttf"), Access::Read).is_err());
        a.follow_link(&elsewhere, "a.ttf");
        assert!(a.check(&elsewhere.join("a.ttf"), Access::Read).is_ok());
    }

    #[test]
    fn parent_folders_and_links_are_resolved_before_the_check() {
        let root = scratch("links");
        let allowed = root.join("allowed");
        std::fs::create_dir_all(allowed.join("sub")).unwrap();
        std::fs::write(root.join("secret.txt"), "x").unwrap();
        let mut a = FileAccess::parse("[File I/O Security]\nrestricted\n", "t", &root);
        a.permit(&allowed, false);
        assert!(
            a.check(&allowed.join("sub/../sub/x.inc"), Access::Read)
                .is_ok()
        );
        let escape = allowed.join("../secret.txt");
        let e = a.check(&escape, Access::Read).unwrap_err();
        assert_eq!(e.path, root.join("secret.txt"));
        #[cfg(unix)]
        {
            std::os::unix::fs::symlink(root.join("secret.txt"), allowed.join("link.txt")).unwrap();
            assert!(a.check(&allowed.join("link.txt"), Access::Read).is_err());
        }
        assert!(
            a.check(&allowed.join("new.txt"), Access::Write).is_err(),
            "read-only folder"
        );
        let _ = std::fs::remove_dir_all(&root);
    }

    #[test]
    fn levels() {
        let root = scratch("levels");
        let mut a = FileAccess::parse("[File I/O Security]\nread-only\n", "t", &root);
        assert!(a.check(Path::new("/etc/hostname"), Access::Read).is_ok());
        assert!(a.check(&root.join("out.txt"), Access::Write).is_err());
        a.permit(&root, true);
        assert!(a.check(&root.join("out.txt"), Access::Write).is_ok());
        assert!(
            FileAccess::unrestricted()
                .check(Path::new("/etc/x"), Access::Write)
                .is_ok()
        );
        let _ = std::fs::remove_dir_all(&root);
    }
}
