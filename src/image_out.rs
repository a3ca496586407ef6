//! Image output: gamma encoding, clipping and 8-bit quantisation as POV-Ray writes PNG
//! files, and writing through a temporary file so that no partial file is ever left.

use std::fs;
use std::io::{BufWriter, Write};
use std::path::{Path, PathBuf};
use std::sync::Mutex;

use image::RgbImage;
use rayon::prelude::*;

use crate::render::Framebuffer;
use crate::scene::GammaMode;

/// Quantises one encoded channel: `floor(clamp(x, 0, 1)·255 + 0.5)` (no dithering).
pub fn quantise(x: f32) -> u8 {
    (x.clamp(0.0, 1.0) * 255.0 + 0.5).floor() as u8
}

/// Converts working-space colours to 8-bit RGB as POV-Ray's PNG output: `Q(E(c))` per
/// channel, with `E` the gamma mode's output encoding. Rows are converted in parallel
/// (on the current rayon pool) through a [`LevelTable`], which gives the same bytes as
/// evaluating `Q(E(c))` directly.
pub fn encode(fb: &Framebuffer, gamma: GammaMode) -> RgbImage {
    let table = LevelTable::new(gamma);
    let mut img = RgbImage::new(fb.width, fb.height);
    let row = (fb.width as usize * 3).max(1);
    img.par_chunks_mut(row)
        .zip(fb.pixels.par_chunks(fb.width.max(1) as usize))
        .for_each(|(out, colours)| {
            for (px, c) in out.chunks_exact_mut(3).zip(colours) {
                px.copy_from_slice(&[table.level(c.x), table.level(c.y), table.level(c.z)]);
            }
        });
    img
}

/// The output level of a working-space channel under one gamma mode, `Q(E(x))`, looked up
/// instead of computed: the two `powf` calls of `E` cost more than the rest of a large,
/// simple render.
///
/// `Q∘E` is non-decreasing, so it is described exactly by the least value reaching each
/// level 1…255 (found by bisection over the ordered bit patterns of positive floats). A
/// coarse table indexed by the top bits of `x` gives the level at the start of `x`'s
/// bucket; the thresholds inside the bucket finish the count.
pub struct LevelTable {
    /// `thresholds[k]`: least `x` with `Q(E(x)) ≥ k + 1`.
    thresholds: [f32; 255],
    /// Level of the smallest float of each bucket of `2^BUCKET_SHIFT` bit patterns.
    coarse: Vec<u8>,
}

/// Low bits of a float's pattern ignored by the coarse table: 16 bits leave the exponent
/// and 7 mantissa bits, so a bucket spans less than 1 % of its values.
const BUCKET_SHIFT: u32 = 16;

impl LevelTable {
    /// The table of `gamma`'s output encoding.
    pub fn new(gamma: GammaMode) -> LevelTable {
        let direct = |x: f32| quantise(gamma.encode_output(x));
        let inf = f32::INFINITY.to_bits();
        let mut thresholds = [f32::INFINITY; 255];
        for (k, t) in thresholds.iter_mut().enumerate() {
            let level = k as u8 + 1;
            // Least pattern in [0, inf] reaching `level` (inf when none does).
            let (mut lo, mut hi) = (0u32, inf);
            if direct(f32::from_bits(hi)) < level {
                continue;
            }
            while lo < hi {
                let mid = lo + (hi - lo) / 2;
                if direct(f32::from_bits(mid)) >= level {
                    hi = mid;
                } else {
                    lo = mid + 1;
                }
            }
            *t = f32::from_bits(lo);
        }
        let buckets = (inf >> BUCKET_SHIFT) as usize + 1;
        let mut coarse = Vec::with_capacity(buckets);
        let mut level = 0u8;
        for b in 0..buckets {
            let x = f32::from_bits((b as u32) << BUCKET_SHIFT);
            while level < 255 && x >= thresholds[level as usize] {
                level += 1;
            }
            coarse.push(level);
        }
        LevelTable { thresholds, coarse }
    }

    /// `Q(E(x))`: 0 for negative values and NaN, 255 from the last threshold on.
    #[inline]
    pub fn level(&self, x: f32) -> u8 {
        // Below the first threshold, or NaN.
        if matches!(
            x.partial_cmp(&self.thresholds[0]),
            None | Some(std::cmp::Ordering::Less)
        ) {
            return 0;
        }
        let mut level = self.coarse[(x.to_bits() >> BUCKET_SHIFT) as usize];
        while level < 255 && x >= self.thresholds[level as usize] {
            level += 1;
        }
        level
    }
}

