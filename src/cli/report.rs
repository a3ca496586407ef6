//! The static HTML report of `povrs check --report DIR`: `DIR/index.html` with the images
//! beside it in `DIR/img/`, linked relatively, so the page works from the file system with
//! no server and no network.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::time::Duration;

use super::check::{CheckRun, EntryResult};
use super::suite::classify::Status;
use super::suite::summary;
use super::suite::table::{Counts, Row};
use super::suite::{HEIGHT, SceneRun, WIDTH};
use crate::Error;
use crate::compare::{format_psnr, heatmap};

/// Escapes text for HTML.
pub fn escape(s: &str) -> String {
    let mut out = String::with_capacity(s.len());
    for c in s.chars() {
        match c {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            '\'' => out.push_str("&#39;"),
            c => out.push(c),
        }
    }
    out
}

/// A name safe in a file name and an HTML id: letters, digits, `.`, `-`, `_`; others `_`.
fn slug(id: &str) -> String {
    id.chars()
        .map(|c| {
            if c.is_ascii_alphanumeric() || matches!(c, '.' | '-' | '_') {
                c
            } else {
                '_'
            }
        })
        .collect()
}

/// Orders results worst first: failures, then lowest PSNR, lowest within2, largest
/// difference; ties keep the manifest's order.
pub fn worst_first(results: &[EntryResult]) -> Vec<&EntryResult> {
    let mut v: Vec<&EntryResult> = results.iter().collect();
    v.sort_by(|a, b| {
        let key = |r: &EntryResult| {
            r.metrics
                .map_or((f64::NEG_INFINITY, f64::NEG_INFINITY, 256), |m| {
                    (m.psnr, m.within2, 255 - u32::from(m.max_diff))
                })
        };
        let (ka, kb) = (key(a), key(b));
        a.passed
            .cmp(&b.passed)
            .then(ka.0.total_cmp(&kb.0))
            .then(ka.1.total_cmp(&kb.1))
            .then(ka.2.cmp(&kb.2))
    });
    v
}

fn secs(d: Option<Duration>) -> String {
    d.map_or_else(|| "–".into(), |d| format!("{:.3} s", d.as_secs_f64()))
}

fn ratio(r: Option<f64>) -> String {
    r.map_or_else(|| "–".into(), |x| format!("{x:.2}"))
}

/// The current date and time (UTC) as `YYYY-MM-DD HH:MM UTC`.
pub fn now_utc() -> String {
    let t = std::time::SystemTime::now()
        .duration_since(std::time::UNIX_EPOCH)
        .map_or(0, |d| d.as_secs() as i64);
    let (days, rem) = (t.div_euclid(86_400), t.rem_euclid(86_400));
    // Civil date from days since 1970-01-01 (Howard Hinnant's algorithm).
    let z = days + 719_468;
    let era = z.div_euclid(146_097);
    let doe = z - era * 146_097;
    let yoe = (doe - doe / 1460 + doe / 36_524 - doe / 146_096) / 365;
    let doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
    let mp = (5 * doy + 2) / 153;
    let d = doy - (153 * mp + 2) / 5 + 1;
    let m = if mp < 10 { mp + 3 } else { mp - 9 };
    let y = yoe + era * 400 + i64::from(m <= 2);
    format!(
        "{y:04}-{m:02}-{d:02} {:02}:{:02} UTC",
        rem / 3600,
        rem % 3600 / 60
    )
}

const STYLE: &str = "\
body{font-family:system-ui,sans-serif;margin:1.5em;color:#222;background:#fafafa}\
table{border-collapse:collapse;font-variant-numeric:tabular-nums}\
th,td{border:1px solid #ccc;padding:.25em .6em;text-align:right}td{white-space:nowrap}\
th{background:#eee}td.l,th.l{text-align:left}\
tr.fail td{background:#fdd}.pass{color:#060}.fail-text{color:#b00;font-weight:bold}\
section{margin:2em 0;padding-top:1em;border-top:1px solid #ccc}\
figure{display:inline-block;margin:0 1em 1em 0;vertical-align:top}\
figure img{display:block;border:1px solid #888;image-rendering:pixelated}\
figcaption{font-size:.9em;color:#555}#image-status{color:#555}\
#image-status.broken{color:#b00;font-weight:bold}";

