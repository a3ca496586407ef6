//! The suite's files: the results table (`results.tsv`), the list of POV-Ray's reference
//! renders (`reference/suite/povray.tsv`) and the floor (`reference/suite/floor.txt`).
//!
//! All are plain text with `#` comment lines on top; the tables are tab-separated with a
//! header line.

use super::cache::PovrayStatus;
use super::classify::Status;

/// One scene's line of the results table.
#[derive(Debug, Clone, PartialEq)]
pub struct Row {
    /// The scene, relative to the examples folder; for a frame of an animation, followed
    /// by `@frame` and its number.
    pub scene: String,
    /// Where it ended.
    pub status: Status,
    /// Why it stopped (see [`super::classify::Verdict::reason`]); for scenes POV-Ray
    /// fails on, POV-Ray's reason; for animations left out, why.
    pub reason: String,
    /// PSNR of povrs's image against POV-Ray's, in dB (infinite when identical).
    pub psnr: Option<f64>,
    /// Percentage of pixels within 2 levels.
    pub within2: Option<f64>,
    /// Largest channel difference.
    pub max_diff: Option<u8>,
    /// POV-Ray's wall-clock seconds.
    pub povray_seconds: Option<f64>,
    /// povrs's wall-clock seconds (the whole `povrs render` process).
    pub povrs_seconds: Option<f64>,
    /// The error as printed (povrs's, or POV-Ray's for scenes it fails on).
    pub message: String,
}

impl Row {
    /// A row with only a scene, status and reason.
    pub fn new(scene: &str, status: Status, reason: &str) -> Row {
        Row {
            scene: scene.to_string(),
            status,
            reason: reason.to_string(),
            psnr: None,
            within2: None,
            max_diff: None,
            povray_seconds: None,
            povrs_seconds: None,
            message: String::new(),
        }
    }
}

/// The header line of the results table.
pub const RESULTS_HEADER: &str =
    "scene\tstatus\treason\tpsnr_db\twithin2_pct\tmax_diff\tpovray_s\tpovrs_s\tmessage";

/// Text safe in one TSV field: tabs and line breaks become spaces.
fn field(s: &str) -> String {
    s.replace(['\t', '\n', '\r'], " ")
}

fn opt<T>(v: Option<T>, f: impl Fn(T) -> String) -> String {
    v.map_or_else(|| "-".to_string(), f)
}

fn psnr_text(p: f64) -> String {
    if p.is_infinite() {
        "inf".into()
    } else {
        format!("{p:.2}")
    }
}

/// Writes the results table: `comments` as `# ` lines, the header, one line per row.
pub fn write_results(comments: &[String], rows: &[Row]) -> String {
    let mut s = String::new();
    for c in comments {
        s.push_str("# ");
        s.push_str(c);
        s.push('\n');
    }
    s.push_str(RESULTS_HEADER);
    s.push('\n');
    for r in rows {
        let line = [
            field(&r.scene),
            r.status.as_str().to_string(),
            field(&r.reason),
            opt(r.psnr, psnr_text),
            opt(r.within2, |w| format!("{w:.3}")),
            opt(r.max_diff, |m| m.to_string()),
            opt(r.povray_seconds, |t| format!("{t:.2}")),
            opt(r.povrs_seconds, |t| format!("{t:.2}")),
            field(&r.message),
        ];
        s.push_str(&line.join("\t"));
        s.push('\n');
    }
    s
}

/// The `# key: value` comments at the top of a table, in order.
pub fn comments(text: &str) -> Vec<(String, String)> {
    text.lines()
        .map_while(|l| l.strip_prefix('#'))
        .filter_map(|l| {
            let (k, v) = l.trim().split_once(": ")?;
            Some((k.trim().to_string(), v.trim().to_string()))
        })
        .collect()
}

/// The value of comment `key` (see [`comments`]).
pub fn comment(text: &str, key: &str) -> Option<String> {
    comments(text)
        .into_iter()
        .find(|(k, _)| k == key)
        .map(|(_, v)| v)
}

/// The data lines of a table after its comments and header, split at tabs, with their
/// line numbers; an error if the header is not `header`.
fn data_lines<'a>(text: &'a str, header: &str) -> Result<Vec<(usize, Vec<&'a str>)>, String> {
    let mut lines = text
        .lines()
        .enumerate()
        .skip_while(|(_, l)| l.starts_with('#'));
    match lines.next() {
        Some((_, h)) if h == header => {}
        Some((n, h)) => {
            return Err(format!(
                "line {}: expected the header `{header}`, found `{h}`",
                n + 1
            ));
        }
        None => return Err("no header line".into()),
    }
    Ok(lines
        .filter(|(_, l)| !l.trim().is_empty())
        .map(|(n, l)| (n + 1, l.split('\t').collect()))
        .collect())
}

fn parse_opt<T: std::str::FromStr>(s: &str, line: usize, what: &str) -> Result<Option<T>, String> {
    if s == "-" {
        return Ok(None);
    }
    s.parse()
        .map(Some)
        .map_err(|_| format!("line {line}: `{s}` is not a valid {what}"))
}

