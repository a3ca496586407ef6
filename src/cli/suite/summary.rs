//! The suite's one-glance summary: the counts, the histogram of what stops the scenes povrs
//! does not render, and the README's block made from them.

use std::fmt::Write as _;

use super::classify::Status;
use super::table::{Counts, Row};

/// The line before the README's suite block.
pub const README_BEGIN: &str = "<!-- suite: made by povrs suite -->";
/// The line after it.
pub const README_END: &str = "<!-- end of suite -->";

/// The widest cause the summary text prints; longer ones are cut with `…`.
const CAUSE_WIDTH: usize = 100;

/// One bar of the histogram: a cause and how many scenes stop at it.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Bar {
    /// The cause (`` `#include` directive ``, `parse error: …`, `timeout`).
    pub cause: String,
    /// The scenes.
    pub scenes: Vec<String>,
}

/// The cause under which a row that povrs did not render is counted.
pub fn cause(row: &Row) -> String {
    match row.status {
        Status::Unsupported => row.reason.clone(),
        Status::Timeout => "timeout".into(),
        s => format!("{}: {}", s.as_str(), row.reason),
    }
}

/// What stops the scenes POV-Ray renders and povrs does not: one bar per cause, biggest
/// first (ties in the causes' order).
pub fn histogram(rows: &[Row]) -> Vec<Bar> {
    let mut bars: Vec<Bar> = Vec::new();
    for r in rows
        .iter()
        .filter(|r| r.status.counts() && r.status != Status::Rendered)
    {
        let c = cause(r);
        match bars.iter_mut().find(|b| b.cause == c) {
            Some(b) => b.scenes.push(r.scene.clone()),
            None => bars.push(Bar {
                cause: c,
                scenes: vec![r.scene.clone()],
            }),
        }
    }
    bars.sort_by(|a, b| {
        b.scenes
            .len()
            .cmp(&a.scenes.len())
            .then(a.cause.cmp(&b.cause))
    });
    bars
}

/// A bar of `n` against a largest of `max`, at most `width` blocks (at least one for a
/// non-zero count).
pub fn bar(n: usize, max: usize, width: usize) -> String {
    if n == 0 || max == 0 {
        return String::new();
    }
    let len = (n * width).div_ceil(max).clamp(1, width);
    "█".repeat(len)
}

/// `part` as a percentage of `whole`, one decimal.
fn percent(part: usize, whole: usize) -> String {
    if whole == 0 {
        "–".into()
    } else {
        format!("{:.1} %", 100.0 * part as f64 / whole as f64)
    }
}

/// `n thing` or `n things`.
fn plural(n: usize, thing: &str) -> String {
    if n == 1 {
        format!("1 {thing}")
    } else {
        format!("{n} {thing}s")
    }
}

/// How the counted rows divide: `(stills, frames, animations)`, the frames being the rows
/// named `SCENE@frameN` and the animations the scenes they are frames of.
pub fn kinds(rows: &[Row]) -> (usize, usize, usize) {
    let mut animations = std::collections::BTreeSet::new();
    let mut frames = 0;
    let mut stills = 0;
    for r in rows.iter().filter(|r| r.status.counts()) {
        match super::scenes::split_frame_name(&r.scene) {
            (scene, Some(_)) => {
                frames += 1;
                animations.insert(scene);
            }
            (_, None) => stills += 1,
        }
    }
    (stills, frames, animations.len())
}

/// ` (N stills and M frames of K animations)`, or nothing when no frame counts.
fn kinds_text(rows: &[Row]) -> String {
    match kinds(rows) {
        (_, 0, _) => String::new(),
        (stills, frames, animations) => format!(
            " ({} and {} of {})",
            plural(stills, "still"),
            plural(frames, "frame"),
            plural(animations, "animation")
        ),
    }
}

/// `N animations with no frame to render, ` or nothing when there are none.
fn left_out_animations(animations: &[&Row]) -> String {
    match animations.len() {
        0 => String::new(),
        1 => "1 animation with no frame to render, ".into(),
        n => format!("{n} animations with no frame to render, "),
    }
}

/// The rows of one status.
fn with_status(rows: &[Row], s: Status) -> Vec<&Row> {
    rows.iter().filter(|r| r.status == s).collect()
}

