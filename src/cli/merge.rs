//! `povrs merge`: joins the parts written by `povrs render --shard K/N` into the image a
//! whole render writes, byte for byte, after checking that they are every band of one
//! render (same scene, size and settings, each band once).

use std::path::PathBuf;

use clap::Args;

use crate::Error;
use crate::render::shard::{Band, KEYWORD};

/// Arguments of `povrs merge`.
#[derive(Args, Debug)]
pub struct MergeArgs {
    /// The image to write.
    #[arg(short, long)]
    pub output: PathBuf,
    /// The parts, in any order (PNG files written by `povrs render --shard`).
    #[arg(required = true)]
    pub parts: Vec<PathBuf>,
}

/// A part read back: its file, band, image size and rows.
struct Part {
    file: PathBuf,
    band: Band,
    width: u32,
    height: u32,
    image: image::RgbImage,
}

/// Reads one part and the band it records.
fn read_part(file: &PathBuf) -> Result<Part, Error> {
    let bytes = std::fs::read(file).map_err(|e| Error::io(file, e))?;
    let not_part = |why: &str| {
        Error::Options(format!(
            "{}: not a part written by `povrs render --shard` ({why})",
            file.display()
        ))
    };
    let (image, text) = crate::image_out::read_png_with_text(&bytes).map_err(|e| not_part(&e))?;
    let label = text
        .iter()
        .find(|(k, _)| k == KEYWORD)
        .map(|(_, t)| t.as_str())
        .ok_or_else(|| not_part("no band recorded"))?;
    let (band, width, height) =
        Band::from_label(label).ok_or_else(|| not_part("the band it records is unreadable"))?;
    let expected = band.shard.rows(height).ok();
    if image.width() != width
        || expected != Some((band.top, band.bottom))
        || image.height() != band.bottom - band.top
    {
        return Err(not_part("its rows are not the band it records"));
    }
    Ok(Part {
        file: file.clone(),
        band,
        width,
        height,
        image,
    })
}

/// Runs `povrs merge`.
pub fn run(a: MergeArgs) -> Result<(), Error> {
    let parts = a
        .parts
        .iter()
        .map(read_part)
        .collect::<Result<Vec<_>, _>>()?;
    let first = &parts[0];
    for p in &parts[1..] {
        let what = if (p.width, p.height) != (first.width, first.height) {
            Some(format!(
                "{}x{} against {}x{}",
                p.width, p.height, first.width, first.height
            ))
        } else if p.band.shard.n != first.band.shard.n {
            Some(format!(
                "{} bands against {}",
                p.band.shard.n, first.band.shard.n
            ))
        } else if p.band.key != first.band.key {
            Some("another scene or other settings".to_string())
        } else {
            None
        };
        if let Some(what) = what {
            return Err(Error::Options(format!(
                "{} and {} are not parts of one render: {what}",
                first.file.display(),
                p.file.display()
            )));
        }
    }
    let n = first.band.shard.n;
    let mut by_band: Vec<Option<&Part>> = vec![None; n as usize];
    for p in &parts {
        let slot = &mut by_band[p.band.shard.k as usize - 1];
        if let Some(q) = slot {
            return Err(Error::Options(format!(
                "{} and {} both hold band {}/{n}",
                q.file.display(),
                p.file.display(),
                p.band.shard.k
            )));
        }
        *slot = Some(p);
    }
    let missing: Vec<String> = (1..=n)
        .filter(|k| by_band[*k as usize - 1].is_none())
        .map(|k| format!("{k}/{n}"))
        .collect();
    if !missing.is_empty() {
        return Err(Error::Options(format!(
            "the parts are incomplete: band {} missing",
            missing.join(", ")
        )));
    }
    let mut data = Vec::with_capacity(first.width as usize * first.height as usize * 3);
    for p in by_band.into_iter().flatten() {
        data.extend_from_slice(p.image.as_raw());
    }
    let image = image::RgbImage::from_raw(first.width, first.height, data)
        .ok_or_else(|| Error::Options("the parts do not fill the image".into()))?;
    let bytes = crate::image_out::png_bytes(&image).map_err(|e| Error::Encode(e.to_string()))?;
    crate::image_out::write_atomic(&a.output, &bytes).map_err(|e| {
        Error::Options(format!(
            "cannot write the image to {}: {e}",
            a.output.display()
        ))
    })?;
    eprintln!(
        "povrs: wrote {} ({}x{}, {n} parts)",
        a.output.display(),
        first.width,
        first.height
    );
    Ok(())
}