/// Counts the images once the page has loaded and writes the result into the page (and
/// into `data-images-*` attributes of `<body>`), so a missing image shows.
const SCRIPT: &str = "\
window.addEventListener('load',function(){\
var imgs=document.images,ok=0;\
for(var i=0;i<imgs.length;i++){if(imgs[i].complete&&imgs[i].naturalWidth>0)ok++;}\
document.body.setAttribute('data-images-total',imgs.length);\
document.body.setAttribute('data-images-loaded',ok);\
var s=document.getElementById('image-status');\
if(s){s.textContent=ok+' of '+imgs.length+' images loaded';\
if(ok<imgs.length)s.className='broken';}});";

/// Writes `image` as the PNG `dir/name`.
fn save_png(dir: &Path, name: &str, image: &image::RgbImage) -> Result<(), Error> {
    let path = dir.join(name);
    let bytes = crate::image_out::png_bytes(image).map_err(|e| Error::Encode(e.to_string()))?;
    crate::image_out::write_atomic(&path, &bytes).map_err(|e| Error::io(&path, e))
}

/// Writes `dir/index.html` and `dir/img/*.png` for `run`; returns the page's path.
pub fn write(dir: &Path, run: &CheckRun) -> Result<PathBuf, Error> {
    let img_dir = dir.join("img");
    std::fs::create_dir_all(&img_dir).map_err(|e| Error::io(&img_dir, e))?;
    let save = |name: &str, image: &image::RgbImage| save_png(&img_dir, name, image);
    for r in &run.results {
        let s = slug(&r.entry.id);
        if let Some(a) = &r.povray_image {
            save(&format!("{s}.pov-ray.png"), a)?;
        }
        if let Some(b) = &r.povrs_image {
            save(&format!("{s}.povrs.png"), b)?;
        }
        if let (Some(a), Some(b)) = (&r.povray_image, &r.povrs_image) {
            save(&format!("{s}.diff.png"), &heatmap(a, b))?;
        }
    }
    let index = dir.join("index.html");
    let html = page(run);
    crate::image_out::write_atomic(&index, html.as_bytes()).map_err(|e| Error::io(&index, e))?;
    Ok(index)
}

