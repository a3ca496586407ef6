//! Image output: gamma encoding, clipping and 8-bit quantisation as POV-Ray writes PNG
//! files, and writing through a temporary file so that no partial file is ever left.

use std::fs;
use std::io::{BufWriter, Write};
use std::path::{Path, PathBuf};
use std::sync::Mutex;

use glam::Vec3;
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
    /// OpenEXR (`+FE`): linear half-float RGB(A), ZIP compressed.
    Exr,
    /// Radiance HDR (`+FH`): linear RGBE, run-length compressed.
    Hdr,
}

/// An output file format: its kind, bits per colour channel (8, or 16 for PNG and PPM;
/// Targa is always 8; OpenEXR and HDR have their own encodings) and whether an alpha
/// channel is written (`+UA`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct OutputFormat {
    /// Which kind of file.
    pub kind: FileKind,
    /// Bits per colour channel.
    pub bits: u8,
    /// Whether the image has an alpha channel (`+UA`, `Output_Alpha`): the background
    /// is transparent where the scene makes it so. PNG, Targa and OpenEXR store it;
    /// PPM and HDR get the colours composited on black.
    pub alpha: bool,
}

impl Default for OutputFormat {
    fn default() -> Self {
        OutputFormat {
            kind: FileKind::Png,
            bits: 8,
            alpha: false,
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
            FileKind::Exr => "exr",
            FileKind::Hdr => "hdr",
        }
    }

    /// Bits per channel actually written: 16 where the kind has it, else 8 (OpenEXR
    /// writes 16-bit floats, HDR an 8-bit mantissa per channel and a shared exponent,
    /// whatever the bits asked for).
    pub fn written_bits(self) -> u8 {
        match self.kind {
            FileKind::Png | FileKind::Ppm if self.bits > 8 => 16,
            FileKind::Exr => 16,
            _ => 8,
        }
    }

    /// POV-Ray's warning when an alpha channel is asked of a kind of file without one
    /// (the colours are then written composited on black).
    pub fn ignored_alpha(self) -> Option<String> {
        (self.alpha && !self.kind_has_alpha()).then(|| {
            "alpha channel output is not supported with this output file type (PPM, HDR): \
             the colours are written composited on black"
                .to_string()
        })
    }

    /// Whether this kind of file stores an alpha channel (POV-Ray's file type table:
    /// PNG, Targa and OpenEXR do; PPM and HDR do not).
    pub fn kind_has_alpha(self) -> bool {
        matches!(
            self.kind,
            FileKind::Png | FileKind::Targa | FileKind::TargaRle | FileKind::Exr
        )
    }
}

/// The stored colour and alpha of a pixel with an alpha channel as POV-Ray encodes them
/// for a file with straight (not premultiplied) alpha, PNG and Targa: `alpha = 1 − t`,
/// raised to the grey level of a colour brighter than it (so that highlights on
/// transparent surfaces survive clipping), then the colour divided by it (by 1e-6
/// where it is 0). (POV-Ray `GetEncodedRGBAValue` from its premultiplied container.)
pub fn unpremultiply(c: Vec3, transmit: f32) -> (Vec3, f32) {
    let mut alpha = 1.0 - transmit;
    let bright = crate::scene::colour::grey_level(c) as f32;
    if bright > alpha {
        alpha = bright.min(1.0);
    }
    let divisor = if alpha == 0.0 { 1.0e-6 } else { alpha };
    (c / divisor, alpha)
}

/// A working-space channel as linear light, for the floating-point formats (OpenEXR,
/// HDR): POV-Ray transcodes from the working gamma to a neutral one, so a linear working
/// space (the 3.7 default) writes the values unchanged. In the legacy mode POV-Ray takes
/// the display gamma as the working one, sRGB by default (`Display_Gamma` is not read).
pub fn linear(gamma: GammaMode, x: f32) -> f32 {
    use crate::scene::settings::WorkingGamma;
    match gamma {
        GammaMode::Legacy => crate::scene::settings::srgb_decode(x),
        GammaMode::Assumed36(WorkingGamma::Power(g))
        | GammaMode::Assumed37(WorkingGamma::Power(g))
            if (g - 1.0).abs() <= 0.01 =>
        {
            x
        }
        _ => gamma.decode(x),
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
    match format.kind {
        FileKind::Exr => return exr_bytes(fb, gamma, format.alpha),
        FileKind::Hdr => return Ok(hdr_bytes(fb, gamma)),
        _ => {}
    }
    if format.alpha && !fb.transmit.is_empty() && format.kind_has_alpha() {
        return straight_alpha_bytes(fb, gamma, format);
    }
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
                return png_file(w, h, png::ColorType::Rgb, png::BitDepth::Sixteen, &be);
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
        // Targa, run-length or not (OpenEXR and HDR were written above).
        _ => {
            return targa_file(
                format.kind,
                w,
                h,
                image::ExtendedColorType::Rgb8,
                img.as_raw(),
            );
        }
    }
    .map_err(|e| e.to_string())?;
    Ok(out)
}

