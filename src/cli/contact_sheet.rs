//! `povrs contact-sheet`: the lecture series side by side — POV-Ray's reference, povrs's
//! render and the heat map of their differences — in one PNG for the README.

use std::path::PathBuf;

use clap::Args;
use image::{Rgb, RgbImage, imageops};

use super::compare::read_rgb;
use crate::compare::{compare, format_psnr, heatmap};
use crate::{Error, RenderOptions};

/// Arguments of `povrs contact-sheet`.
#[derive(Args, Debug)]
pub struct ContactSheetArgs {
    /// Output PNG.
    #[arg(long, default_value = "docs/lecture-contact-sheet.png")]
    pub out: PathBuf,
    /// Project folder holding `reference/` (POV-Ray's `<name>-aa.png` images).
    #[arg(long, value_name = "DIR", default_value = ".")]
    pub root: PathBuf,
    /// Worker threads (default: all cores).
    #[arg(long)]
    pub threads: Option<usize>,
}

/// Pixels between tiles and around the sheet.
pub const GAP: u32 = 6;

/// Colour of the sheet around the tiles: dark grey, so white backgrounds still show their
/// edges.
pub const GUTTER: Rgb<u8> = Rgb([64, 64, 64]);

/// Colour of the labels.
pub const INK: Rgb<u8> = Rgb([255, 255, 255]);

/// Each pixel of the 8×8 label font becomes `SCALE × SCALE` pixels.
pub const SCALE: u32 = 2;

/// Height of the label band above the tiles.
const BAND: u32 = 8 * SCALE + 2 * GAP;

/// Width of `text` drawn by [`draw_text`], in pixels.
pub fn text_width(text: &str) -> u32 {
    8 * SCALE * text.chars().count() as u32
}

/// Draws ASCII `text` with its top-left corner at `(x, y)` in the 8×8 public-domain font of
/// `font8x8`, scaled by [`SCALE`]; other characters draw as blanks, pixels outside the
/// image are skipped.
pub fn draw_text(image: &mut RgbImage, x: u32, y: u32, text: &str, colour: Rgb<u8>) {
    for (k, c) in text.chars().enumerate() {
        let glyph = font8x8::legacy::BASIC_LEGACY
            .get(c as usize)
            .copied()
            .unwrap_or([0; 8]);
        let left = x + 8 * SCALE * k as u32;
        for (row, bits) in glyph.iter().enumerate() {
            for col in 0..8 {
                if bits & (1 << col) == 0 {
                    continue;
                }
                for dy in 0..SCALE {
                    for dx in 0..SCALE {
                        let (px, py) = (left + col * SCALE + dx, y + row as u32 * SCALE + dy);
                        if px < image.width() && py < image.height() {
                            image.put_pixel(px, py, colour);
                        }
                    }
                }
            }
        }
    }
}

/// Lays out `rows` of equally sized tiles on a [`GUTTER`]-coloured sheet with [`GAP`]
/// pixels between and around them, `columns` labels centred above the columns and
/// `row_labels` to the left of the rows.
pub fn compose(rows: &[Vec<RgbImage>], row_labels: &[&str], columns: &[&str]) -> RgbImage {
    let (tw, th) = rows
        .iter()
        .flatten()
        .next()
        .map_or((0, 0), |t| t.dimensions());
    let cols = rows.iter().map(Vec::len).max().unwrap_or(0) as u32;
    let n = rows.len() as u32;
    let label_w = row_labels.iter().map(|l| text_width(l)).max().unwrap_or(0);
    let left = if label_w > 0 { label_w + 2 * GAP } else { GAP };
    let top = if columns.is_empty() { GAP } else { BAND };
    let mut sheet = RgbImage::from_pixel(left + cols * (tw + GAP), top + n * (th + GAP), GUTTER);
    for (i, label) in columns.iter().enumerate().take(cols as usize) {
        let x0 = left + i as u32 * (tw + GAP);
        let x = x0 + tw.saturating_sub(text_width(label)) / 2;
        draw_text(&mut sheet, x, GAP, label, INK);
    }
    for (j, row) in rows.iter().enumerate() {
        let y = top + j as u32 * (th + GAP);
        if let Some(label) = row_labels.get(j) {
            let ty = y + th.saturating_sub(8 * SCALE) / 2;
            draw_text(&mut sheet, GAP, ty, label, INK);
        }
        for (i, tile) in row.iter().enumerate() {
            let x = left + i as u32 * (tw + GAP);
            imageops::replace(&mut sheet, tile, i64::from(x), i64::from(y));
        }
    }
    sheet
}