/// The HTML of the report.
pub fn page(run: &CheckRun) -> String {
    let results = worst_first(&run.results);
    let passed = run.results.iter().filter(|r| r.passed).count();
    let total_time = |f: fn(&EntryResult) -> Option<Duration>| -> Option<Duration> {
        run.results.iter().map(f).sum::<Option<Duration>>()
    };
    let povrs_total = total_time(|r| r.povrs_time);
    let povray_total = total_time(|r| r.povray_time);
    let povray_cpu_total = total_time(|r| r.povray_cpu);
    let over = |a: Option<Duration>, b: Option<Duration>| match (a, b) {
        (Some(a), Some(b)) if b > Duration::ZERO => Some(a.as_secs_f64() / b.as_secs_f64()),
        _ => None,
    };
    let source = match &run.povray {
        Some((path, version)) => format!(
            "rendered now by <code>{}</code> ({}), single-threaded with the options of \
             <code>reference/render.sh</code>",
            escape(&path.display().to_string()),
            escape(version)
        ),
        None => "the stored references in <code>reference/</code> (made by POV-Ray 3.7.0.10 \
                 with <code>reference/render.sh</code>)"
            .to_string(),
    };
    let mut h = String::new();
    let _ = write!(
        h,
        "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n\
         <title>povrs check: {passed} of {} pass</title>\n<style>{STYLE}</style>\n\
         <script>{SCRIPT}</script>\n</head>\n<body>\n\
         <h1>povrs against POV-Ray</h1>\n\
         <p>{passed} of {} manifest entries meet their thresholds. POV-Ray's images: {source}. \
         povrs: {} thread{}. Generated {}.</p>\n\
         <p id=\"image-status\">images not counted yet</p>\n",
        run.results.len(),
        run.results.len(),
        run.threads,
        if run.threads == 1 { "" } else { "s" },
        now_utc(),
    );
    let _ = writeln!(
        h,
        "<p>Total time: povrs {}; POV-Ray {} wall-clock (ratio {}), {} processor time \
         (ratio {}). povrs's time is read, parse, BVH build and trace in one process; \
         POV-Ray's wall-clock time is its whole process (start-up, parse, render, PNG), its \
         processor time the user and system time of that process. A ratio is povrs's time \
         over POV-Ray's: below 1, povrs is faster.</p>",
        secs(povrs_total),
        secs(povray_total),
        ratio(over(povrs_total, povray_total)),
        secs(povray_cpu_total),
        ratio(over(povrs_total, povray_cpu_total)),
    );
    h.push_str(
        "<table id=\"summary\">\n<caption>Worst first. PSNR over 8-bit R, G, B samples; \
         within k: share of pixels whose largest channel difference is at most k levels.\
         </caption>\n<thead><tr><th class=\"l\">id</th><th class=\"l\">scene</th>\
         <th>size</th><th>AA</th><th>PSNR dB</th><th>mean abs</th><th>within 1</th>\
         <th>within 2</th><th>max diff @ (x,y)</th><th>povrs</th><th>POV-Ray</th>\
         <th>ratio</th><th>POV-Ray CPU</th><th>CPU ratio</th><th>result</th></tr></thead>\n<tbody>\n",
    );
    for r in &results {
        let e = &r.entry;
        let s = slug(&e.id);
        let figures = match &r.metrics {
            Some(m) => format!(
                "<td>{}</td><td>{:.4}</td><td>{:.3} %</td><td>{:.3} %</td><td>{} @ ({}, {})</td>",
                format_psnr(m.psnr),
                m.mean_abs,
                m.within1,
                m.within2,
                m.max_diff,
                m.max_at.0,
                m.max_at.1
            ),
            None => "<td>–</td><td>–</td><td>–</td><td>–</td><td>–</td>".to_string(),
        };
        let _ = writeln!(
            h,
            "<tr class=\"{}\"><td class=\"l\"><a href=\"#{s}\">{}</a></td>\
             <td class=\"l\">{}</td><td>{}×{}</td><td>{}</td>{figures}<td>{}</td><td>{}</td>\
             <td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>",
            if r.passed { "ok" } else { "fail" },
            escape(&e.id),
            escape(&e.scene),
            e.width,
            e.height,
            escape(&e.aa_text),
            secs(r.povrs_time),
            secs(r.povray_time),
            ratio(r.time_ratio()),
            secs(r.povray_cpu),
            ratio(r.cpu_ratio()),
            if r.passed {
                "<span class=\"pass\">pass</span>"
            } else {
                "<span class=\"fail-text\">FAIL</span>"
            },
        );
    }
    h.push_str("</tbody>\n</table>\n");
    h.push_str(
        "<p>Heat maps: black where the images are equal, dim purple for 1–2 levels, \
         brighter and redder (then orange) for larger differences, on a logarithmic scale.</p>\n",
    );
    for r in &results {
        let e = &r.entry;
        let s = slug(&e.id);
        let _ = write!(
            h,
            "<section id=\"{s}\">\n<h2>{} — {}</h2>\n<p>{}×{}, anti-aliasing {}; thresholds: \
             PSNR ≥ {} dB{}. ",
            escape(&e.id),
            if r.passed { "pass" } else { "FAIL" },
            e.width,
            e.height,
            escape(&e.aa_text),
            e.min_psnr,
            e.min_within2
                .map_or_else(String::new, |w| format!(", within 2 ≥ {w} %")),
        );
        if let Some(m) = &r.metrics {
            let _ = write!(
                h,
                "PSNR {} dB, mean abs {:.4}, within 1 {:.3} %, within 2 {:.3} %, max diff {} \
                 at ({}, {}). ",
                format_psnr(m.psnr),
                m.mean_abs,
                m.within1,
                m.within2,
                m.max_diff,
                m.max_at.0,
                m.max_at.1
            );
        }
        let _ = write!(
            h,
            "povrs {}, POV-Ray {} (ratio {}), POV-Ray processor time {} (ratio {}).",
            secs(r.povrs_time),
            secs(r.povray_time),
            ratio(r.time_ratio()),
            secs(r.povray_cpu),
            ratio(r.cpu_ratio())
        );
        match r.matches_reference {
            Some(true) => h.push_str(" POV-Ray's fresh image equals <code>reference/</code>."),
            Some(false) => h.push_str(
                " <span class=\"fail-text\">POV-Ray's fresh image differs from \
                 <code>reference/</code>.</span>",
            ),
            None => {}
        }
        h.push_str("</p>\n");
        for n in &r.notes {
            let _ = writeln!(h, "<p class=\"fail-text\">{}</p>", escape(n));
        }
        let figure = |h: &mut String, file: String, caption: &str, w: u32, hgt: u32| {
            let _ = writeln!(
                h,
                "<figure><img src=\"img/{file}\" width=\"{w}\" height=\"{hgt}\" alt=\"{} {caption}\">\
                 <figcaption>{caption}</figcaption></figure>",
                escape(&e.id)
            );
        };
        if r.povray_image.is_some() {
            figure(
                &mut h,
                format!("{s}.pov-ray.png"),
                "POV-Ray",
                e.width,
                e.height,
            );
        }
        if r.povrs_image.is_some() {
            figure(&mut h, format!("{s}.povrs.png"), "povrs", e.width, e.height);
        }
        if r.povray_image.is_some() && r.povrs_image.is_some() {
            figure(
                &mut h,
                format!("{s}.diff.png"),
                "heat map",
                e.width,
                e.height,
            );
        }
        h.push_str("</section>\n");
    }
    h.push_str("</body>\n</html>\n");
    h
}

