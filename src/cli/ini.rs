//! POV-Ray 3.7's INI files, as its user guide ("Using INI Files") and option reference
//! ("Command-Line and INI-File Options") describe them:
//!
//! - one option per line, `Keyword=VALUE`; keywords are not case-sensitive and spaces
//!   around `=` are allowed; a value may be quoted with `"` or `'`;
//! - text after `;` is a comment; blank lines are permitted (`//` is not a comment);
//! - a line may hold switches instead (`+W80 +H60`), several on one line;
//! - a file name alone on a line reads that INI file there (`.ini` added when it has no
//!   extension), up to ten levels deep;
//! - `[Label]` starts a labelled section; labels are not case-sensitive and may contain
//!   blanks. `file.ini[Label]` (on the command line or on a line) selects one.
//!
//! Which lines are read: without a label only the unlabelled area at the top of the file.
//! With a label, the user guide says the unlabelled area is ignored, but POV-Ray 3.7.0
//! itself reads it and then the labelled section (`povray res.ini[Low]` takes the
//! unlabelled `Input_File_Name` and `Height` as well as `[Low]`'s `Width`); povrs does as
//! the program does. A label that no section has reads the unlabelled area only.
//!
//! Booleans follow the reference: on for `true`, `yes`, `on` or `1`, off for any other
//! value (povrs warns when the value is none of `false`, `no`, `off`, `0` either).
//!
//! Files named inside an INI file are looked for in the current folder, then in the
//! library paths given so far, as POV-Ray does, and must pass the `povray.conf` rules a
//! scene's include files pass; an INI file named on the command line is read as the
//! scene file named there is, without that check.
//!
//! Every key goes through the table of [`super::pov_switches::OPTIONS`], so `Width=640`
//! does exactly what `+W640` does. Options apply in the order read, later ones winning.

use std::path::{Path, PathBuf};

use super::pov_switches::{self, KeyKind, OptionArg, Settings};
use crate::file_access::{Access, FileAccess};

/// How deep INI files may name other INI files: ten levels, as POV-Ray's user guide says.
pub const MAX_NESTING: usize = 10;

/// INI files larger than this are refused.
pub const MAX_INI_BYTES: u64 = 1 << 20;

/// A boolean value as POV-Ray's reference lists them: `Some(true)` for `true`, `yes`,
/// `on`, `1`; `Some(false)` for `false`, `no`, `off`, `0`; `None` for anything else
/// (which POV-Ray takes as off). Case is ignored.
pub fn boolean(value: &str) -> Option<bool> {
    match value.trim().to_ascii_lowercase().as_str() {
        "true" | "yes" | "on" | "1" => Some(true),
        "false" | "no" | "off" | "0" => Some(false),
        _ => None,
    }
}

/// `name[Label]` split into the file name and the label (trimmed); no label without a
/// closing `]` at the end.
pub fn split_section(spec: &str) -> (&str, Option<&str>) {
    if let Some(body) = spec.strip_suffix(']')
        && let Some(open) = body.rfind('[')
    {
        return (&body[..open], Some(body[open + 1..].trim()));
    }
    (spec, None)
}

/// The file an INI name stands for: `.ini` added when the name has no extension.
pub fn with_ini_extension(name: &str) -> PathBuf {
    let p = PathBuf::from(name);
    if p.extension().is_none() {
        p.with_extension("ini")
    } else {
        p
    }
}

/// The line without its comment: everything from the first `;` outside quotes.
pub fn strip_comment(line: &str) -> &str {
    let mut quote = None;
    for (i, c) in line.char_indices() {
        match (quote, c) {
            (None, ';') => return &line[..i],
            (None, '"' | '\'') => quote = Some(c),
            (Some(q), _) if c == q => quote = None,
            _ => {}
        }
    }
    line
}

/// A line of switches split at blanks outside quotes, the quotes removed
/// (`+I"my file.pov"` is one switch).
pub fn tokens(line: &str) -> Vec<String> {
    let mut out = Vec::new();
    let mut cur = String::new();
    let mut started = false;
    let mut quote = None;
    for c in line.chars() {
        match (quote, c) {
            (None, '"' | '\'') => {
                quote = Some(c);
                started = true;
            }
            (Some(q), _) if c == q => quote = None,
            (None, c) if c.is_whitespace() => {
                if started {
                    out.push(std::mem::take(&mut cur));
                    started = false;
                }
            }
            _ => {
                cur.push(c);
                started = true;
            }
        }
    }
    if started {
        out.push(cur);
    }
    out
}