/// The kinds of image file povrs writes (POV-Ray's `+F` letters).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum FileKind {
    /// PNG (`+FN`).
    #[default]
    Png,
    /// Binary PPM (`+FP`).
    Ppm,
    /// Uncompressed Targa (`+FT`).
    Targa,
    /// Run-length compressed Targa (`+FC`).
    TargaRle,
}

/// An output file format: its kind and bits per colour channel (8, or 16 for PNG and
/// PPM; Targa is always 8).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct OutputFormat {
    /// Which kind of file.
    pub kind: FileKind,
    /// Bits per colour channel.
    pub bits: u8,
}

impl Default for OutputFormat {
    fn default() -> Self {
        OutputFormat {
            kind: FileKind::Png,
            bits: 8,
        }
    }
}

impl OutputFormat {
    /// The file name extension POV-Ray gives this kind.
    pub fn extension(self) -> &'static str {
        match self.kind {
            FileKind::Png => "png",
            FileKind::Ppm => "ppm",
            FileKind::Targa | FileKind::TargaRle => "tga",
        }
    }

    /// Bits per channel actually written: 16 where the kind has it, else 8.
    pub fn written_bits(self) -> u8 {
        match self.kind {
            FileKind::Png | FileKind::Ppm if self.bits > 8 => 16,
            _ => 8,
        }
    }
}

/// Quantises one encoded channel to 16 bits: `floor(clamp(x, 0, 1)·65535 + 0.5)`.
pub fn quantise16(x: f32) -> u16 {
    (x.clamp(0.0, 1.0) * 65535.0 + 0.5).floor() as u16
}

/// The bytes of the image file of `fb` in `format`, each channel `Q(E(c))` as
/// [`encode`] (16-bit formats quantise to 65535 levels instead of 255).
pub fn file_bytes(
    fb: &Framebuffer,
    gamma: GammaMode,
    format: OutputFormat,
) -> Result<Vec<u8>, String> {
    use image::ImageEncoder;
    let (w, h) = (fb.width, fb.height);
    let mut out = Vec::new();
    if format.written_bits() == 16 {
        let samples: Vec<u16> = fb
            .pixels
            .iter()
            .flat_map(|c| [c.x, c.y, c.z])
            .map(|x| quantise16(gamma.encode_output(x)))
            .collect();
        match format.kind {
            FileKind::Png => {
                let be: Vec<u8> = samples.iter().flat_map(|v| v.to_be_bytes()).collect();
                let mut enc = png_encoder(&mut out, w, h);
                enc.set_depth(png::BitDepth::Sixteen);
                let mut wr = enc.write_header().map_err(|e| e.to_string())?;
                wr.write_image_data(&be).map_err(|e| e.to_string())?;
                wr.finish().map_err(|e| e.to_string())?;
            }
            _ => {
                // Binary PPM with a maximum of 65535: two bytes per sample, most
                // significant first (the image crate's encoder writes 8-bit samples only).
                out.extend_from_slice(format!("P6\n{w} {h}\n65535\n").as_bytes());
                out.extend(samples.iter().flat_map(|v| v.to_be_bytes()));
            }
        }
        return Ok(out);
    }
    let img = encode(fb, gamma);
    match format.kind {
        FileKind::Png => return png_bytes(&img).map_err(|e| e.to_string()),
        FileKind::Ppm => image::codecs::pnm::PnmEncoder::new(&mut out)
            .with_subtype(image::codecs::pnm::PnmSubtype::Pixmap(
                image::codecs::pnm::SampleEncoding::Binary,
            ))
            .write_image(img.as_raw(), w, h, image::ExtendedColorType::Rgb8),
        FileKind::Targa => image::codecs::tga::TgaEncoder::new(&mut out)
            .disable_rle()
            .write_image(img.as_raw(), w, h, image::ExtendedColorType::Rgb8),
        FileKind::TargaRle => image::codecs::tga::TgaEncoder::new(&mut out).write_image(
            img.as_raw(),
            w,
            h,
            image::ExtendedColorType::Rgb8,
        ),
    }
    .map_err(|e| e.to_string())?;
    Ok(out)
}