/// Extra style of the suite's page: the histogram's bars.
const SUITE_STYLE: &str = "\
.bar{display:inline-block;height:.9em;background:#b44;vertical-align:middle}\
td.scenes{white-space:normal;text-align:left;font-size:.85em;max-width:40em}\
td.l{white-space:normal;max-width:40em}";

/// Orders the counted rows of the suite worst first: timeouts, render errors, parse errors,
/// unsupported features (each by cause, then name), then the rendered scenes by PSNR,
/// within 2 and largest difference.
pub fn suite_worst_first(rows: &[Row]) -> Vec<&Row> {
    let mut v: Vec<&Row> = rows.iter().filter(|r| r.status.counts()).collect();
    v.sort_by(|a, b| {
        let m = |r: &Row| {
            (
                r.psnr.unwrap_or(f64::NEG_INFINITY),
                r.within2.unwrap_or(f64::NEG_INFINITY),
                255 - u32::from(r.max_diff.unwrap_or(255)),
            )
        };
        let (ma, mb) = (m(a), m(b));
        a.status
            .cmp(&b.status)
            .then_with(|| summary::cause(a).cmp(&summary::cause(b)))
            .then(ma.0.total_cmp(&mb.0))
            .then(ma.1.total_cmp(&mb.1))
            .then(ma.2.cmp(&mb.2))
            .then_with(|| a.scene.cmp(&b.scene))
    });
    v
}

fn opt_secs(s: Option<f64>) -> String {
    s.map_or_else(|| "–".into(), |s| format!("{s:.2} s"))
}

