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

/// Colour of the sheet between the tiles: mid grey, so white backgrounds still show
/// their edges.
pub const GUTTER: Rgb<u8> = Rgb([128, 128, 128]);

/// Lays out `rows` of equally sized tiles on a [`GUTTER`]-coloured sheet with [`GAP`]
/// pixels between and around them.
pub fn compose(rows: &[Vec<RgbImage>]) -> RgbImage {
    let (tw, th) = rows
        .iter()
        .flatten()
        .next()
        .map_or((0, 0), |t| t.dimensions());
    let cols = rows.iter().map(Vec::len).max().unwrap_or(0) as u32;
    let n = rows.len() as u32;
    let mut sheet = RgbImage::from_pixel(GAP + cols * (tw + GAP), GAP + n * (th + GAP), GUTTER);
    for (j, row) in rows.iter().enumerate() {
        for (i, tile) in row.iter().enumerate() {
            let x = GAP + i as u32 * (tw + GAP);
            let y = GAP + j as u32 * (th + GAP);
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
    for s in crate::lecture::SCENES {
        let name = format!("scenes/lecture/{}.pov", s.name);
        let povrs = crate::render_source(&name, s.source, &options)?;
        let reference = read_rgb(&a.root.join("reference").join(format!("{}-aa.png", s.name)))?;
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
    let sheet = compose(&rows);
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
        crate::lecture::SCENES
            .iter()
            .map(|s| s.name)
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
        let sheet = compose(&[vec![red.clone(), blue.clone()], vec![blue, red]]);
        assert_eq!(
            sheet.dimensions(),
            (GAP + 2 * (3 + GAP), GAP + 2 * (2 + GAP))
        );
        assert_eq!(sheet.get_pixel(GAP, GAP).0, [255, 0, 0]);
        assert_eq!(sheet.get_pixel(2 * GAP + 3, GAP).0, [0, 0, 255]);
        assert_eq!(sheet.get_pixel(GAP, 2 * GAP + 2).0, [0, 0, 255]);
        assert_eq!(sheet.get_pixel(0, 0).0, GUTTER.0);
    }
}