/// Reads a results table written by [`write_results`].
pub fn read_results(text: &str) -> Result<Vec<Row>, String> {
    let mut rows = Vec::new();
    for (n, f) in data_lines(text, RESULTS_HEADER)? {
        if f.len() != 9 {
            return Err(format!("line {n}: {} fields, expected 9", f.len()));
        }
        let status =
            Status::parse(f[1]).ok_or_else(|| format!("line {n}: unknown status `{}`", f[1]))?;
        rows.push(Row {
            scene: f[0].to_string(),
            status,
            reason: f[2].to_string(),
            psnr: parse_opt(f[3], n, "PSNR")?,
            within2: parse_opt(f[4], n, "percentage")?,
            max_diff: parse_opt(f[5], n, "difference")?,
            povray_seconds: parse_opt(f[6], n, "time")?,
            povrs_seconds: parse_opt(f[7], n, "time")?,
            message: f[8].to_string(),
        });
    }
    Ok(rows)
}

/// One line of `povray.tsv`: POV-Ray's reference render of a scene.
#[derive(Debug, Clone, PartialEq)]
pub struct Reference {
    /// The scene, relative to the examples folder.
    pub scene: String,
    /// How POV-Ray's render ended.
    pub status: PovrayStatus,
    /// Its wall-clock seconds.
    pub seconds: f64,
    /// The cache key of the render (which names POV-Ray's version, the switches and the
    /// files read): a reference whose key differs from today's is stale.
    pub key: String,
    /// POV-Ray's reason, for a failure.
    pub message: String,
}

/// The header line of `povray.tsv`.
pub const REFERENCE_HEADER: &str = "scene\tstatus\tseconds\tkey\tmessage";

/// Writes `povray.tsv`.
pub fn write_references(comments: &[String], refs: &[Reference]) -> String {
    let mut s = String::new();
    for c in comments {
        s.push_str("# ");
        s.push_str(c);
        s.push('\n');
    }
    s.push_str(REFERENCE_HEADER);
    s.push('\n');
    for r in refs {
        s.push_str(&format!(
            "{}\t{}\t{:.2}\t{}\t{}\n",
            field(&r.scene),
            r.status.as_str(),
            r.seconds,
            r.key,
            field(&r.message)
        ));
    }
    s
}

/// Reads `povray.tsv`.
pub fn read_references(text: &str) -> Result<Vec<Reference>, String> {
    let mut refs = Vec::new();
    for (n, f) in data_lines(text, REFERENCE_HEADER)? {
        if f.len() != 5 {
            return Err(format!("line {n}: {} fields, expected 5", f.len()));
        }
        refs.push(Reference {
            scene: f[0].to_string(),
            status: PovrayStatus::parse(f[1])
                .ok_or_else(|| format!("line {n}: unknown status `{}`", f[1]))?,
            seconds: f[2]
                .parse()
                .map_err(|_| format!("line {n}: `{}` is not a time", f[2]))?,
            key: f[3].to_string(),
            message: f[4].to_string(),
        });
    }
    Ok(refs)
}

/// The counts the suite is judged by, and that the floor bounds from below.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct Counts {
    /// Scenes POV-Ray renders (the denominator).
    pub scenes: usize,
    /// Of those, scenes povrs renders.
    pub rendered: usize,
    /// Rendered at 30 dB or more.
    pub psnr30: usize,
    /// Rendered at 40 dB or more.
    pub psnr40: usize,
    /// Rendered identically.
    pub identical: usize,
}

impl Counts {
    /// The counts of `rows`.
    pub fn of(rows: &[Row]) -> Counts {
        let mut c = Counts::default();
        for r in rows.iter().filter(|r| r.status.counts()) {
            c.scenes += 1;
            if r.status != Status::Rendered {
                continue;
            }
            c.rendered += 1;
            let psnr = r.psnr.unwrap_or(f64::NEG_INFINITY);
            c.psnr30 += usize::from(psnr >= 30.0);
            c.psnr40 += usize::from(psnr >= 40.0);
            c.identical += usize::from(r.max_diff == Some(0));
        }
        c
    }