/// Writes the suite's report, `dir/index.html` with the images in `dir/img/`: the counts,
/// the histogram of what stops povrs, the table of scenes worst first, the scenes left
/// out, and a section per scene with POV-Ray's image, povrs's and the heat map.
/// `source` says (in HTML) where POV-Ray's images come from. Returns the page's path.
pub fn write_suite(
    dir: &Path,
    source: &str,
    runs: &[SceneRun],
    rows: &[Row],
) -> Result<PathBuf, Error> {
    let img_dir = dir.join("img");
    let _ = std::fs::remove_dir_all(&img_dir);
    std::fs::create_dir_all(&img_dir).map_err(|e| Error::io(&img_dir, e))?;
    let mut images: std::collections::HashMap<&str, (bool, bool, bool)> = Default::default();
    for r in runs {
        let s = slug(&r.scene.name);
        let mut has = (false, false, false);
        if let Some(png) = &r.povray.png {
            let to = img_dir.join(format!("{s}.pov-ray.png"));
            std::fs::copy(png, &to).map_err(|e| Error::io(&to, e))?;
            has.0 = true;
            if let Some(b) = r.povrs.as_ref().and_then(|p| p.image.as_ref()) {
                save_png(&img_dir, &format!("{s}.povrs.png"), b)?;
                has.1 = true;
                if let Ok(a) = super::compare::read_rgb(png) {
                    save_png(&img_dir, &format!("{s}.diff.png"), &heatmap(&a, b))?;
                    has.2 = true;
                }
            }
        }
        images.insert(r.scene.name.as_str(), has);
    }
    let index = dir.join("index.html");
    let html = suite_page(source, rows, &images);
    crate::image_out::write_atomic(&index, html.as_bytes()).map_err(|e| Error::io(&index, e))?;
    Ok(index)
}

