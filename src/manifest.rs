//! The reference manifest, `reference/manifest.txt`: which scenes have a POV-Ray reference
//! render, at what size and anti-aliasing, and how closely povrs must match it.
//!
//! One implementation shared by `povrs check`, `povrs contact-sheet` and the fidelity
//! tests. Each non-comment line has seven columns, and an optional eighth:
//!
//! ```text
//! # id          scene                 width height aa   min_psnr min_within2
//! phong-5       lecture/phong-5.pov   320   240    off  45       99.9
//! phong-5-aa    lecture/phong-5.pov   320   240    0.3  40       -
//! ```
//!
//! `aa` is `off` or an anti-aliasing threshold (method 1, depth 3, jitter on: POV-Ray's
//! defaults); `min_within2` is `-` for no limit; the eighth column, when present, is the
//! `clock` of the render (`+K`), so that frames of an animation have references. `#`
//! starts a comment anywhere on a line.

use std::collections::HashSet;
use std::path::{Path, PathBuf};

use crate::compare::Metrics;
use crate::options::{AntialiasOptions, RenderOptions};

/// One line of the manifest.
#[derive(Debug, Clone, PartialEq)]
pub struct Entry {
    /// Output name: the reference is `reference/<id>.png`.
    pub id: String,
    /// Scene file, relative to `scenes/`.
    pub scene: String,
    /// Image width in pixels.
    pub width: u32,
    /// Image height in pixels.
    pub height: u32,
    /// `None` for `off`, otherwise the anti-aliasing threshold.
    pub aa: Option<f64>,
    /// The `aa` column as written (`off`, `0.3`).
    pub aa_text: String,
    /// Lowest accepted PSNR against the reference, in dB.
    pub min_psnr: f64,
    /// Lowest accepted percentage of pixels within 2 levels; `None` for `-`.
    pub min_within2: Option<f64>,
    /// The optional eighth column: the `clock` of the render (POV-Ray's `+K`), for
    /// frames of an animation; `None` when absent.
    pub clock: Option<f64>,
}

impl Entry {
    /// The render options of this entry: its size, and POV-Ray's default anti-aliasing
    /// (depth 3, jitter 1, gamma 2.5) at its threshold when `aa` is not `off`.
    pub fn render_options(&self) -> RenderOptions {
        RenderOptions {
            width: self.width,
            height: self.height,
            antialias: self.aa.map(|threshold| AntialiasOptions {
                threshold,
                ..Default::default()
            }),
            frame: crate::animation::AnimationOptions {
                clock: self.clock,
                ..Default::default()
            }
            .still_clock(),
            ..Default::default()
        }
    }

    /// POV-Ray switches for this entry, exactly as `reference/render.sh` passes them
    /// (after `+I<scene> +O<output>`, run from the project folder): size, the scene's
    /// folder as a library path (POV-Ray looks for image maps there only through it), no
    /// display, no text streams, one thread, 8-bit PNG, and `-A` or `+A<threshold> +R3`.
    pub fn povray_switches(&self) -> Vec<String> {
        let folder = std::path::Path::new("scenes").join(&self.scene);
        let folder = folder.parent().unwrap_or(std::path::Path::new("scenes"));
        let mut s = vec![
            format!("+W{}", self.width),
            format!("+H{}", self.height),
            format!("+L{}", folder.display()),
            "-D".into(),
            "-V".into(),
            "-GA".into(),
            "+WT1".into(),
            "+FN8".into(),
        ];
        if self.aa.is_some() {
            s.push(format!("+A{}", self.aa_text));
            s.push("+R3".into());
        } else {
            s.push("-A".into());
        }
        if let Some(k) = self.clock {
            s.push(format!("+K{k}"));
        }
        s
    }

    /// Scene file under the project folder `root`.
    pub fn scene_path(&self, root: &Path) -> PathBuf {
        root.join("scenes").join(&self.scene)
    }

    /// Reference image under the project folder `root`.
    pub fn reference_path(&self, root: &Path) -> PathBuf {
        root.join("reference").join(format!("{}.png", self.id))
    }

    /// True when `m` meets this entry's PSNR and within-2 thresholds.
    pub fn accepts(&self, m: &Metrics) -> bool {
        m.psnr >= self.min_psnr && self.within2_ok(m)
    }

    /// True when `m` meets this entry's within-2 threshold (or it has none).
    pub fn within2_ok(&self, m: &Metrics) -> bool {
        self.min_within2.is_none_or(|min| m.within2 >= min)
    }
}

/// Path of the manifest under the project folder `root`.
pub fn manifest_path(root: &Path) -> PathBuf {
    root.join("reference").join("manifest.txt")
}

