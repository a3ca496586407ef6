//! Comparing two 8-bit RGB images: the numbers the fidelity tests use to decide
//! whether a povrs render matches a POV-Ray reference, and a heat map that
//! shows where they differ.
//!
//! All metrics treat the images as plain 8-bit sample values (0..=255); no
//! gamma decoding is applied.

use image::{Rgb, RgbImage};

/// How much two images of the same size differ.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Metrics {
    /// Peak signal-to-noise ratio in dB over all R, G and B samples, with a
    /// peak value of 255; `f64::INFINITY` when the images are identical.
    pub psnr: f64,
    /// Mean absolute difference over all R, G and B samples, in 8-bit levels
    /// (0..=255).
    pub mean_abs: f64,
    /// Percentage (0..=100) of pixels whose largest channel difference is at
    /// most 1 level.
    pub within1: f64,
    /// Percentage (0..=100) of pixels whose largest channel difference is at
    /// most 2 levels.
    pub within2: f64,
    /// The largest channel difference found anywhere, in levels.
    pub max_diff: u8,
    /// Pixel `(x, y)` where `max_diff` first occurs, scanning rows top to
    /// bottom and each row left to right; `(0, 0)` for identical images.
    pub max_at: (u32, u32),
}

impl Metrics {
    /// True when the two images are equal sample for sample.
    pub fn identical(&self) -> bool {
        self.max_diff == 0
    }
}

/// PSNR as shown in tables: `inf` for identical images, else two decimals.
pub fn format_psnr(psnr: f64) -> String {
    if psnr.is_infinite() {
        "inf".to_string()
    } else {
        format!("{psnr:.2}")
    }
}

/// Lowest accepted figures; a `None` bound always holds.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Thresholds {
    /// Lowest accepted PSNR in dB.
    pub min_psnr: Option<f64>,
    /// Lowest accepted percentage of pixels within 2 levels.
    pub min_within2: Option<f64>,
}

impl Thresholds {
    /// The bounds that `m` misses, described one per string; empty when all hold.
    pub fn failures(&self, m: &Metrics) -> Vec<String> {
        let mut out = Vec::new();
        if let Some(min) = self.min_psnr
            && m.psnr < min
        {
            out.push(format!("PSNR {} dB is below {min} dB", format_psnr(m.psnr)));
        }
        if let Some(min) = self.min_within2
            && m.within2 < min
        {
            out.push(format!("within2 {:.3} % is below {min} %", m.within2));
        }
        out
    }
}

/// Largest absolute difference between corresponding channels of two pixels.
fn largest_channel_diff(p: &Rgb<u8>, q: &Rgb<u8>) -> u8 {
    p.0.iter()
        .zip(q.0.iter())
        .map(|(&u, &v)| u.abs_diff(v))
        .max()
        .unwrap_or(0)
}

/// Computes the [`Metrics`] of `b` against `a`.
///
/// With `N = width · height` pixels, `n = 3N` samples and `d_i` the
/// difference of sample `i`:
///
/// * `MSE = (1/n) · Σ d_i²` and `PSNR = 10 · log10(255² / MSE)` dB
///   (infinite when `MSE = 0`);
/// * `mean_abs = (1/n) · Σ |d_i|`;
/// * `within_k = 100 · #{pixels with max over R,G,B of |d| ≤ k} / N`.
///
/// Two empty images count as identical. Returns an error when the sizes differ.
pub fn compare(a: &RgbImage, b: &RgbImage) -> Result<Metrics, String> {
    if a.dimensions() != b.dimensions() {
        return Err(format!(
            "image sizes differ: {}x{} vs {}x{}",
            a.width(),
            a.height(),
            b.width(),
            b.height()
        ));
    }

    let mut sum_sq: u64 = 0;
    let mut sum_abs: u64 = 0;
    let mut pixels: u64 = 0;
    let mut within1: u64 = 0;
    let mut within2: u64 = 0;
    let mut max_diff: u8 = 0;
    let mut max_at = (0, 0);

    for ((x, y, p), q) in a.enumerate_pixels().zip(b.pixels()) {
        let mut largest = 0u8;
        for (&u, &v) in p.0.iter().zip(q.0.iter()) {
            let d = u.abs_diff(v);
            sum_abs += u64::from(d);
            sum_sq += u64::from(d) * u64::from(d);
            largest = largest.max(d);
        }
        pixels += 1;
        if largest <= 1 {
            within1 += 1;
        }
        if largest <= 2 {
            within2 += 1;
        }
        if largest > max_diff {
            max_diff = largest;
            max_at = (x, y);
        }
    }

    if pixels == 0 {
        return Ok(Metrics {
            psnr: f64::INFINITY,
            mean_abs: 0.0,
            within1: 100.0,
            within2: 100.0,
            max_diff: 0,
            max_at: (0, 0),
        });
    }

    let samples = (pixels * 3) as f64;
    let mse = sum_sq as f64 / samples;
    // PSNR = 10 · log10(MAX² / MSE) with MAX = 255.
    let psnr = if sum_sq == 0 {
        f64::INFINITY
    } else {
        10.0 * (255.0f64 * 255.0 / mse).log10()
    };

    Ok(Metrics {
        psnr,
        mean_abs: sum_abs as f64 / samples,
        within1: 100.0 * within1 as f64 / pixels as f64,
        within2: 100.0 * within2 as f64 / pixels as f64,
        max_diff,
        max_at,
    })
}