/// A PNG file of `data` (rows of samples, 16-bit ones most significant byte first) with
/// POV-Ray's chunks ([`png_encoder`]).
fn png_file(
    w: u32,
    h: u32,
    colour: png::ColorType,
    depth: png::BitDepth,
    data: &[u8],
) -> Result<Vec<u8>, String> {
    let mut out = Vec::new();
    let mut enc = png_encoder(&mut out, w, h);
    enc.set_color(colour);
    enc.set_depth(depth);
    let mut wr = enc.write_header().map_err(|e| e.to_string())?;
    wr.write_image_data(data).map_err(|e| e.to_string())?;
    wr.finish().map_err(|e| e.to_string())?;
    Ok(out)
}

/// A Targa file of 8-bit `data`: uncompressed for [`FileKind::Targa`], run-length
/// encoded otherwise.
fn targa_file(
    kind: FileKind,
    w: u32,
    h: u32,
    colour: image::ExtendedColorType,
    data: &[u8],
) -> Result<Vec<u8>, String> {
    use image::ImageEncoder;
    let mut out = Vec::new();
    let enc = image::codecs::tga::TgaEncoder::new(&mut out);
    let enc = if kind == FileKind::Targa {
        enc.disable_rle()
    } else {
        enc
    };
    enc.write_image(data, w, h, colour)
        .map_err(|e| e.to_string())?;
    Ok(out)
}

/// The bytes of a PNG (8 or 16 bits) or Targa (8 bits) file with straight alpha: each
/// pixel's colour and alpha from [`unpremultiply`], the colour then `Q(E(c))`, the alpha
/// quantised linearly.
fn straight_alpha_bytes(
    fb: &Framebuffer,
    gamma: GammaMode,
    format: OutputFormat,
) -> Result<Vec<u8>, String> {
    let (w, h) = (fb.width, fb.height);
    let pixels = fb.pixels.iter().zip(&fb.transmit);
    if format.kind == FileKind::Png && format.written_bits() == 16 {
        let mut be = Vec::with_capacity(fb.pixels.len() * 8);
        for (c, t) in pixels {
            let (c, a) = unpremultiply(*c, *t);
            for v in [c.x, c.y, c.z].map(|x| quantise16(gamma.encode_output(x))) {
                be.extend_from_slice(&v.to_be_bytes());
            }
            be.extend_from_slice(&quantise16(a).to_be_bytes());
        }
        return png_file(w, h, png::ColorType::Rgba, png::BitDepth::Sixteen, &be);
    }
    let table = LevelTable::new(gamma);
    let mut rgba = Vec::with_capacity(fb.pixels.len() * 4);
    for (c, t) in pixels {
        let (c, a) = unpremultiply(*c, *t);
        rgba.extend_from_slice(&[
            table.level(c.x),
            table.level(c.y),
            table.level(c.z),
            quantise(a),
        ]);
    }
    match format.kind {
        FileKind::Png => png_file(w, h, png::ColorType::Rgba, png::BitDepth::Eight, &rgba),
        _ => targa_file(format.kind, w, h, image::ExtendedColorType::Rgba8, &rgba),
    }
}

/// The bytes of an OpenEXR file as POV-Ray writes it: half-float R, G, B (and A with an
/// alpha channel, the colours then premultiplied by it, as OpenEXR has them), linear
/// values ([`linear`]) unclipped, scan lines top to bottom, ZIP compression in blocks
/// of 16 lines.
pub fn exr_bytes(fb: &Framebuffer, gamma: GammaMode, alpha: bool) -> Result<Vec<u8>, String> {
    use exr::prelude::*;
    let (w, h) = (fb.width as usize, fb.height as usize);
    let lin = |i: usize, k: usize| -> f16 {
        let c = fb.pixels[i];
        f16::from_f32(linear(gamma, [c.x, c.y, c.z][k]))
    };
    let at = |p: Vec2<usize>| p.y() * w + p.x();
    let mut out = std::io::Cursor::new(Vec::new());
    let encoding = Encoding {
        compression: Compression::ZIP16,
        blocks: Blocks::ScanLines,
        line_order: LineOrder::Increasing,
    };
    let written = if alpha && !fb.transmit.is_empty() {
        let channels = SpecificChannels::rgba(|p: Vec2<usize>| {
            let i = at(p);
            (
                lin(i, 0),
                lin(i, 1),
                lin(i, 2),
                f16::from_f32(1.0 - fb.transmit[i]),
            )
        });
        Image::from_encoded_channels((w, h), encoding, channels)
            .write()
            .non_parallel()
            .to_buffered(&mut out)
    } else {
        let channels = SpecificChannels::rgb(|p: Vec2<usize>| {
            let i = at(p);
            (lin(i, 0), lin(i, 1), lin(i, 2))
        });
        Image::from_encoded_channels((w, h), encoding, channels)
            .write()
            .non_parallel()
            .to_buffered(&mut out)
    };
    written.map_err(|e| e.to_string())?;
    Ok(out.into_inner())
}