/// A PNG encoder of an RGB image with the `sRGB` and `gAMA 0.45455` chunks POV-Ray
/// writes, quickly compressed.
fn png_encoder<W: Write>(out: W, width: u32, height: u32) -> png::Encoder<'static, W> {
    let mut enc = png::Encoder::new(out, width, height);
    // Quick compression: large renders spent a tenth of their time in deflate.
    enc.set_compression(png::Compression::Fast);
    enc.set_color(png::ColorType::Rgb);
    enc.set_depth(png::BitDepth::Eight);
    enc.set_source_srgb(png::SrgbRenderingIntent::Perceptual);
    enc.set_source_gamma(png::ScaledFloat::from_scaled(45455));
    enc
}

/// Encodes `img` as PNG with the `sRGB` and `gAMA 0.45455` chunks POV-Ray writes.
pub fn png_bytes(img: &RgbImage) -> Result<Vec<u8>, png::EncodingError> {
    png_bytes_with_text(img, &[])
}

/// [`png_bytes`] with `tEXt` chunks (keyword, text) before the image data.
pub fn png_bytes_with_text(
    img: &RgbImage,
    text: &[(&str, &str)],
) -> Result<Vec<u8>, png::EncodingError> {
    let mut out = Vec::new();
    {
        let mut enc = png_encoder(&mut out, img.width(), img.height());
        for (keyword, t) in text {
            enc.add_text_chunk(keyword.to_string(), t.to_string())?;
        }
        let mut w = enc.write_header()?;
        w.write_image_data(img.as_raw())?;
        w.finish()?;
    }
    Ok(out)
}

/// The rows `top..bottom` of `img`.
pub fn rows(img: &RgbImage, top: u32, bottom: u32) -> RgbImage {
    let row = img.width() as usize * 3;
    let data = img.as_raw()[top as usize * row..bottom as usize * row].to_vec();
    RgbImage::from_raw(img.width(), bottom - top, data).expect("whole rows")
}

/// Reads an 8-bit RGB PNG and its `tEXt` chunks (keyword, text).
pub fn read_png_with_text(bytes: &[u8]) -> Result<(RgbImage, Vec<(String, String)>), String> {
    let mut decoder = png::Decoder::new(std::io::Cursor::new(bytes));
    decoder.set_transformations(png::Transformations::IDENTITY);
    let mut reader = decoder.read_info().map_err(|e| e.to_string())?;
    let info = reader.info();
    if info.color_type != png::ColorType::Rgb || info.bit_depth != png::BitDepth::Eight {
        return Err("not an 8-bit RGB PNG".into());
    }
    let text = info
        .uncompressed_latin1_text
        .iter()
        .map(|t| (t.keyword.clone(), t.text.clone()))
        .collect();
    let (w, h) = (info.width, info.height);
    let mut buf = vec![0; reader.output_buffer_size().ok_or("image too large")?];
    reader.next_frame(&mut buf).map_err(|e| e.to_string())?;
    buf.truncate(w as usize * h as usize * 3);
    let img = RgbImage::from_raw(w, h, buf).ok_or("truncated image")?;
    Ok((img, text))
}

/// Writes `bytes` to `path` atomically: into a temporary file beside it, then renamed.
pub fn write_atomic(path: &Path, bytes: &[u8]) -> std::io::Result<()> {
    let dir = path
        .parent()
        .filter(|p| !p.as_os_str().is_empty())
        .unwrap_or(Path::new("."));
    let name = path
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_else(|| "out".into());
    let tmp = dir.join(format!(".{name}.{}.tmp", std::process::id()));
    let _pending = Pending::register(&tmp);
    let result = (|| {
        let mut f = BufWriter::new(fs::File::create(&tmp)?);
        f.write_all(bytes)?;
        f.into_inner().map_err(|e| e.into_error())?.sync_all()?;
        fs::rename(&tmp, path)
    })();
    if result.is_err() {
        let _ = fs::remove_file(&tmp);
    }
    result
}

/// Temporary files being written, removed by the interrupt handler.
static PENDING: Mutex<Vec<PathBuf>> = Mutex::new(Vec::new());

/// Registration of one temporary file in [`PENDING`] for as long as it lives.
struct Pending(PathBuf);

impl Pending {
    fn register(path: &Path) -> Pending {
        if let Ok(mut p) = PENDING.lock() {
            p.push(path.to_path_buf());
        }
        Pending(path.to_path_buf())
    }
}

impl Drop for Pending {
    fn drop(&mut self) {
        if let Ok(mut p) = PENDING.lock() {
            p.retain(|q| q != &self.0);
        }
    }
}

/// Removes every temporary file [`write_atomic`] is writing now.
pub fn remove_pending_files() {
    let paths = match PENDING.lock() {
        Ok(p) => p.clone(),
        Err(poisoned) => poisoned.into_inner().clone(),
    };
    for p in paths {
        let _ = fs::remove_file(p);
    }
}