/// Parses manifest text; `Err` names the offending line.
pub fn parse(text: &str) -> Result<Vec<Entry>, String> {
    let mut entries = Vec::new();
    let mut seen = HashSet::new();
    for (index, raw) in text.lines().enumerate() {
        let line_no = index + 1;
        let line = raw.split('#').next().unwrap_or("");
        let cols: Vec<&str> = line.split_whitespace().collect();
        if cols.is_empty() {
            continue;
        }
        if cols.len() != 7 && cols.len() != 8 {
            return Err(format!(
                "manifest line {line_no}: expected 7 or 8 columns \
                 (id scene width height aa min_psnr min_within2 [clock]), found {}",
                cols.len()
            ));
        }
        let number = |what: &str, s: &str| -> Result<f64, String> {
            s.parse::<f64>()
                .ok()
                .filter(|v| v.is_finite())
                .ok_or_else(|| format!("manifest line {line_no}: bad {what} '{s}'"))
        };
        let size = |what: &str, s: &str| -> Result<u32, String> {
            s.parse::<u32>()
                .ok()
                .filter(|&v| v > 0)
                .ok_or_else(|| format!("manifest line {line_no}: bad {what} '{s}'"))
        };
        let id = cols[0].to_string();
        if !seen.insert(id.clone()) {
            return Err(format!("manifest line {line_no}: duplicate id '{id}'"));
        }
        let aa = match cols[4] {
            "off" => None,
            s => {
                let t = number("aa threshold", s)?;
                if !(0.0..=1.0).contains(&t) {
                    return Err(format!(
                        "manifest line {line_no}: aa threshold {t} outside 0..1"
                    ));
                }
                Some(t)
            }
        };
        let min_within2 = match cols[6] {
            "-" => None,
            s => Some(number("min_within2", s)?),
        };
        entries.push(Entry {
            id,
            scene: cols[1].to_string(),
            width: size("width", cols[2])?,
            height: size("height", cols[3])?,
            aa,
            aa_text: cols[4].to_string(),
            min_psnr: number("min_psnr", cols[5])?,
            min_within2,
            clock: cols.get(7).map(|k| number("clock", k)).transpose()?,
        });
    }
    Ok(entries)
}

/// Reads and parses `reference/manifest.txt` under the project folder `root`.
pub fn load(root: &Path) -> Result<Vec<Entry>, String> {
    let path = manifest_path(root);
    let text = std::fs::read_to_string(&path)
        .map_err(|e| format!("cannot read {}: {e}", path.display()))?;
    parse(&text).map_err(|e| format!("{}: {e}", path.display()))
}

/// The entries named by `wanted`, in the manifest's order. A name selects the entry with
/// that id, or every entry whose scene is that file (`shadows.pov`, `scenes/shadows.pov`).
/// An empty `wanted` selects every entry; a name that selects nothing is an error.
pub fn select(entries: &[Entry], wanted: &[String]) -> Result<Vec<Entry>, String> {
    if wanted.is_empty() {
        return Ok(entries.to_vec());
    }
    let matches = |e: &Entry, w: &str| {
        let w = w.strip_prefix("scenes/").unwrap_or(w);
        e.id == w || e.scene == w
    };
    for w in wanted {
        if !entries.iter().any(|e| matches(e, w)) {
            return Err(format!(
                "`{w}` is neither an id nor a scene of the manifest"
            ));
        }
    }
    Ok(entries
        .iter()
        .filter(|e| wanted.iter().any(|w| matches(e, w)))
        .cloned()
        .collect())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parses_and_rejects_bad_lines() {
        let good = "# comment\n\nid a.pov 4 3 off 45 99.9 # trailing\nid2 b.pov 4 3 0.3 40 -\n";
        let entries = parse(good).unwrap();
        assert_eq!(entries.len(), 2);
        assert_eq!(entries[0].aa, None);
        assert_eq!(entries[0].min_within2, Some(99.9));
        assert_eq!(entries[1].aa, Some(0.3));
        assert_eq!(entries[1].min_within2, None);
        assert!(parse("id a.pov 4 3 off 45\n").is_err());
        assert!(parse("id a.pov 4 x off 45 -\n").is_err());
        assert!(parse("id a.pov 4 3 on 45 -\n").is_err());
        assert!(parse("id a.pov 4 3 off 45 -\nid b.pov 4 3 off 45 -\n").is_err());
    }

    #[test]
    fn switches_match_render_sh() {
        let e = parse("x a.pov 320 240 0.3 40 -\ny a.pov 8 6 off 45 99.9\n").unwrap();
        assert_eq!(
            e[0].povray_switches().join(" "),
            "+W320 +H240 +Lscenes -D -V -GA +WT1 +FN8 +A0.3 +R3"
        );
        assert_eq!(
            e[1].povray_switches().join(" "),
            "+W8 +H6 +Lscenes -D -V -GA +WT1 +FN8 -A"
        );
        assert_eq!(e[0].render_options().antialias.unwrap().threshold, 0.3);
        assert!(e[1].render_options().antialias.is_none());
    }

    #[test]
    fn selects_by_id_or_scene() {
        let e =
            parse("x a.pov 4 3 off 45 -\nx-aa a.pov 4 3 0.3 40 -\ny b.pov 4 3 off 45 -\n").unwrap();
        let ids = |v: Vec<Entry>| v.into_iter().map(|e| e.id).collect::<Vec<_>>();
        assert_eq!(ids(select(&e, &[]).unwrap()).len(), 3);
        assert_eq!(ids(select(&e, &["y".into()]).unwrap()), ["y"]);
        assert_eq!(
            ids(select(&e, &["scenes/a.pov".into()]).unwrap()),
            ["x", "x-aa"]
        );
        assert!(select(&e, &["z".into()]).is_err());
    }
}