/// A value without the quotes around it, if it has matching ones.
pub fn unquote(v: &str) -> &str {
    let v = v.trim();
    for q in ['"', '\''] {
        if v.len() >= 2 && v.starts_with(q) && v.ends_with(q) {
            return &v[1..v.len() - 1];
        }
    }
    v
}

/// Applies one `Key=Value` option (from an INI line or the command line). An unknown key
/// warns and is ignored; a line with nothing before `=` is an error.
pub fn apply_key_value(s: &mut Settings, text: &str) -> Result<(), String> {
    let text = text.trim();
    let Some((key, value)) = text.split_once('=') else {
        return Err(format!("`{text}` is not of the form Key=Value"));
    };
    let key = key.trim();
    if key.is_empty() {
        return Err(format!("`{text}`: no option name before `=`"));
    }
    let Some(row) = pov_switches::find_key(key) else {
        s.inv
            .warnings
            .push(format!("unknown INI option `{key}` ignored"));
        return Ok(());
    };
    let value = unquote(value);
    let a = match row.kind {
        KeyKind::Bool => {
            let on = boolean(value).unwrap_or_else(|| {
                s.inv.warnings.push(format!(
                    "`{text}`: not a boolean (on/off, true/false, yes/no, 1/0); taken as off, \
                     as POV-Ray does"
                ));
                false
            });
            OptionArg {
                on: Some(on),
                value: None,
                shown: text,
            }
        }
        KeyKind::Value => OptionArg {
            on: None,
            value: Some(value),
            shown: text,
        },
    };
    (row.apply)(s, &a)
}

/// Applies one item of a command line (`depth` 0) or of an INI file's switch or file
/// line (`depth` the file's nesting level): a switch, a `Key=Value` option, a scene file
/// ending in `.pov`, or else an INI file, with an optional `[Label]`.
pub fn apply_item(
    s: &mut Settings,
    item: &str,
    access: &FileAccess,
    depth: usize,
) -> Result<(), String> {
    if item.starts_with('+') || (item.starts_with('-') && item.len() > 1) {
        return pov_switches::apply_switch(s, item);
    }
    if let Some((key, value)) = item.split_once('=') {
        // `Include_Ini=file` reads an INI file where it stands, as a line naming it does.
        if key.trim().eq_ignore_ascii_case("Include_Ini") {
            return apply_ini_file(s, unquote(value), access, depth);
        }
        return apply_key_value(s, item);
    }
    if item.to_ascii_lowercase().ends_with(".pov") {
        s.inv.input = Some(PathBuf::from(item));
        return Ok(());
    }
    apply_ini_file(s, item, access, depth)
}

/// Reads the INI file `item` (with an optional `[Label]`) named on a command line
/// (`depth` 0) or in an INI file at nesting level `depth`.
fn apply_ini_file(
    s: &mut Settings,
    item: &str,
    access: &FileAccess,
    depth: usize,
) -> Result<(), String> {
    let (name, label) = split_section(item);
    let name = name.trim();
    if name.is_empty() {
        return Err(format!("`{item}`: no INI file name"));
    }
    if depth >= MAX_NESTING {
        return Err(format!(
            "`{item}`: INI files nest more than {MAX_NESTING} levels deep"
        ));
    }
    let path = if depth == 0 {
        with_ini_extension(name)
    } else {
        let path = locate(name, &s.inv.options.library_paths)?;
        access
            .check(&path, Access::Read)
            .map_err(|r| format!("cannot read INI file `{name}`: {r}"))?;
        path
    };
    read_file(s, &path, label, access, depth + 1)
}

/// Reads the `povray.ini` POV-Ray reads before its command line (see
/// [`crate::sdl::include::default_ini`]), as an INI file named on the command line.
pub fn apply_default_ini(s: &mut Settings, path: &Path, access: &FileAccess) -> Result<(), String> {
    read_file(s, path, None, access, 1)
}

/// Where a nested INI file is: as named when absolute, else in the current folder, then
/// in each library path.
fn locate(name: &str, library_paths: &[PathBuf]) -> Result<PathBuf, String> {
    let file = with_ini_extension(name);
    if file.is_absolute() {
        return Ok(file);
    }
    let mut candidates = vec![file.clone()];
    candidates.extend(library_paths.iter().map(|l| l.join(&file)));
    candidates
        .iter()
        .find(|c| c.is_file())
        .cloned()
        .ok_or_else(|| {
            let places: Vec<String> = candidates.iter().map(|c| c.display().to_string()).collect();
            format!(
                "cannot find INI file `{name}` (looked for {})",
                places.join(", ")
            )
        })
}

