//! `povrs compare A.png B.png`: the fidelity figures of two images, optionally a heat map,
//! and an exit status that says whether given thresholds hold.

use std::path::{Path, PathBuf};

use clap::Args;
use serde_json::json;

use crate::Error;
use crate::compare::{Metrics, Thresholds, compare, format_psnr, heatmap};

/// Arguments of `povrs compare`.
#[derive(Args, Debug)]
pub struct CompareArgs {
    /// First image (usually POV-Ray's).
    pub a: PathBuf,
    /// Second image (usually povrs's).
    pub b: PathBuf,
    /// Write a heat map of the differences to this PNG.
    #[arg(long, value_name = "OUT.png")]
    pub diff: Option<PathBuf>,
    /// Print the figures as one JSON object instead of text.
    #[arg(long)]
    pub json: bool,
    /// Fail (exit status 1) when the PSNR is below this many dB.
    #[arg(long, value_name = "DB")]
    pub min_psnr: Option<f64>,
    /// Fail (exit status 1) when fewer than this percentage of pixels are within 2 levels.
    #[arg(long, value_name = "PERCENT")]
    pub min_within2: Option<f64>,
}

/// Reads an image file as 8-bit RGB.
pub fn read_rgb(path: &Path) -> Result<image::RgbImage, Error> {
    image::open(path).map(|i| i.to_rgb8()).map_err(|e| match e {
        image::ImageError::IoError(io) => Error::io(path, io),
        other => Error::Options(format!("{}: {other}", path.display())),
    })
}

/// The figures of `m` as a JSON value; PSNR is `null` for identical images.
pub fn metrics_json(m: &Metrics) -> serde_json::Value {
    json!({
        "identical": m.identical(),
        "psnr": if m.psnr.is_finite() { json!(m.psnr) } else { json!(null) },
        "mean_abs": m.mean_abs,
        "within1": m.within1,
        "within2": m.within2,
        "max_diff": m.max_diff,
        "max_at": [m.max_at.0, m.max_at.1],
    })
}

/// Runs `povrs compare`; `Ok(true)` when every given threshold holds.
pub fn run(a: CompareArgs) -> Result<bool, Error> {
    let first = read_rgb(&a.a)?;
    let second = read_rgb(&a.b)?;
    if let Some(out) = &a.diff {
        let bytes = crate::image_out::png_bytes(&heatmap(&first, &second))
            .map_err(|e| Error::Encode(e.to_string()))?;
        crate::image_out::write_atomic(out, &bytes).map_err(|e| Error::io(out, e))?;
    }
    let m = compare(&first, &second)
        .map_err(|e| Error::Options(format!("{} and {}: {e}", a.a.display(), a.b.display())))?;
    let thresholds = Thresholds {
        min_psnr: a.min_psnr,
        min_within2: a.min_within2,
    };
    let failures = thresholds.failures(&m);
    if a.json {
        let mut v = metrics_json(&m);
        v["a"] = json!(a.a.display().to_string());
        v["b"] = json!(a.b.display().to_string());
        v["width"] = json!(first.width());
        v["height"] = json!(first.height());
        v["min_psnr"] = json!(a.min_psnr);
        v["min_within2"] = json!(a.min_within2);
        v["pass"] = json!(failures.is_empty());
        v["failures"] = json!(failures);
        v["diff"] = json!(a.diff.as_ref().map(|p| p.display().to_string()));
        println!("{v}");
    } else {
        let psnr = if m.identical() {
            "inf (identical)".to_string()
        } else {
            format!("{} dB", format_psnr(m.psnr))
        };
        println!("size          {}x{}", first.width(), first.height());
        println!("PSNR          {psnr}");
        println!("mean abs diff {:.4} levels", m.mean_abs);
        println!("within 1      {:.3} %", m.within1);
        println!("within 2      {:.3} %", m.within2);
        println!(
            "max diff      {} at ({}, {})",
            m.max_diff, m.max_at.0, m.max_at.1
        );
        if let Some(out) = &a.diff {
            println!("heat map      {}", out.display());
        }
        if a.min_psnr.is_some() || a.min_within2.is_some() {
            if failures.is_empty() {
                println!("thresholds    pass");
            } else {
                println!("thresholds    FAIL: {}", failures.join("; "));
            }
        }
    }
    Ok(failures.is_empty())
}