/// One pixel's RGBE as POV-Ray's Radiance writer makes it: black below 1e-32, else the
/// mantissas `c·m·256/d` (truncated, `d` the largest channel and `m` its `frexp`
/// mantissa) and the exponent plus 128.
pub fn rgbe(c: Vec3) -> [u8; 4] {
    let d = c.x.max(c.y).max(c.z);
    if d <= 1.0e-32 {
        return [0; 4];
    }
    let (m, e) = frexp(d);
    let scale = (f64::from(m) * 256.0 / f64::from(d)) as f32;
    let byte = |x: f32| (x * scale).clamp(0.0, 255.0) as u8;
    [
        byte(c.x),
        byte(c.y),
        byte(c.z),
        (e as f32 + 128.0).clamp(0.0, 255.0) as u8,
    ]
}

/// `x = m·2^e` with `0.5 ≤ |m| < 1` for a positive finite normal or subnormal `x`.
fn frexp(x: f32) -> (f32, i32) {
    if x == 0.0 || !x.is_finite() {
        return (x, 0);
    }
    let bits = x.to_bits();
    let exp = ((bits >> 23) & 0xff) as i32;
    if exp == 0 {
        // Subnormal: scale into the normal range first.
        let (m, e) = frexp(x * 2f32.powi(64));
        return (m, e - 64);
    }
    let m = f32::from_bits((bits & 0x807f_ffff) | (126 << 23));
    (m, exp - 126)
}

/// The bytes of a Radiance HDR file as POV-Ray writes it: the `#?RADIANCE` header with
/// the software and `FORMAT=32-bit_rle_rgbe`, `-Y h +X w`, then each row as RGBE
/// ([`rgbe`]) of the linear colours ([`linear`]; with an alpha channel, composited on
/// black), run-length encoded channel by channel for widths 8 to 32767 and flat otherwise.
pub fn hdr_bytes(fb: &Framebuffer, gamma: GammaMode) -> Vec<u8> {
    let (w, h) = (fb.width as usize, fb.height as usize);
    let mut out = Vec::new();
    out.extend_from_slice(b"#?RADIANCE\n");
    out.extend_from_slice(format!("SOFTWARE=povrs {}\n", env!("CARGO_PKG_VERSION")).as_bytes());
    out.extend_from_slice(b"FORMAT=32-bit_rle_rgbe\n\n");
    out.extend_from_slice(format!("-Y {h} +X {w}\n").as_bytes());
    for row in fb.pixels.chunks(w.max(1)).take(h) {
        let line: Vec<[u8; 4]> = row
            .iter()
            .map(|c| {
                rgbe(Vec3::new(
                    linear(gamma, c.x),
                    linear(gamma, c.y),
                    linear(gamma, c.z),
                ))
            })
            .collect();
        if !(8..=0x7fff).contains(&w) {
            for p in &line {
                out.extend_from_slice(p);
            }
            continue;
        }
        out.extend_from_slice(&[2, 2, (w >> 8) as u8, (w & 255) as u8]);
        for k in 0..4 {
            let channel: Vec<u8> = line.iter().map(|p| p[k]).collect();
            rle_channel(&channel, &mut out);
        }
    }
    out
}

/// Shortest run POV-Ray's HDR writer encodes as a run.
const MIN_RUN: usize = 4;