/// Reads the INI file at `path` (already found and checked) and applies the lines
/// `label` selects.
fn read_file(
    s: &mut Settings,
    path: &Path,
    label: Option<&str>,
    access: &FileAccess,
    depth: usize,
) -> Result<(), String> {
    let shown = path.display().to_string();
    let cannot = |e: std::io::Error| format!("cannot read INI file `{shown}`: {e}");
    let len = std::fs::metadata(path).map_err(cannot)?.len();
    if len > MAX_INI_BYTES {
        return Err(format!(
            "INI file `{shown}` is {len} bytes, more than the limit of {MAX_INI_BYTES}"
        ));
    }
    let bytes = std::fs::read(path).map_err(cannot)?;
    let text = String::from_utf8_lossy(&bytes);
    apply_text(s, &text, &shown, label, access, depth)
}

/// Applies the text of an INI file named `shown` (for messages): the unlabelled area and,
/// when `label` is given, the sections with that label. Warnings and errors are prefixed
/// with `file:line:`.
pub fn apply_text(
    s: &mut Settings,
    text: &str,
    shown: &str,
    label: Option<&str>,
    access: &FileAccess,
    depth: usize,
) -> Result<(), String> {
    let mut reading = true;
    for (i, raw) in text.lines().enumerate() {
        let at = format!("{shown}:{}:", i + 1);
        let line = strip_comment(raw).trim();
        if line.is_empty() {
            continue;
        }
        if let Some(rest) = line.strip_prefix('[') {
            let name = rest.split(']').next().unwrap_or("").trim();
            reading = label.is_some_and(|l| l.eq_ignore_ascii_case(name));
            continue;
        }
        if !reading {
            continue;
        }
        let before = s.inv.warnings.len();
        s.place = Some(at.trim_end_matches(':').to_string());
        let result = if line.starts_with('+') || line.starts_with('-') {
            tokens(line)
                .iter()
                .try_for_each(|t| apply_item(s, t, access, depth))
        } else {
            // A `Key=Value` (an `Include_Ini` among them, which reads a file), or the
            // name of a file, which may be quoted.
            let item = if line.contains('=') {
                line
            } else {
                unquote(line)
            };
            apply_item(s, item, access, depth)
        };
        for w in &mut s.inv.warnings[before..] {
            *w = match w.strip_prefix(pov_switches::NOTE) {
                Some(note) => format!("{}{at} {note}", pov_switches::NOTE),
                None => format!("{at} {w}"),
            };
        }
        s.place = None;
        result.map_err(|e| format!("{at} {e}"))?;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::options::AntialiasOptions;

    fn run(
        text: &str,
        label: Option<&str>,
    ) -> Result<super::super::pov_switches::PovInvocation, String> {
        let mut s = Settings::default();
        apply_text(&mut s, text, "t.ini", label, &FileAccess::unrestricted(), 1)?;
        Ok(s.finish())
    }

    fn scratch(name: &str) -> PathBuf {
        let d = std::env::temp_dir().join(format!("povrs-ini-{name}-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&d);
        std::fs::create_dir_all(&d).unwrap();
        d.canonicalize().unwrap()
    }

    #[test]
    fn keys_comments_and_switch_lines() {
        let inv = run(
            "; a comment\n\n  input_file_name = \"my scene.pov\" ; trailing\nWIDTH=320\n\
             Height = 240\n+A0.2 -J +R2\nLibrary_Path=a\nLibrary_Path='b'\nOutput_File_Name=o.png\n",
            None,
        )
        .unwrap();
        assert_eq!(inv.input, Some(PathBuf::from("my scene.pov")));
        assert_eq!(inv.output, Some(PathBuf::from("o.png")));
        assert_eq!((inv.options.width, inv.options.height), (320, 240));
        let aa = inv.options.antialias.unwrap();
        assert_eq!((aa.threshold, aa.depth, aa.jitter), (0.2, 2, None));
        assert_eq!(
            inv.options.library_paths,
            vec![PathBuf::from("a"), PathBuf::from("b")]
        );
        assert!(inv.warnings.is_empty(), "{:?}", inv.warnings);
    }

    #[test]
    fn keys_do_what_their_switches_do() {
        let ini = run(
            "Antialias=on\nAntialias_Threshold=0.1\nAntialias_Depth=4\nAntialias_Gamma=1.0\n\
             Jitter=yes\nJitter_Amount=0.5\nWork_Threads=3\nVerbose=off\nOutput_to_File=false\n\
             Display=on\nPause_When_Done=true\nSampling_Method=1\nRender_Block_Size=32\n\
             Output_File_Type=N\nStart_Row=0.25\nEnd_Row=0.5\nStart_Column=10\nEnd_Column=100\n",
            None,
        )
        .unwrap();
        let mut s = Settings::default();
        for a in
            "+A0.1 +R4 +AG1.0 +J0.5 +WT3 -V -F +D +P +AM1 +BS32 +FN +SR0.25 +ER0.5 +SC10 +EC100"
                .split(' ')
        {
            pov_switches::apply_switch(&mut s, a).unwrap();
        }
        let sw = s.finish();
        // +FN turns file output back on; Output_File_Type alone does not.
        assert!(sw.write_file);
        assert!(!ini.write_file);
        assert_eq!(ini.options, sw.options);
        assert_eq!(ini.verbose, sw.verbose);
        assert_eq!(
            ini.options.antialias,
            Some(AntialiasOptions {
                threshold: 0.1,
                depth: 4,
                jitter: Some(0.5),
                gamma: 1.0
            })
        );
        assert_eq!(ini.options.region.unwrap().end_column, Some(100.0));
        // `Display=on` and `Pause_When_Done` are accepted with a note, located.
        assert_eq!(ini.warnings.len(), 2, "{:?}", ini.warnings);
        assert!(
            ini.warnings[0].starts_with("note: t.ini:10: `Display=on`"),
            "{:?}",
            ini.warnings
        );
    }

    #[test]
    fn booleans() {
        for (v, on) in [
            ("on", true),
            ("TRUE", true),
            ("yes", true),
            ("1", true),
            ("off", false),
            ("False", false),
            ("no", false),
            ("0", false),
        ] {
            let inv = run(&format!("Antialias={v}\n"), None).unwrap();
            assert_eq!(inv.options.antialias.is_some(), on, "{v}");
            assert!(inv.warnings.is_empty());
        }
        let inv = run("Antialias=on\nAntialias=maybe\n", None).unwrap();
        assert_eq!(inv.options.antialias, None);
        assert!(
            inv.warnings[0].starts_with("t.ini:2: "),
            "{:?}",
            inv.warnings
        );
    }

    #[test]
    fn sections() {
        let text = "+W120 +H100\n[Low]\n+W80 +H60\n[Med]\nWidth=320\n[Really High]\nWidth=800\n";
        let size = |label| {
            let inv = run(text, label).unwrap();
            (inv.options.width, inv.options.height)
        };
        assert_eq!(size(None), (120, 100));
        assert_eq!(size(Some("low")), (80, 60));
        assert_eq!(size(Some("MED")), (320, 100));
        assert_eq!(size(Some("really high")), (800, 100));
        assert_eq!(size(Some("none such")), (120, 100));
        assert_eq!(split_section("res.ini[Med]"), ("res.ini", Some("Med")));
        assert_eq!(
            split_section("res[ Really High ]"),
            ("res", Some("Really High"))
        );
        assert_eq!(split_section("res.ini"), ("res.ini", None));
    }

    #[test]
    fn unknown_unsupported_and_shell_keys_warn_by_name() {
        let inv = run(
            "Frobnicate=3\nVista_Buffer=on\nPre_Scene_Command=rm -rf x\nOutput_Alpha=on\n\
             Bits_Per_Color=12\nField_Render=on\nOutput_Alpha=off\nDeclare=A=1\n",
            None,
        )
        .unwrap();
        let w = &inv.warnings;
        assert_eq!(w.len(), 4, "{w:?}");
        assert!(w[0].starts_with("t.ini:1: ") && w[0].contains("`Frobnicate`"));
        assert!(w[1].contains("Vista_Buffer=on") && w[1].contains("not supported"));
        assert!(w[2].contains("Bits_Per_Color"));
        assert!(w[3].starts_with("t.ini:6: ") && w[3].contains("Field_Render"));
        // Shell-outs are kept, to be run (or refused by name) when the render starts.
        assert_eq!(inv.shellouts.keys(), ["Pre_Scene_Command"]);
        // `Output_Alpha` is supported: on, then off again.
        assert!(!inv.options.output_format.alpha);
        assert_eq!(inv.options.declares, vec![("A".to_string(), 1.0)]);
    }

    #[test]
    fn malformed_lines_are_located_errors() {
        let e = run("Width=320\n\nWidth=abc\n", None).unwrap_err();
        assert!(e.starts_with("t.ini:3: ") && e.contains("abc"), "{e}");
        let e = run("; x\n=3\n", None).unwrap_err();
        assert!(
            e.starts_with("t.ini:2: ") && e.contains("no option name"),
            "{e}"
        );
        let e = run("+W10 +Hx\n", None).unwrap_err();
        assert!(e.starts_with("t.ini:1: ") && e.contains("+Hx"), "{e}");
        let e = run("Width\n", None).unwrap_err();
        assert!(e.starts_with("t.ini:1: ") && e.contains("Width.ini"), "{e}");
    }

    #[test]
    fn nesting_order_and_refusals() {
        let dir = scratch("nest");
        std::fs::write(dir.join("inner.ini"), "Width=20\nHeight=abc\n").unwrap();
        std::fs::write(dir.join("size.ini"), "Width=30\n[Big]\nWidth=90\n").unwrap();
        std::fs::write(dir.join("self.ini"), "self\n").unwrap();
        let access = FileAccess::unrestricted();
        let lib = format!("Library_Path={}\n", dir.display());
        let go = |text: &str| {
            let mut s = Settings::default();
            apply_text(&mut s, text, "t.ini", None, &access, 1).map(|()| s.finish())
        };
        // Found through the library path; later lines win; a section on a line.
        let inv = go(&format!("{lib}Width=10\nsize\nHeight=5\n")).unwrap();
        assert_eq!((inv.options.width, inv.options.height), (30, 5));
        let inv = go(&format!("{lib}size[big]\n")).unwrap();
        assert_eq!(inv.options.width, 90);
        let inv = go(&format!("{lib}size.ini\nWidth=7\n")).unwrap();
        assert_eq!(inv.options.width, 7);
        // `Include_Ini=` reads the file where it stands, section included.
        let inv = go(&format!(
            "{lib}Width=3\nInclude_Ini=\"size[Big]\"\nHeight=4\n"
        ))
        .unwrap();
        assert_eq!((inv.options.width, inv.options.height), (90, 4));
        // A value ending in `.pov` is an option's value, not a scene named on its own.
        let inv = go("Input_File_Name=ball.pov\n").unwrap();
        assert_eq!(inv.input.as_deref(), Some(std::path::Path::new("ball.pov")));
        // An error inside the nested file names both places.
        let e = go(&format!("{lib}inner\n")).unwrap_err();
        assert!(
            e.starts_with("t.ini:2: ") && e.contains("inner.ini:2:"),
            "{e}"
        );
        // A file that names itself stops at the nesting limit.
        let e = go(&format!("{lib}self\n")).unwrap_err();
        assert!(e.contains("levels deep"), "{e}");
        let e = go("no_such_file\n").unwrap_err();
        assert!(e.contains("no_such_file"), "{e}");
        // The povray.conf rules apply to nested INI files.
        let strict = FileAccess::nothing("test rules");
        let mut s = Settings::default();
        let e = apply_text(&mut s, &format!("{lib}size\n"), "t.ini", None, &strict, 1).unwrap_err();
        assert!(
            e.contains("size.ini") && e.contains("not permitted") && e.contains("test rules"),
            "{e}"
        );
        let _ = std::fs::remove_dir_all(&dir);
    }

    #[test]
    fn command_line_ini_files_apply_in_order() {
        let dir = scratch("order");
        let a = dir.join("a.ini");
        std::fs::write(&a, "Width=10\nHeight=10\n").unwrap();
        std::fs::write(dir.join("b.ini"), "Width=20\n").unwrap();
        let args: Vec<String> = [
            a.display().to_string(),
            "+H30".into(),
            dir.join("b").display().to_string(),
            "Height=40".into(),
        ]
        .into();
        let inv = pov_switches::parse_after(&args, &FileAccess::nothing("t"), None).unwrap();
        assert_eq!((inv.options.width, inv.options.height), (20, 40));
        let e =
            pov_switches::parse_after(&["missing.ini".into()], &FileAccess::unrestricted(), None)
                .unwrap_err();
        assert!(e.contains("missing.ini"), "{e}");
        let _ = std::fs::remove_dir_all(&dir);
    }

    #[test]
    fn text_helpers() {
        assert_eq!(strip_comment("a=\"x;y\" ; c"), "a=\"x;y\" ");
        assert_eq!(
            tokens("+I\"my file.pov\"  +W2 '+H3'"),
            vec!["+Imy file.pov", "+W2", "+H3"]
        );
        assert_eq!(unquote(" 'a b' "), "a b");
        assert_eq!(with_ini_extension("res"), PathBuf::from("res.ini"));
        assert_eq!(with_ini_extension("res.cfg"), PathBuf::from("res.cfg"));
    }
}