/// Runs `povrs contact-sheet`: one column per lecture scene, rows POV-Ray, povrs, heat map.
pub fn run(a: ContactSheetArgs) -> Result<(), Error> {
    let options = RenderOptions {
        threads: a.threads,
        ..crate::lecture::options()
    };
    let mut rows = vec![Vec::new(), Vec::new(), Vec::new()];
    // Only the images POV-Ray can make (Gouraud shading is a povrs extension).
    let scenes: Vec<_> = crate::lecture::SCENES
        .iter()
        .filter_map(|s| s.reference.map(|r| (s, r)))
        .collect();
    for &(s, reference_id) in &scenes {
        let name = s.path;
        let options = RenderOptions {
            shading: s.shading,
            ..options.clone()
        };
        let povrs = crate::render_source(name, s.source, &options)?;
        let reference = read_rgb(&a.root.join("reference").join(format!("{reference_id}.png")))?;
        let m = compare(&reference, &povrs).map_err(|e| Error::Options(format!("{name}: {e}")))?;
        println!(
            "{:<14} PSNR {:>6} dB  within2 {:>7.3} %  max diff {}",
            s.name,
            format_psnr(m.psnr),
            m.within2,
            m.max_diff
        );
        rows[2].push(heatmap(&reference, &povrs));
        rows[0].push(reference);
        rows[1].push(povrs);
    }
    let labels: Vec<&str> = scenes.iter().map(|(s, _)| s.label).collect();
    let sheet = compose(&rows, &["POV-Ray", "povrs", "heat map"], &labels);
    if let Some(parent) = a.out.parent().filter(|p| !p.as_os_str().is_empty()) {
        std::fs::create_dir_all(parent).map_err(|e| Error::io(parent, e))?;
    }
    let bytes = crate::image_out::png_bytes(&sheet).map_err(|e| Error::Encode(e.to_string()))?;
    crate::image_out::write_atomic(&a.out, &bytes).map_err(|e| Error::io(&a.out, e))?;
    println!(
        "wrote {} ({}x{}: columns {}; rows POV-Ray, povrs, heat map)",
        a.out.display(),
        sheet.width(),
        sheet.height(),
        scenes
            .iter()
            .map(|(s, _)| s.name)
            .collect::<Vec<_>>()
            .join(", ")
    );
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn tiles_are_placed_on_a_grid() {
        let red = RgbImage::from_pixel(3, 2, Rgb([255, 0, 0]));
        let blue = RgbImage::from_pixel(3, 2, Rgb([0, 0, 255]));
        let sheet = compose(
            &[vec![red.clone(), blue.clone()], vec![blue, red]],
            &[],
            &[],
        );
        assert_eq!(
            sheet.dimensions(),
            (GAP + 2 * (3 + GAP), GAP + 2 * (2 + GAP))
        );
        assert_eq!(sheet.get_pixel(GAP, GAP).0, [255, 0, 0]);
        assert_eq!(sheet.get_pixel(2 * GAP + 3, GAP).0, [0, 0, 255]);
        assert_eq!(sheet.get_pixel(GAP, 2 * GAP + 2).0, [0, 0, 255]);
        assert_eq!(sheet.get_pixel(0, 0).0, GUTTER.0);
    }

    #[test]
    fn labels_are_drawn_in_the_margins() {
        let tile = RgbImage::from_pixel(40, 20, Rgb([0, 0, 0]));
        let sheet = compose(&[vec![tile]], &["ab"], &["x"]);
        let left = text_width("ab") + 2 * GAP;
        assert_eq!(sheet.dimensions(), (left + 40 + GAP, BAND + 20 + GAP));
        let inked = |x0: u32, x1: u32, y0: u32, y1: u32| {
            (x0..x1).any(|x| (y0..y1).any(|y| sheet.get_pixel(x, y).0 == INK.0))
        };
        assert!(inked(left, left + 40, 0, BAND), "column label");
        assert!(inked(0, left, BAND, BAND + 20), "row label");
        assert!(!inked(left, left + 40, BAND, BAND + 20), "tiles stay clean");
        assert_eq!(text_width("abc"), 24 * SCALE);
    }
}