/// On Unix, makes SIGINT (Ctrl-C), SIGTERM and SIGHUP end the process with status
/// 128 + signal number (130, 143, 129) after removing the temporary files being written,
/// so an interrupted command leaves no partial output. A second call does nothing.
pub fn exit_cleanly_on_signals() {
    #[cfg(unix)]
    {
        use signal_hook::consts::{SIGHUP, SIGINT, SIGTERM};
        static INSTALLED: std::sync::Once = std::sync::Once::new();
        INSTALLED.call_once(|| {
            let Ok(mut signals) = signal_hook::iterator::Signals::new([SIGINT, SIGTERM, SIGHUP])
            else {
                return;
            };
            std::thread::spawn(move || {
                if let Some(sig) = signals.forever().next() {
                    remove_pending_files();
                    eprintln!("povrs: interrupted (signal {sig}); no output written");
                    std::process::exit(128 + sig);
                }
            });
        });
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Every gamma mode's table agrees with the direct formula on a dense sample of
    /// floats and on every pattern within 2048 of each level threshold.
    #[test]
    fn level_table_matches_the_formula() {
        use crate::scene::settings::WorkingGamma;
        let modes = [
            GammaMode::Legacy,
            GammaMode::Assumed37(WorkingGamma::Power(1.0)),
            GammaMode::Assumed37(WorkingGamma::Power(2.2)),
            GammaMode::Assumed37(WorkingGamma::Srgb),
            GammaMode::Assumed36(WorkingGamma::Power(1.8)),
            GammaMode::Assumed37(WorkingGamma::Power(0.45)),
        ];
        for gamma in modes {
            let table = LevelTable::new(gamma);
            let check = |x: f32| {
                let want = quantise(gamma.encode_output(x));
                assert_eq!(
                    table.level(x),
                    want,
                    "{gamma:?} at {x:e} ({:#x})",
                    x.to_bits()
                );
            };
            for x in [
                f32::NAN,
                -1.0,
                -0.0,
                0.0,
                f32::MIN_POSITIVE,
                1.0,
                2.0,
                f32::INFINITY,
            ] {
                check(x);
            }
            let inf = f32::INFINITY.to_bits();
            for bits in (0..inf).step_by(4099) {
                check(f32::from_bits(bits));
                check(-f32::from_bits(bits));
            }
            for t in table.thresholds.iter().filter(|t| t.is_finite()) {
                let b = t.to_bits();
                for bits in b.saturating_sub(2048)..(b + 2048).min(inf) {
                    check(f32::from_bits(bits));
                }
            }
        }
    }

    #[test]
    fn quantise_rounds_and_clips() {
        assert_eq!(quantise(-0.2), 0);
        assert_eq!(quantise(0.5), 128);
        assert_eq!(quantise(1.7), 255);
        assert_eq!(quantise(0.25 / 255.0 * 2.0), 1);
    }

    /// Serialises the tests that write through [`write_atomic`]: the cleanup test removes
    /// every pending file of the process.
    static WRITES: Mutex<()> = Mutex::new(());

    #[test]
    fn interrupt_cleanup_removes_files_being_written() {
        let _guard = WRITES.lock().unwrap_or_else(|p| p.into_inner());
        let tmp = std::env::temp_dir().join(format!(".povrs-pending-{}.tmp", std::process::id()));
        fs::write(&tmp, b"partial").unwrap();
        let pending = Pending::register(&tmp);
        remove_pending_files();
        assert!(!tmp.exists());
        drop(pending);
        assert!(!PENDING.lock().unwrap().contains(&tmp));
    }

    #[test]
    fn atomic_write_leaves_only_the_final_file() {
        let _guard = WRITES.lock().unwrap_or_else(|p| p.into_inner());
        let dir = std::env::temp_dir().join(format!("povrs-out-{}", std::process::id()));
        fs::create_dir_all(&dir).unwrap();
        let path = dir.join("a.png");
        write_atomic(&path, b"abc").unwrap();
        assert_eq!(fs::read(&path).unwrap(), b"abc");
        let names: Vec<_> = fs::read_dir(&dir)
            .unwrap()
            .map(|e| e.unwrap().file_name())
            .collect();
        assert_eq!(names.len(), 1);
        // An unwritable destination fails without leaving anything behind.
        assert!(write_atomic(&dir.join("missing/b.png"), b"x").is_err());
        fs::remove_dir_all(&dir).unwrap();
    }
}