/// The one-glance summary printed at the end of a run (and written to `summary.txt`).
pub fn text(rows: &[Row]) -> String {
    let c = Counts::of(rows);
    let failed = with_status(rows, Status::PovrayFailed);
    let timed_out = with_status(rows, Status::PovrayTimeout);
    let animations = with_status(rows, Status::Animation);
    let mut s = String::new();
    let _ = writeln!(
        s,
        "Of the {} example scenes POV-Ray renders{}, povrs renders {} ({}): {} at ≥ 30 dB, {} \
         at ≥ 40 dB, {} identical.",
        c.scenes,
        kinds_text(rows),
        c.rendered,
        percent(c.rendered, c.scenes),
        c.psnr30,
        c.psnr40,
        c.identical
    );
    let _ = writeln!(
        s,
        "Left out: {}{} POV-Ray fails on, {} it runs out of time on.",
        left_out_animations(&animations),
        plural(failed.len(), "scene"),
        timed_out.len()
    );
    let bars = histogram(rows);
    if !bars.is_empty() {
        let stopped: usize = bars.iter().map(|b| b.scenes.len()).sum();
        let _ = writeln!(
            s,
            "\nWhat stops the other {stopped} (first cause per scene):"
        );
        let max = bars[0].scenes.len();
        let wide = bars
            .iter()
            .map(|b| b.cause.chars().count())
            .max()
            .unwrap_or(0)
            .min(CAUSE_WIDTH);
        for b in &bars {
            let mut cause: String = b.cause.chars().take(CAUSE_WIDTH).collect();
            if b.cause.chars().count() > CAUSE_WIDTH {
                cause.pop();
                cause.push('…');
            }
            let _ = writeln!(
                s,
                "  {cause:<wide$} {:>4} {}",
                b.scenes.len(),
                bar(b.scenes.len(), max, 40)
            );
        }
    }
    for (title, list) in [
        ("POV-Ray fails on", &failed),
        ("POV-Ray runs out of time on", &timed_out),
    ] {
        if !list.is_empty() {
            let _ = writeln!(s, "\n{title}:");
            for r in list.iter() {
                let _ = writeln!(s, "  {}: {}", r.scene, r.reason);
            }
        }
    }
    s
}

/// Markdown text safe in a table cell.
fn cell(s: &str) -> String {
    s.replace('|', "\\|")
}

/// The README's suite block (between [`README_BEGIN`] and [`README_END`]) for the
/// committed results table: `results` is its text, `path` where it is in the repository.
pub fn readme_block(results: &str, path: &str, rows: &[Row]) -> String {
    let c = Counts::of(rows);
    let comment = |k: &str| super::table::comment(results, k).unwrap_or_else(|| "?".into());
    let failed = with_status(rows, Status::PovrayFailed);
    let timed_out = with_status(rows, Status::PovrayTimeout);
    let animations = with_status(rows, Status::Animation);
    let povray_total: f64 = rows.iter().filter_map(|r| r.povray_seconds).sum();
    let mut s = String::new();
    let _ = writeln!(
        s,
        "Latest `povrs suite` ({}; {}; {}), from [`{path}`]({path}):\n",
        comment("date"),
        comment("povray"),
        comment("size"),
    );
    s.push_str("| POV-Ray renders | povrs renders | ≥ 30 dB | ≥ 40 dB | identical |\n");
    s.push_str("|---|---|---|---|---|\n");
    let _ = writeln!(
        s,
        "| {} | {} ({}) | {} | {} | {} |\n",
        c.scenes,
        c.rendered,
        percent(c.rendered, c.scenes),
        c.psnr30,
        c.psnr40,
        c.identical
    );
    if let (stills, frames @ 1.., animations) = kinds(rows) {
        let _ = writeln!(
            s,
            "The {} scenes are {} and {} of {} (the first, middle and last frame of each, \
             named `SCENE@frameN`).\n",
            c.scenes,
            plural(stills, "still"),
            plural(frames, "frame"),
            plural(animations, "animation")
        );
    }
    let list = |v: &[&Row]| {
        v.iter()
            .map(|r| format!("`{}`", r.scene))
            .collect::<Vec<_>>()
            .join(", ")
    };
    let _ = writeln!(
        s,
        "Left out of the count: {}{} POV-Ray fails on{}{}; {} it runs out of time on{}{}. \
         POV-Ray took {:.0} s for the suite, summed over the scenes.",
        match animations.len() {
            0 => String::new(),
            1 => format!(
                "1 animation with no frame to render ({}); ",
                list(&animations)
            ),
            n => format!(
                "{n} animations with no frame to render ({}); ",
                list(&animations)
            ),
        },
        plural(failed.len(), "scene"),
        if failed.is_empty() { "" } else { " (" },
        if failed.is_empty() {
            String::new()
        } else {
            format!("{})", list(&failed))
        },
        timed_out.len(),
        if timed_out.is_empty() { "" } else { " (" },
        if timed_out.is_empty() {
            String::new()
        } else {
            format!("{})", list(&timed_out))
        },
        povray_total,
    );
    let bars = histogram(rows);
    if !bars.is_empty() {
        let shown = bars.len().min(12);
        let _ = writeln!(
            s,
            "\nWhat stops the scenes povrs does not render (first cause per scene; the {shown} \
             largest of {} causes):\n",
            bars.len()
        );
        s.push_str("| cause | scenes | |\n|---|---|---|\n");
        let max = bars[0].scenes.len();
        for b in &bars[..shown] {
            let _ = writeln!(
                s,
                "| {} | {} | {} |",
                cell(&b.cause),
                b.scenes.len(),
                bar(b.scenes.len(), max, 30)
            );
        }
    }
    s
}