/// One channel of an HDR scan line, run-length encoded as POV-Ray's writer does it:
/// runs of at least [`MIN_RUN`] equal bytes (up to 127) as `128 + n, byte`; before a run,
/// a short stretch of 2 or 3 equal bytes as a short run; the rest as literal stretches
/// of up to 128 bytes (`n, bytes…`).
fn rle_channel(s: &[u8], out: &mut Vec<u8>) {
    let w = s.len();
    let mut col = 0;
    let mut cnt = 1;
    while col < w {
        let mut beg = col;
        while beg < w {
            cnt = 1;
            while cnt < 127 && beg + cnt < w && s[beg + cnt] == s[beg] {
                cnt += 1;
            }
            if cnt >= MIN_RUN {
                break;
            }
            beg += cnt;
        }
        if beg - col > 1 && beg - col < MIN_RUN {
            let mut c2 = col + 1;
            loop {
                let equal = s[c2] == s[col];
                c2 += 1;
                if !equal {
                    break;
                }
                if c2 == beg {
                    out.push((128 + beg - col) as u8);
                    out.push(s[col]);
                    col = beg;
                    break;
                }
            }
        }
        while col < beg {
            let n = (beg - col).min(128);
            out.push(n as u8);
            out.extend_from_slice(&s[col..col + n]);
            col += n;
        }
        if cnt >= MIN_RUN {
            out.push((128 + cnt) as u8);
            out.push(s[beg]);
            col = beg + cnt;
        } else {
            cnt = 0;
        }
        if cnt == 0 {
            // No run found: everything up to the end was written literally.
            col = col.max(beg);
        }
    }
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
    fn unpremultiply_divides_by_alpha_and_keeps_bright_colours() {
        let (c, a) = unpremultiply(Vec3::new(0.2, 0.1, 0.0), 0.5);
        assert_eq!(a, 0.5);
        assert_eq!(c, Vec3::new(0.4, 0.2, 0.0));
        // Brighter (grey level 2) than its alpha (0.25): alpha raised to 1.
        let (c, a) = unpremultiply(Vec3::splat(2.0), 0.75);
        assert_eq!((c, a), (Vec3::splat(2.0), 1.0));
        // Fully transparent black stays black.
        let (c, a) = unpremultiply(Vec3::ZERO, 1.0);
        assert_eq!((c, a), (Vec3::ZERO, 0.0));
    }

    #[test]
    fn rgbe_truncates_mantissas_of_the_largest_channel() {
        assert_eq!(rgbe(Vec3::ZERO), [0; 4]);
        // 1.0 = 0.5·2^1: mantissas 128, exponent 129.
        assert_eq!(rgbe(Vec3::new(1.0, 0.5, 0.25)), [128, 64, 32, 129]);
        assert_eq!(rgbe(Vec3::new(0.3, 0.0, 0.0))[3], 127);
        assert_eq!(frexp(0.75), (0.75, 0));
        assert_eq!(frexp(6.0), (0.75, 3));
        assert_eq!(frexp(f32::MIN_POSITIVE / 4.0), (0.5, -127));
    }

    #[test]
    fn hdr_runs_and_literals() {
        let mut out = Vec::new();
        // A literal stretch, then a run of 5.
        rle_channel(&[1, 2, 3, 7, 7, 7, 7, 7], &mut out);
        assert_eq!(out, [3, 1, 2, 3, 133, 7]);
        out.clear();
        // Two equal bytes before a run: a short run.
        rle_channel(&[4, 4, 9, 9, 9, 9], &mut out);
        assert_eq!(out, [130, 4, 132, 9]);
        out.clear();
        rle_channel(&[5; 200], &mut out);
        assert_eq!(out, [255, 5, 201, 5]);
        let fb = Framebuffer {
            width: 2,
            height: 1,
            pixels: vec![Vec3::ONE, Vec3::ZERO],
            transmit: Vec::new(),
        };
        let bytes = hdr_bytes(&fb, GammaMode::Legacy);
        assert!(bytes.starts_with(b"#?RADIANCE\n"));
        // Narrower than 8 pixels: flat RGBE.
        assert!(bytes.ends_with(b"-Y 1 +X 2\n\x80\x80\x80\x81\0\0\0\0"));
    }

    #[test]
    fn formats_name_their_files_and_bits() {
        let f = |kind, bits| OutputFormat {
            kind,
            bits,
            alpha: true,
        };
        assert_eq!(f(FileKind::Exr, 8).extension(), "exr");
        assert_eq!(f(FileKind::Hdr, 16).extension(), "hdr");
        assert_eq!(f(FileKind::Hdr, 16).written_bits(), 8);
        assert!(f(FileKind::Hdr, 8).ignored_alpha().is_some());
        assert!(f(FileKind::Ppm, 8).ignored_alpha().is_some());
        assert!(f(FileKind::Targa, 8).ignored_alpha().is_none());
    }

    #[test]
    fn alpha_png_is_rgba() {
        let fb = Framebuffer {
            width: 2,
            height: 1,
            pixels: vec![Vec3::new(0.5, 0.25, 0.0), Vec3::ZERO],
            transmit: vec![0.5, 1.0],
        };
        let format = OutputFormat {
            alpha: true,
            ..Default::default()
        };
        let bytes = file_bytes(&fb, GammaMode::Legacy, format).unwrap();
        let img = image::load_from_memory(&bytes).unwrap().to_rgba8();
        assert_eq!(img.as_raw(), &[255, 128, 0, 128, 0, 0, 0, 0]);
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
