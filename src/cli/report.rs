//! The static HTML report of `povrs check --report DIR`: `DIR/index.html` with the images
//! beside it in `DIR/img/`, linked relatively, so the page works from the file system with
//! no server and no network.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::time::Duration;

use super::check::{CheckRun, EntryResult};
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

/// Today's date (UTC) as `YYYY-MM-DD HH:MM UTC`.
fn now_utc() -> String {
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

/// Writes `dir/index.html` and `dir/img/*.png` for `run`; returns the page's path.
pub fn write(dir: &Path, run: &CheckRun) -> Result<PathBuf, Error> {
    let img_dir = dir.join("img");
    std::fs::create_dir_all(&img_dir).map_err(|e| Error::io(&img_dir, e))?;
    let save = |name: &str, image: &image::RgbImage| -> Result<(), Error> {
        let path = img_dir.join(name);
        let bytes = crate::image_out::png_bytes(image).map_err(|e| Error::Encode(e.to_string()))?;
        crate::image_out::write_atomic(&path, &bytes).map_err(|e| Error::io(&path, e))
    };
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