/// `readme` with its suite block replaced by `block`.
pub fn replace_block(readme: &str, block: &str) -> Result<String, String> {
    let (Some(b), Some(e)) = (readme.find(README_BEGIN), readme.find(README_END)) else {
        return Err(format!(
            "README.md has no suite block: add the lines `{README_BEGIN}` and `{README_END}`"
        ));
    };
    if e < b {
        return Err("README.md's suite block ends before it begins".into());
    }
    let start = b + README_BEGIN.len();
    Ok(format!("{}\n{block}{}", &readme[..start], &readme[e..]))
}

/// The suite block currently in `readme`, as [`replace_block`] would write it.
pub fn current_block(readme: &str) -> Option<&str> {
    let b = readme.find(README_BEGIN)? + README_BEGIN.len();
    let e = readme.find(README_END)?;
    readme.get(b..e)?.strip_prefix('\n')
}

#[cfg(test)]
mod tests {
    use super::*;

    fn row(scene: &str, status: Status, reason: &str) -> Row {
        Row::new(scene, status, reason)
    }

    fn sample() -> Vec<Row> {
        vec![
            row("a.pov", Status::Unsupported, "`#include` directive"),
            row("b.pov", Status::Unsupported, "`box` keyword"),
            row("c.pov", Status::Unsupported, "`#include` directive"),
            row("d.pov", Status::ParseError, "undeclared identifier `…`"),
            row("e.pov", Status::Unsupported, "`#include` directive"),
            row("f.pov", Status::Timeout, "timeout"),
            row("g.pov", Status::PovrayFailed, "Cannot open file."),
            row("h.pov", Status::Animation, "frames 1 to 4 in h.ini"),
            Row {
                psnr: Some(f64::INFINITY),
                max_diff: Some(0),
                povray_seconds: Some(2.0),
                ..row("i.pov", Status::Rendered, "")
            },
            row("j.pov", Status::Unsupported, "`box` keyword"),
        ]
    }

    #[test]
    fn histogram_is_biggest_first_and_leaves_out_the_uncounted() {
        let h = histogram(&sample());
        let got: Vec<(&str, usize)> = h
            .iter()
            .map(|b| (b.cause.as_str(), b.scenes.len()))
            .collect();
        assert_eq!(
            got,
            vec![
                ("`#include` directive", 3),
                ("`box` keyword", 2),
                ("parse error: undeclared identifier `…`", 1),
                ("timeout", 1),
            ]
        );
        assert_eq!(h[1].scenes, vec!["b.pov", "j.pov"]);
    }

    #[test]
    fn bars_scale_to_the_largest() {
        assert_eq!(bar(10, 10, 4), "████");
        assert_eq!(bar(5, 10, 4), "██");
        assert_eq!(bar(1, 1000, 40), "█", "a non-zero count shows");
        assert_eq!(bar(0, 10, 4), "");
    }