/// Colour used by [`heatmap`] for a largest channel difference of `d` levels.
///
/// `d = 0` is black. Any other value is placed on a logarithmic scale
/// `t = ln(1 + d) / ln(256)` (so `t` runs from 0.125 at one level to 1 at 255
/// levels) and mapped to a ramp from dim purple through red to orange:
/// `R = 80 + 175·t`, `G = 200 · max(0, 2t − 1)`, `B = 120 · (1 − t)`.
/// One or two levels therefore still show as a clearly non-black purple.
fn heat_colour(d: u8) -> Rgb<u8> {
    if d == 0 {
        return Rgb([0, 0, 0]);
    }
    let t = (1.0 + f64::from(d)).ln() / 256.0f64.ln();
    let r = 80.0 + 175.0 * t;
    let g = 200.0 * (2.0 * t - 1.0).max(0.0);
    let b = 120.0 * (1.0 - t);
    let q = |v: f64| v.round().clamp(0.0, 255.0) as u8;
    Rgb([q(r), q(g), q(b)])
}

/// Draws where two images differ.
///
/// Each output pixel encodes the largest channel difference of that pixel:
/// black where the images are equal, dim purple for 1–2 levels, and brighter,
/// redder (then orange) colours for larger differences (see the ramp in
/// `heat_colour`). If the sizes differ, the map covers the common area and the
/// parts outside it are drawn at full strength.
pub fn heatmap(a: &RgbImage, b: &RgbImage) -> RgbImage {
    let width = a.width().max(b.width());
    let height = a.height().max(b.height());
    RgbImage::from_fn(width, height, |x, y| {
        let inside_a = x < a.width() && y < a.height();
        let inside_b = x < b.width() && y < b.height();
        if inside_a && inside_b {
            heat_colour(largest_channel_diff(a.get_pixel(x, y), b.get_pixel(x, y)))
        } else {
            heat_colour(255)
        }
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn flat(width: u32, height: u32, value: [u8; 3]) -> RgbImage {
        RgbImage::from_pixel(width, height, Rgb(value))
    }

    #[test]
    fn identical_images_have_infinite_psnr() {
        let a = flat(5, 3, [10, 200, 30]);
        let m = compare(&a, &a.clone()).unwrap();
        assert!(m.psnr.is_infinite() && m.psnr > 0.0);
        assert_eq!(m.mean_abs, 0.0);
        assert_eq!(m.within1, 100.0);
        assert_eq!(m.within2, 100.0);
        assert_eq!(m.max_diff, 0);
        assert_eq!(m.max_at, (0, 0));
    }

    #[test]
    fn single_pixel_difference() {
        // 4x4 image = 16 pixels = 48 samples; pixel (2, 1) differs by
        // (+10, +1, 0). Sum of squares 100 + 1 = 101, so MSE = 101/48 and
        // PSNR = 10·log10(255² · 48 / 101) = 44.90000224... dB.
        // Sum of absolute differences 11, so mean_abs = 11/48.
        // 15 of 16 pixels are within 1 (and 2) levels: 93.75 %.
        let a = flat(4, 4, [100, 100, 100]);
        let mut b = a.clone();
        b.put_pixel(2, 1, Rgb([110, 101, 100]));
        let m = compare(&a, &b).unwrap();
        assert!((m.psnr - 44.900_002_244_6).abs() < 1e-9, "psnr {}", m.psnr);
        assert!((m.mean_abs - 11.0 / 48.0).abs() < 1e-12);
        assert_eq!(m.within1, 93.75);
        assert_eq!(m.within2, 93.75);
        assert_eq!(m.max_diff, 10);
        assert_eq!(m.max_at, (2, 1));
        // The metrics are symmetric.
        assert_eq!(compare(&b, &a).unwrap(), m);
    }

    #[test]
    fn two_level_difference_counts_as_within2_only() {
        // One pixel of 16 is lower by 2 in blue: within1 = 15/16, within2 = all.
        // MSE = 4/48, PSNR = 10·log10(255² · 12) = 58.9226160... dB.
        let a = flat(4, 4, [50, 60, 70]);
        let mut b = a.clone();
        b.put_pixel(0, 3, Rgb([50, 60, 68]));
        let m = compare(&a, &b).unwrap();
        assert!((m.psnr - 58.922_616_069_2).abs() < 1e-9, "psnr {}", m.psnr);
        assert_eq!(m.within1, 93.75);
        assert_eq!(m.within2, 100.0);
        assert_eq!(m.max_diff, 2);
        assert_eq!(m.max_at, (0, 3));
    }

    #[test]
    fn thresholds_name_what_fails() {
        let a = flat(4, 4, [100, 100, 100]);
        let mut b = a.clone();
        b.put_pixel(2, 1, Rgb([110, 101, 100]));
        let m = compare(&a, &b).unwrap();
        assert!(Thresholds::default().failures(&m).is_empty());
        let t = Thresholds {
            min_psnr: Some(40.0),
            min_within2: Some(99.0),
        };
        let f = t.failures(&m);
        assert_eq!(f.len(), 1, "{f:?}");
        assert!(f[0].contains("within2"), "{f:?}");
        let t = Thresholds {
            min_psnr: Some(50.0),
            min_within2: None,
        };
        assert!(t.failures(&m)[0].contains("44.90"));
        assert_eq!(format_psnr(f64::INFINITY), "inf");
        assert!(compare(&a, &a).unwrap().identical());
    }

    #[test]
    fn size_mismatch_is_an_error() {
        let err = compare(&flat(4, 4, [0; 3]), &flat(4, 5, [0; 3])).unwrap_err();
        assert!(err.contains("4x4") && err.contains("4x5"), "{err}");
    }

    #[test]
    fn empty_images_are_identical() {
        let m = compare(&flat(0, 0, [0; 3]), &flat(0, 0, [0; 3])).unwrap();
        assert!(m.psnr.is_infinite());
        assert_eq!(m.within2, 100.0);
    }

    #[test]
    fn heatmap_is_black_where_equal_and_visible_for_small_differences() {
        let a = flat(3, 1, [100, 100, 100]);
        let mut b = a.clone();
        b.put_pixel(1, 0, Rgb([101, 100, 100]));
        b.put_pixel(2, 0, Rgb([100, 100, 0]));
        let h = heatmap(&a, &b);
        assert_eq!(h.dimensions(), (3, 1));
        assert_eq!(h.get_pixel(0, 0).0, [0, 0, 0]);
        let one = h.get_pixel(1, 0).0;
        let big = h.get_pixel(2, 0).0;
        assert!(
            one.iter().map(|&c| u32::from(c)).sum::<u32>() >= 150,
            "{one:?}"
        );
        assert!(big[0] > one[0], "{big:?} vs {one:?}");
    }

    #[test]
    fn heat_ramp_gets_redder_and_brighter() {
        let mut previous = heat_colour(0);
        for d in 1..=255u8 {
            let c = heat_colour(d);
            assert!(c.0[0] >= previous.0[0]);
            assert!(c.0[1] >= previous.0[1]);
            previous = c;
        }
        assert_eq!(heat_colour(255).0, [255, 200, 0]);
    }
}