    /// The floor's names with their values, in the floor file's order.
    pub fn named(&self) -> [(&'static str, usize); 4] {
        [
            ("rendered", self.rendered),
            ("psnr30", self.psnr30),
            ("psnr40", self.psnr40),
            ("identical", self.identical),
        ]
    }
}

/// Reads a floor file: `name value` lines (`rendered`, `psnr30`, `psnr40`, `identical`),
/// `#` comments. Every name must be there once.
pub fn read_floor(text: &str) -> Result<Counts, String> {
    let mut c = Counts::default();
    let mut seen = Vec::new();
    for (n, line) in text.lines().enumerate() {
        let line = line.split('#').next().unwrap_or("").trim();
        if line.is_empty() {
            continue;
        }
        let mut words = line.split_whitespace();
        let (Some(name), Some(value), None) = (words.next(), words.next(), words.next()) else {
            return Err(format!(
                "line {}: expected `name value`, found `{line}`",
                n + 1
            ));
        };
        let value: usize = value
            .parse()
            .map_err(|_| format!("line {}: `{value}` is not a count", n + 1))?;
        let slot = match name {
            "rendered" => &mut c.rendered,
            "psnr30" => &mut c.psnr30,
            "psnr40" => &mut c.psnr40,
            "identical" => &mut c.identical,
            _ => return Err(format!("line {}: unknown count `{name}`", n + 1)),
        };
        if seen.contains(&name) {
            return Err(format!("line {}: `{name}` is given twice", n + 1));
        }
        seen.push(name);
        *slot = value;
    }
    for (name, _) in c.named() {
        if !seen.contains(&name) {
            return Err(format!("the floor has no `{name}` line"));
        }
    }
    Ok(c)
}

/// The counts of `now` that are below `floor`, described one per string.
pub fn below_floor(now: &Counts, floor: &Counts) -> Vec<String> {
    now.named()
        .into_iter()
        .zip(floor.named())
        .filter(|((_, a), (_, b))| a < b)
        .map(|((name, a), (_, b))| format!("{name}: {a}, below the floor of {b}"))
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn rendered(scene: &str, psnr: f64, max_diff: u8) -> Row {
        Row {
            psnr: Some(psnr),
            within2: Some(99.5),
            max_diff: Some(max_diff),
            povray_seconds: Some(1.25),
            povrs_seconds: Some(0.125),
            ..Row::new(scene, Status::Rendered, "")
        }
    }

    #[test]
    fn results_round_trip() {
        let rows = vec![
            rendered("a/one.pov", f64::INFINITY, 0),
            rendered("a/two.pov", 35.5, 12),
            Row {
                message: "x.pov:1:1: `box`\tis…".into(),
                ..Row::new("b/three.pov", Status::Unsupported, "`box` keyword")
            },
            Row::new(
                "c/anim.pov",
                Status::Animation,
                "frames 1 to 27 in anim.ini",
            ),
        ];
        let text = write_results(&["made by: test".into(), "date: 2026-12-15".into()], &rows);
        assert_eq!(comment(&text, "date").as_deref(), Some("2026-12-15"));
        let back = read_results(&text).unwrap();
        assert_eq!(back.len(), 4);
        assert_eq!(back[0].psnr, Some(f64::INFINITY));
        assert_eq!(back[1].psnr, Some(35.5));
        assert_eq!(
            back[2].message, "x.pov:1:1: `box` is…",
            "tabs become spaces"
        );
        assert_eq!(back[3], rows[3]);
        assert!(read_results("scene\tstatus\n").is_err());
        assert!(read_results(&text.replace("rendered", "drawn")).is_err());
    }

    #[test]
    fn references_round_trip() {
        let refs = vec![Reference {
            scene: "advanced/cliche/cliche.pov".into(),
            status: PovrayStatus::Failed,
            seconds: 0.54,
            key: "00000000000000ab".into(),
            message: "Cannot open file.".into(),
        }];
        let text = write_references(&["povray: POV-Ray 3.7.0.10".into()], &refs);
        assert_eq!(read_references(&text).unwrap(), refs);
    }

    #[test]
    fn counts_leave_out_what_pov_ray_does_not_render() {
        let rows = vec![
            rendered("a", f64::INFINITY, 0),
            rendered("b", 45.0, 3),
            rendered("c", 31.0, 40),
            rendered("d", 12.0, 200),
            Row::new("e", Status::ParseError, "x"),
            Row::new("f", Status::Timeout, "timeout"),
            Row::new("g", Status::PovrayFailed, "y"),
            Row::new("h", Status::PovrayTimeout, "z"),
            Row::new("i", Status::Animation, "w"),
        ];
        let c = Counts::of(&rows);
        assert_eq!(
            c,
            Counts {
                scenes: 6,
                rendered: 4,
                psnr30: 3,
                psnr40: 2,
                identical: 1
            }
        );
    }

    #[test]
    fn floors_are_read_and_enforced() {
        let floor =
            read_floor("# floor\nrendered 3\npsnr30 2 # comment\npsnr40 2\nidentical 0\n").unwrap();
        assert_eq!(floor.rendered, 3);
        let now = Counts {
            scenes: 10,
            rendered: 4,
            psnr30: 1,
            psnr40: 2,
            identical: 0,
        };
        assert_eq!(
            below_floor(&now, &floor),
            vec!["psnr30: 1, below the floor of 2"]
        );
        assert!(below_floor(&floor, &floor).is_empty());
        assert!(
            read_floor("rendered 1\npsnr30 1\npsnr40 1\n").is_err(),
            "identical missing"
        );
        assert!(read_floor("rendered 1\nrendered 2\npsnr30 1\npsnr40 1\nidentical 0").is_err());
        assert!(read_floor("rendered x\n").is_err());
        assert!(read_floor("shiny 1\n").is_err());
    }
}
