//! POV-Ray's command-line switches (`+Iscene.pov +W640 +H480 +A0.3 -D ...`) so that povrs
//! can stand in for `povray` in scripts. Matching is case-insensitive and tries the longest
//! switch name first, as POV-Ray does.

use std::path::PathBuf;

use crate::options::{AntialiasOptions, RenderOptions};

/// What a POV-Ray style command line asks for.
#[derive(Debug, Clone, PartialEq)]
pub struct PovInvocation {
    /// Scene file (`+I` or a bare file name).
    pub input: Option<PathBuf>,
    /// Output file (`+O`); `None` means beside the scene with `.png`.
    pub output: Option<PathBuf>,
    /// Whether to write a file at all (`-F` turns it off).
    pub write_file: bool,
    /// `Some(true)` for `+V` (print statistics), `Some(false)` for `-V` (print nothing
    /// but errors), `None` when neither is given.
    pub verbose: Option<bool>,
    /// Render options.
    pub options: RenderOptions,
    /// Switches that were accepted but have no effect in povrs, or were not understood.
    pub warnings: Vec<String>,
}

/// Switch names, longest first within a shared prefix.
const NAMES: &[&str] = &[
    "AM", "AG", "A", "BS", "D", "F", "GA", "GD", "GF", "GR", "GS", "GW", "H", "I", "J", "L", "MV",
    "O", "P", "Q", "R", "UA", "V", "WT", "W", "X",
];

fn parse_num<T: std::str::FromStr>(switch: &str, value: &str) -> Result<T, String> {
    value
        .trim()
        .parse()
        .map_err(|_| format!("switch `{switch}`: `{value}` is not a valid number"))
}

/// True when `arg` looks like a POV-Ray switch or a bare scene file rather than a povrs
/// subcommand.
pub fn looks_like_pov_command_line(first: &str) -> bool {
    first.starts_with('+')
        || (first.starts_with('-') && !first.starts_with("--") && first.len() > 1 && first != "-h")
        || first.ends_with(".pov")
        || first.ends_with(".ini")
}