/// The HTML of the suite's report; `images` tells, per scene, whether POV-Ray's image,
/// povrs's and the heat map were written.
fn suite_page(
    source: &str,
    rows: &[Row],
    images: &std::collections::HashMap<&str, (bool, bool, bool)>,
) -> String {
    let c = Counts::of(rows);
    let mut h = String::new();
    let summary_text = summary::text(rows);
    let mut lines = summary_text.lines();
    let _ = write!(
        h,
        "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n\
         <title>povrs suite: {} of {} rendered</title>\n<style>{STYLE}{SUITE_STYLE}</style>\n\
         <script>{SCRIPT}</script>\n</head>\n<body>\n\
         <h1>povrs against POV-Ray: the example suite</h1>\n\
         <p>{}</p>\n<p>{}</p>\n<p>{WIDTH}×{HEIGHT} without anti-aliasing. POV-Ray's images: \
         {source}. povrs: one thread, its own process per scene. Generated {}.</p>\n\
         <p id=\"image-status\">images not counted yet</p>\n",
        c.rendered,
        c.scenes,
        escape(lines.next().unwrap_or("")),
        escape(lines.next().unwrap_or("")),
        now_utc(),
    );
    let bars = summary::histogram(rows);
    if !bars.is_empty() {
        h.push_str(
            "<h2>What stops povrs</h2>\n<table id=\"causes\">\n<thead><tr><th class=\"l\">cause \
             (first per scene)</th><th>scenes</th><th class=\"l\"></th><th class=\"l\">which</th>\
             </tr></thead>\n<tbody>\n",
        );
        let max = bars[0].scenes.len();
        for b in &bars {
            let links: Vec<String> = b
                .scenes
                .iter()
                .map(|s| format!("<a href=\"#{}\">{}</a>", slug(s), escape(s)))
                .collect();
            let _ = writeln!(
                h,
                "<tr><td class=\"l\">{}</td><td>{}</td><td class=\"l\"><span class=\"bar\" \
                 style=\"width:{:.1}em\"></span></td><td class=\"scenes\"><details>\
                 <summary>{}</summary>{}</details></td></tr>",
                escape(&b.cause),
                b.scenes.len(),
                20.0 * b.scenes.len() as f64 / max as f64,
                if b.scenes.len() == 1 {
                    "the scene"
                } else {
                    "the scenes"
                },
                links.join(", ")
            );
        }
        h.push_str("</tbody>\n</table>\n");
    }
    h.push_str(
        "<h2>Scenes, worst first</h2>\n<table id=\"summary\">\n<caption>PSNR over 8-bit R, G, B \
         samples; within 2: share of pixels whose largest channel difference is at most 2 \
         levels. Times are wall-clock, each renderer in its own process.</caption>\n<thead><tr>\
         <th class=\"l\">scene</th><th class=\"l\">status</th><th class=\"l\">reason</th>\
         <th>PSNR dB</th><th>within 2</th><th>max diff</th><th>POV-Ray</th><th>povrs</th>\
         </tr></thead>\n<tbody>\n",
    );
    let worst = suite_worst_first(rows);
    for r in &worst {
        let s = slug(&r.scene);
        let _ = writeln!(
            h,
            "<tr class=\"{}\"><td class=\"l\"><a href=\"#{s}\">{}</a></td><td class=\"l\">{}</td>\
             <td class=\"l\">{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>",
            if r.status == Status::Rendered {
                "ok"
            } else {
                "fail"
            },
            escape(&r.scene),
            r.status.as_str(),
            escape(&r.reason),
            r.psnr.map_or_else(|| "–".into(), format_psnr),
            r.within2
                .map_or_else(|| "–".into(), |w| format!("{w:.3} %")),
            r.max_diff.map_or_else(|| "–".into(), |m| m.to_string()),
            opt_secs(r.povray_seconds),
            opt_secs(r.povrs_seconds),
        );
    }
    h.push_str("</tbody>\n</table>\n");
    let left_out: Vec<&Row> = rows.iter().filter(|r| !r.status.counts()).collect();
    if !left_out.is_empty() {
        h.push_str(
            "<h2>Left out</h2>\n<table id=\"left-out\">\n<thead><tr><th class=\"l\">scene</th>\
             <th class=\"l\">why</th><th class=\"l\">detail</th></tr></thead>\n<tbody>\n",
        );
        for r in left_out {
            let _ = writeln!(
                h,
                "<tr><td class=\"l\">{}</td><td class=\"l\">{}</td><td class=\"l\">{}</td></tr>",
                escape(&r.scene),
                r.status.as_str(),
                escape(if r.message.is_empty() {
                    &r.reason
                } else {
                    &r.message
                }),
            );
        }
        h.push_str("</tbody>\n</table>\n");
    }
    h.push_str(
        "<p>Heat maps: black where the images are equal, dim purple for 1–2 levels, \
         brighter and redder (then orange) for larger differences, on a logarithmic scale.</p>\n",
    );
    for r in &worst {
        let s = slug(&r.scene);
        let _ = write!(
            h,
            "<section id=\"{s}\">\n<h2>{} — {}</h2>\n<p>",
            escape(&r.scene),
            r.status.as_str()
        );
        if let (Some(p), Some(w), Some(m)) = (r.psnr, r.within2, r.max_diff) {
            let _ = write!(
                h,
                "PSNR {} dB, within 2 {w:.3} %, max diff {m}. ",
                format_psnr(p)
            );
        }
        let _ = writeln!(
            h,
            "POV-Ray {}, povrs {}.</p>",
            opt_secs(r.povray_seconds),
            opt_secs(r.povrs_seconds)
        );
        if !r.message.is_empty() {
            let _ = writeln!(h, "<p class=\"fail-text\">{}</p>", escape(&r.message));
        }
        let has = images.get(r.scene.as_str()).copied().unwrap_or_default();
        for (present, file, caption) in [
            (has.0, "pov-ray", "POV-Ray"),
            (has.1, "povrs", "povrs"),
            (has.2, "diff", "heat map"),
        ] {
            if present {
                let _ = writeln!(
                    h,
                    "<figure><img src=\"img/{s}.{file}.png\" width=\"{WIDTH}\" height=\"{HEIGHT}\" \
                     alt=\"{} {caption}\"><figcaption>{caption}</figcaption></figure>",
                    escape(&r.scene)
                );
            }
        }
        h.push_str("</section>\n");
    }
    h.push_str("</body>\n</html>\n");
    h
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn escapes_and_slugs() {
        assert_eq!(escape("<a&\"b'>"), "&lt;a&amp;&quot;b&#39;&gt;");
        assert_eq!(slug("phong-5 x/y"), "phong-5_x_y");
    }

    #[test]
    fn date_is_formatted() {
        let d = now_utc();
        assert_eq!(d.len(), "2026-12-13 15:40 UTC".len(), "{d}");
        assert!(d.starts_with("20"), "{d}");
    }
}