    #[test]
    fn summary_text_counts_and_lists() {
        let t = text(&sample());
        assert!(
            t.starts_with(
                "Of the 8 example scenes POV-Ray renders, povrs renders 1 (12.5 %): 1 at ≥ 30 dB, \
                 1 at ≥ 40 dB, 1 identical."
            ),
            "{t}"
        );
        assert!(t.contains("What stops the other 7"), "{t}");
        assert!(t.contains("  g.pov: Cannot open file."), "{t}");
        let first_bar = t.lines().find(|l| l.contains('█')).unwrap();
        assert!(
            first_bar.contains("`#include` directive") && first_bar.contains(" 3 "),
            "{t}"
        );
    }

    #[test]
    fn frames_count_as_scenes_and_are_told_apart() {
        let mut rows = sample();
        let rendered = |name: &str| Row {
            psnr: Some(f64::INFINITY),
            max_diff: Some(0),
            ..row(name, Status::Rendered, "")
        };
        rows.push(rendered("k.pov@frame1"));
        rows.push(rendered("k.pov@frame10"));
        rows.push(row("l/m.pov@frame3", Status::ParseError, "x"));
        rows.push(row("l/m.pov@frame4", Status::PovrayFailed, "y"));
        assert_eq!(kinds(&rows), (8, 3, 2));
        assert_eq!(kinds(&sample()), (8, 0, 0));
        let t = text(&rows);
        assert!(
            t.starts_with(
                "Of the 11 example scenes POV-Ray renders (8 stills and 3 frames of 2 \
                 animations), povrs renders 3 (27.3 %)"
            ),
            "{t}"
        );
        assert!(
            t.contains(
                "Left out: 1 animation with no frame to render, 2 scenes POV-Ray fails on, 0 it \
                 runs out of time on."
            ),
            "{t}"
        );
        let block = readme_block("", "r.tsv", &rows);
        assert!(
            block.contains("The 11 scenes are 8 stills and 3 frames of 2 animations"),
            "{block}"
        );
        assert!(
            block.contains("Left out of the count: 1 animation with no frame to render (`h.pov`); 2 scenes POV-Ray fails on (`g.pov`, `l/m.pov@frame4`)"),
            "{block}"
        );
        // Without frames or left-out animations, neither is mentioned.
        let stills: Vec<Row> = sample()
            .into_iter()
            .filter(|r| r.status != Status::Animation)
            .collect();
        let t = text(&stills);
        assert!(t.contains("Left out: 1 scene POV-Ray fails on"), "{t}");
        assert!(!readme_block("", "r.tsv", &stills).contains("stills"));
    }

    #[test]
    fn readme_block_is_made_from_the_results_and_replaced_in_place() {
        let results =
            "# date: 2026-12-15\n# povray: POV-Ray 3.7.0.10\n# size: 160x120, no anti-aliasing\n";
        let block = readme_block(results, "reference/suite/results.tsv", &sample());
        assert!(
            block.starts_with(
                "Latest `povrs suite` (2026-12-15; POV-Ray 3.7.0.10; 160x120, no anti-aliasing)"
            ),
            "{block}"
        );
        assert!(block.contains("| 8 | 1 (12.5 %) | 1 | 1 | 1 |"), "{block}");
        assert!(block.contains("| `#include` directive | 3 | "), "{block}");
        assert!(
            block.contains("1 scene POV-Ray fails on (`g.pov`)"),
            "{block}"
        );
        assert!(block.contains("POV-Ray took 2 s"), "{block}");
        let readme = format!("# Title\n\n{README_BEGIN}\nold text\n{README_END}\n\nmore\n");
        let new = replace_block(&readme, &block).unwrap();
        assert!(
            new.starts_with("# Title\n\n") && new.ends_with(&format!("{README_END}\n\nmore\n"))
        );
        assert_eq!(current_block(&new), Some(block.as_str()));
        assert_ne!(
            current_block(&readme),
            Some(block.as_str()),
            "a stale block shows"
        );
        // Idempotent.
        assert_eq!(replace_block(&new, &block).unwrap(), new);
        assert!(replace_block("no markers", &block).is_err());
    }
}