/// Parses POV-Ray style arguments (without the program name).
pub fn parse(args: &[String]) -> Result<PovInvocation, String> {
    let mut inv = PovInvocation {
        input: None,
        output: None,
        write_file: true,
        verbose: None,
        options: RenderOptions::default(),
        warnings: Vec::new(),
    };
    let mut aa_on = false;
    let mut aa = AntialiasOptions::default();
    for arg in args {
        let (on, body) = match arg.chars().next() {
            Some('+') => (true, &arg[1..]),
            Some('-') => (false, &arg[1..]),
            _ => {
                if arg.to_ascii_lowercase().ends_with(".ini") {
                    inv.warnings.push(format!(
                        "INI file `{arg}` ignored: povrs reads switches only"
                    ));
                } else {
                    inv.input = Some(PathBuf::from(arg));
                }
                continue;
            }
        };
        let upper = body.to_ascii_uppercase();
        let Some(name) = NAMES.iter().find(|n| upper.starts_with(*n)) else {
            inv.warnings.push(format!("unknown switch `{arg}` ignored"));
            continue;
        };
        let value = &body[name.len()..];
        match *name {
            "I" => inv.input = Some(PathBuf::from(value)),
            "O" => {
                if on {
                    inv.output = Some(PathBuf::from(value));
                } else {
                    inv.write_file = false;
                }
            }
            "W" => inv.options.width = parse_num(arg, value)?,
            "H" => inv.options.height = parse_num(arg, value)?,
            "A" => {
                aa_on = on;
                if !value.is_empty() {
                    aa.threshold = parse_num(arg, value)?;
                }
            }
            "AM" => {
                let m: u32 = parse_num(arg, value)?;
                if m != 1 {
                    inv.warnings.push(format!(
                        "`{arg}`: only anti-aliasing method 1 is implemented; using it"
                    ));
                }
            }
            "AG" => aa.gamma = parse_num(arg, value)?,
            "R" => aa.depth = parse_num::<u32>(arg, value)?.clamp(1, 9),
            "J" => {
                aa.jitter = if !on {
                    None
                } else if value.is_empty() {
                    Some(1.0)
                } else {
                    Some(parse_num::<f64>(arg, value)?.clamp(0.0, 1.0))
                };
            }
            "WT" => {
                let n: usize = parse_num(arg, value)?;
                inv.options.threads = Some(n.max(1));
            }
            "L" => inv.options.library_paths.push(PathBuf::from(value)),
            "V" => inv.verbose = Some(on),
            "F" => {
                inv.write_file = on;
                let v = value.to_ascii_uppercase();
                if on && !(v.is_empty() || v == "N" || v == "N8") {
                    inv.warnings.push(format!(
                        "`{arg}`: povrs writes 8-bit PNG only; writing 8-bit PNG"
                    ));
                }
            }
            "BS" => {
                let n: u32 = parse_num(arg, value)?;
                if n != crate::render::BLOCK_SIZE {
                    inv.warnings.push(format!(
                        "`{arg}`: povrs renders in blocks of {} pixels",
                        crate::render::BLOCK_SIZE
                    ));
                }
            }
            "UA" if on => inv.warnings.push(format!(
                "`{arg}`: alpha output is not supported yet; ignored"
            )),
            "MV" => inv.warnings.push(format!(
                "`{arg}`: the language version switch is not supported yet; use #version"
            )),
            // Display, pause, quality, text streams, abort: no effect on the image file.
            _ => {}
        }
    }
    inv.options.antialias = aa_on.then_some(aa);
    Ok(inv)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn args(s: &str) -> Vec<String> {
        s.split_whitespace().map(String::from).collect()
    }

    #[test]
    fn typical_command_line() {
        let inv = parse(&args(
            "+Iscene.pov +Oout.png +W640 +H480 +A0.3 +R3 -D -V +FN +WT2 +Linc",
        ))
        .unwrap();
        assert_eq!(inv.input, Some(PathBuf::from("scene.pov")));
        assert_eq!(inv.output, Some(PathBuf::from("out.png")));
        assert_eq!((inv.options.width, inv.options.height), (640, 480));
        let aa = inv.options.antialias.unwrap();
        assert_eq!((aa.threshold, aa.depth, aa.jitter), (0.3, 3, Some(1.0)));
        assert_eq!(inv.options.threads, Some(2));
        assert_eq!(inv.options.library_paths, vec![PathBuf::from("inc")]);
        assert_eq!(inv.verbose, Some(false));
        assert!(inv.warnings.is_empty(), "{:?}", inv.warnings);
    }

    #[test]
    fn defaults_and_switch_order() {
        let inv = parse(&args("scene.pov")).unwrap();
        assert_eq!((inv.options.width, inv.options.height), (800, 600));
        assert_eq!(inv.options.antialias, None);
        assert_eq!(inv.verbose, None);
        assert_eq!(parse(&args("+V scene.pov")).unwrap().verbose, Some(true));
        // +A then -A: off; -J turns jitter off; lower case works.
        let inv = parse(&args("+a0.2 -j +r2 scene.pov")).unwrap();
        let aa = inv.options.antialias.unwrap();
        assert_eq!((aa.threshold, aa.depth, aa.jitter), (0.2, 2, None));
        let inv = parse(&args("+A -A scene.pov")).unwrap();
        assert_eq!(inv.options.antialias, None);
    }

    #[test]
    fn unknown_switches_warn_bad_numbers_fail() {
        let inv = parse(&args("+Zfoo +Iscene.pov")).unwrap();
        assert_eq!(inv.warnings.len(), 1);
        assert!(parse(&args("+Wabc")).unwrap_err().contains("+Wabc"));
    }

    #[test]
    fn detection() {
        assert!(looks_like_pov_command_line("+Ia.pov"));
        assert!(looks_like_pov_command_line("-D"));
        assert!(looks_like_pov_command_line("a.pov"));
        assert!(!looks_like_pov_command_line("render"));
        assert!(!looks_like_pov_command_line("--help"));
    }
}
