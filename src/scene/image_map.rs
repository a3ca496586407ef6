//! `image_map`: an image wrapped onto space with POV-Ray 3.7's map types (planar,
//! spherical, cylindrical, torus), its texel wrapping, nearest, bilinear and
//! normalised-distance interpolation, `once`, and its decoding of file values to working
//! colours.

use std::f64::consts::PI;

use glam::DVec3;

use super::colour::Colour;
use super::settings::{GammaMode, WorkingGamma, srgb_decode, srgb_encode};

/// How the pattern point is mapped to the image (`map_type`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum MapType {
    /// 0: the unit square of the x-y plane, projected along z, repeated.
    #[default]
    Planar,
    /// 1: around the origin; u around y from +x towards +z, v from the −y to the +y pole.
    Spherical,
    /// 2: around the y axis; u as spherical, v = y over [0, 1].
    Cylindrical,
    /// 5: around a torus of major radius 1 about y.
    Torus,
}

/// Texel interpolation (`interpolate`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Interpolation {
    /// None: the nearest texel.
    #[default]
    Nearest,
    /// 2: bilinear.
    Bilinear,
    /// 4: weights inversely proportional to the squared distance to the four texels.
    NormalisedDistance,
}

/// How file values become working colours.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum FileGamma {
    /// Values are used as they are.
    None,
    /// The file is sRGB encoded.
    Srgb,
    /// The file is encoded with this gamma (PNG `gAMA`): linear = v^(1/γ).
    Power(f64),
    /// `gamma G` written after the file name: linear = v^G (`GetByDecodingGamma`).
    Decode(f64),
}

/// Which decoding applies to an image file in a scene's gamma mode (POV-Ray 3.7):
/// legacy scenes never decode; in 3.7 mode PNG, GIF, JPEG and TGA are sRGB unless a PNG
/// `gAMA` chunk says otherwise; with `assumed_gamma` before 3.7 only PNG gamma chunks
/// decode. PPM/PGM is never decoded.
pub fn file_gamma(
    mode: GammaMode,
    format: &str,
    png_srgb: bool,
    png_gama: Option<f64>,
) -> FileGamma {
    if format == "ppm" || format == "pgm" {
        return FileGamma::None;
    }
    let chunk = if png_srgb {
        Some(FileGamma::Srgb)
    } else {
        png_gama.map(FileGamma::Power)
    };
    match mode {
        GammaMode::Legacy => FileGamma::None,
        GammaMode::Assumed36(_) => chunk.unwrap_or(FileGamma::None),
        GammaMode::Assumed37(_) => chunk.unwrap_or(FileGamma::Srgb),
    }
}

/// File value (0..1) → working value: decode to linear light, then encode with the
/// working gamma.
pub fn decode_texel(v: f32, file: FileGamma, mode: GammaMode) -> f32 {
    let linear = match file {
        FileGamma::None => return v,
        FileGamma::Srgb => srgb_decode(v),
        FileGamma::Power(g) => v.max(0.0).powf((1.0 / g) as f32),
        FileGamma::Decode(g) => v.max(0.0).powf(g as f32),
    };
    match mode {
        GammaMode::Legacy => linear,
        GammaMode::Assumed36(w) | GammaMode::Assumed37(w) => match w {
            WorkingGamma::Power(g) if (g - 1.0).abs() <= 0.01 => linear,
            WorkingGamma::Power(g) => linear.max(0.0).powf((1.0 / g) as f32),
            WorkingGamma::Srgb => srgb_encode(linear),
        },
    }
}

/// A decoded image and how it is mapped.
#[derive(Debug, Clone, PartialEq)]
pub struct ImageMap {
    /// Width in texels.
    pub width: usize,
    /// Height in texels.
    pub height: usize,
    /// Texels in working space, top row first.
    pub texels: Vec<Colour>,
    /// `map_type`.
    pub map_type: MapType,
    /// `interpolate`.
    pub interpolation: Interpolation,
    /// `once`: no repetition; outside the image the surface is fully transparent.
    pub once: bool,
    /// True when no texel lets light through and `once` cannot leave holes (computed once:
    /// shadow rays ask for every object they meet).
    pub opaque: bool,
    /// The palette index of every texel (top row first) of an image POV-Ray keeps as a
    /// palette (GIF, palette PNG); empty for the others.
    pub indices: Vec<u16>,
    /// The number of colours in the palette (0 without one).
    pub palette_len: usize,
    /// True when the file has an alpha channel (POV-Ray's `HasTransparency`).
    pub has_alpha: bool,
    /// `repeat <u, v>`: how many times the image fits in the unit square (default 1, 1);
    /// the mappings scale by `width·u`, `height·v` instead of the texel counts.
    pub repeat: (f64, f64),
    /// `offset <u, v>` in texels, as POV-Ray keeps it: `(−u·width, −v·height)`.
    pub offset: (f64, f64),
}

/// Angle around y from +x towards +z as a fraction of a turn (0 at the poles and for z = 0,
/// x > 0; 0.5 for z = 0, x ≤ 0).
fn around_y(x: f64, z: f64) -> f64 {
    let r = (x * x + z * z).sqrt();
    let theta = if r == 0.0 {
        0.0
    } else if z == 0.0 {
        if x > 0.0 { 0.0 } else { PI }
    } else {
        let t = (x / r).clamp(-1.0, 1.0).acos();
        if z < 0.0 { 2.0 * PI - t } else { t }
    };
    theta / (2.0 * PI)
}

/// `fmod(a, m)` made non-negative (exactly `m` becomes 0).
fn wrap(a: f64, m: f64) -> f64 {
    let mut r = a % m;
    if r < 0.0 {
        r += m;
    }
    if r >= m { 0.0 } else { r }
}

impl ImageMap {
    /// Sets the filter (or with `transmit` the transmit) of palette entry `index` on
    /// every texel that has it (`filter N, F` / `transmit N, T`, POV-Ray's
    /// `SetRGBFTIndexedValue`); an error, as POV-Ray's, without a palette or out of it.
    pub fn set_palette_channel(
        &mut self,
        transmit: bool,
        index: i64,
        value: f32,
    ) -> Result<(), String> {
        let word = if transmit { "transmit" } else { "filter" };
        if self.indices.is_empty() {
            return Err(format!(
                "`{word} N, V` needs an image with a palette (a GIF or palette PNG): this \
                 one has none (POV-Ray: \"'{word}' cannot be used with non color-mapped image\")"
            ));
        }
        if index < 0 || index as usize >= self.palette_len {
            return Err(format!(
                "{} color register value out of range: {index} is not in the palette's \
                 0 to {}",
                word.to_uppercase(),
                self.palette_len as i64 - 1
            ));
        }
        for (t, &i) in self.texels.iter_mut().zip(&self.indices) {
            if i as i64 == index {
                if transmit {
                    t.transmit = value;
                } else {
                    t.filter = value;
                }
            }
        }
        self.opaque = !self.once && self.texels.iter().all(|t| t.is_opaque());
        Ok(())
    }

    /// Continuous texel coordinates `(U, V)` of pattern point `p` (V = 0 at the bottom), or
    /// `None` where `once` leaves the surface uncoloured.
    ///
    /// planar `U = fmod(x·w, w)`, `V = fmod(y·h, h)`; spherical `U = θ/2π·w`,
    /// `V = (0.5 + asin(ŷ)/π)·h`; cylindrical `U` as spherical, `V = fmod(y·h, h)`;
    /// torus `U` as spherical, `V = ψ/2π·h` with `ρ = √(x²+z²) − 1`,
    /// `ψ = acos(−ρ/√(ρ²+y²))`, `2π − ψ` for `y > 0`.
    ///
    /// `w` and `h` are the texel counts times `repeat` (`image->width`, `image->height`).
    pub fn uv(&self, p: DVec3) -> Option<(f64, f64)> {
        let w = self.width as f64 * self.repeat.0;
        let h = self.height as f64 * self.repeat.1;
        let outside = |c: f64| !(0.0..=1.0).contains(&c);
        match self.map_type {
            MapType::Planar => {
                if self.once && (outside(p.x) || outside(p.y)) {
                    return None;
                }
                Some(((p.x * w) % w, (p.y * h) % h))
            }
            MapType::Spherical => {
                let len = p.length();
                if len == 0.0 {
                    return Some((0.0, 0.5 * h));
                }
                let phi = 0.5 + (p.y / len).clamp(-1.0, 1.0).asin() / PI;
                Some((around_y(p.x, p.z) * w, phi * h))
            }
            MapType::Cylindrical => {
                if self.once && outside(p.y) {
                    return None;
                }
                Some((around_y(p.x, p.z) * w, (p.y * h) % h))
            }
            MapType::Torus => {
                let rho = (p.x * p.x + p.z * p.z).sqrt() - 1.0;
                let len = (rho * rho + p.y * p.y).sqrt();
                let mut psi = if len == 0.0 {
                    0.0
                } else {
                    (-rho / len).clamp(-1.0, 1.0).acos()
                };
                if p.y > 0.0 {
                    psi = 2.0 * PI - psi;
                }
                Some((around_y(p.x, p.z) * w, psi / (2.0 * PI) * h))
            }
        }
    }

    fn texel(&self, col: i64, row: i64) -> Colour {
        let (w, h) = (self.width as i64, self.height as i64);
        let (c, r) = if self.once {
            (col.clamp(0, w - 1), row.clamp(0, h - 1))
        } else {
            (col.rem_euclid(w), row.rem_euclid(h))
        };
        self.texels[(r * w + c) as usize]
    }

    /// The texel-space point of pattern point `p` (`map_pos` in imageutil.cpp):
    /// `X = wrap(U + (offset_u + 1e-10), w)`, `Y = wrap(−(V + (offset_v + 1e-10)), h)`
    /// (rows run downwards), or `None` where `once` leaves no image.
    pub fn map_pos(&self, p: DVec3) -> Option<(f64, f64)> {
        let (u, v) = self.uv(p)?;
        let (w, h) = (self.width as f64, self.height as f64);
        let (u, v) = (u + (self.offset.0 + 1e-10), v + (self.offset.1 + 1e-10));
        if self.once && (u >= w || v >= h || u < 0.0 || v < 0.0) {
            return None;
        }
        Some((wrap(u, w), wrap(-v, h)))
    }

    /// The colour at pattern point `p` ([`ImageMap::map_pos`], then
    /// [`ImageMap::colour_at_texel`]); where `once` leaves no image, white with transmit 1.
    pub fn colour_at(&self, p: DVec3) -> Colour {
        const NONE: Colour = Colour {
            rgb: glam::Vec3::ONE,
            filter: 0.0,
            transmit: 1.0,
        };
        match self.map_pos(p) {
            Some((x, y)) => self.colour_at_texel(x, y),
            None => NONE,
        }
    }

    /// The weights of the four texels around `(x + 0.5, y + 0.5)` for the interpolation,
    /// with the texel of the first (`Interp`: the others are one column and/or row back).
    fn corners(&self, x: f64, y: f64) -> ([f64; 4], i64, i64) {
        let (x, y) = (x + 0.5, y + 0.5);
        let (ix, iy) = (x as i64, y as i64);
        let (p, q) = (x - ix as f64, y - iy as f64);
        let weights = match self.interpolation {
            Interpolation::Bilinear => [p * q, (1.0 - p) * q, p * (1.0 - q), (1.0 - p) * (1.0 - q)],
            _ => {
                let inv = |a: f64, b: f64| {
                    let d = a * a + b * b;
                    if d == 0.0 { 1e20 } else { 1.0 / d }
                };
                let ws = [
                    inv(1.0 - p, 1.0 - q),
                    inv(p, 1.0 - q),
                    inv(1.0 - p, q),
                    inv(p, q),
                ];
                let s = ws[0] + ws[1] + ws[2] + ws[3];
                [ws[0] / s, ws[1] / s, ws[2] / s, ws[3] / s]
            }
        };
        (weights, ix, iy)
    }

    /// The colour at texel-space point `(x, y)` (`image_colour_at`): nearest takes texel
    /// `(⌊x⌋, ⌊y⌋)`; the interpolations weigh the four texels around `(x + 0.5, y + 0.5)`.
    pub fn colour_at_texel(&self, x: f64, y: f64) -> Colour {
        if self.interpolation == Interpolation::Nearest {
            return self.texel(x as i64, y as i64);
        }
        let (weights, ix, iy) = self.corners(x, y);
        let corners = [(ix, iy), (ix - 1, iy), (ix, iy - 1), (ix - 1, iy - 1)];
        let mut acc = [0.0f64; 5];
        for (k, &(c, r)) in corners.iter().enumerate() {
            let t = self.texel(c, r);
            let ch = [
                t.rgb.x as f64,
                t.rgb.y as f64,
                t.rgb.z as f64,
                t.filter as f64,
                t.transmit as f64,
            ];
            for i in 0..5 {
                acc[i] += ch[i] * weights[k];
            }
        }
        Colour::from_channels(acc)
    }

    /// The palette index at texel-space point `(x, y)`, `None` for an image without a
    /// palette: the texel's index, or with interpolation the weighted sum of the four
    /// indices truncated (`Interp`).
    pub fn index_at_texel(&self, x: f64, y: f64) -> Option<f64> {
        if self.indices.is_empty() {
            return None;
        }
        let index = |col: i64, row: i64| {
            let (w, h) = (self.width as i64, self.height as i64);
            let (c, r) = if self.once {
                (col.clamp(0, w - 1), row.clamp(0, h - 1))
            } else {
                (col.rem_euclid(w), row.rem_euclid(h))
            };
            self.indices[(r * w + c) as usize] as f64
        };
        if self.interpolation == Interpolation::Nearest {
            return Some(index(x as i64, y as i64));
        }
        let (weights, ix, iy) = self.corners(x, y);
        let corners = [(ix, iy), (ix - 1, iy), (ix, iy - 1), (ix - 1, iy - 1)];
        let mut sum = 0.0;
        for (k, &(c, r)) in corners.iter().enumerate() {
            sum += index(c, r) * weights[k];
        }
        Some(sum.trunc())
    }

    /// True when no texel lets light through and `once` cannot leave holes.
    pub fn is_opaque(&self) -> bool {
        self.opaque
    }
}

/// Looks for `sRGB` and `gAMA` chunks before the image data of a PNG file: `(has sRGB,
/// gamma)`.
fn png_gamma_chunks(bytes: &[u8]) -> (bool, Option<f64>) {
    let mut pos = 8;
    let (mut srgb, mut gama) = (false, None);
    while pos + 8 <= bytes.len() {
        let len = u32::from_be_bytes([bytes[pos], bytes[pos + 1], bytes[pos + 2], bytes[pos + 3]])
            as usize;
        let kind = &bytes[pos + 4..pos + 8];
        let data = bytes.get(pos + 8..pos + 8 + len).unwrap_or(&[]);
        match kind {
            b"IDAT" | b"IEND" => break,
            b"sRGB" => srgb = true,
            b"gAMA" if data.len() == 4 => {
                let g = u32::from_be_bytes([data[0], data[1], data[2], data[3]]);
                if g > 0 {
                    gama = Some(g as f64 / 100_000.0);
                }
            }
            _ => {}
        }
        pos += 12 + len;
    }
    (srgb, gama)
}

/// Options of an `image_map` that shape the texels.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct ImageOptions {
    /// `map_type`.
    pub map_type: MapType,
    /// `interpolate`.
    pub interpolation: Interpolation,
    /// `once`.
    pub once: bool,
    /// `filter all F`.
    pub filter_all: Option<f32>,
    /// `transmit all T`.
    pub transmit_all: Option<f32>,
    /// `gamma G` after the file name: how the file is decoded, whatever it says.
    pub gamma: Option<FileGamma>,
    /// True for the images POV-Ray reads without gamma handling (`bump_map`,
    /// `image_pattern`): file values as they are, or only decoded by a `gamma` given.
    pub raw: bool,
}

/// Decodes an image file (`format` as the `image_map` keyword: gif, png, jpeg, tga, ppm,
/// pgm, sys) into working-space texels: `v/255` (or `v/65535` for 16-bit files), decoded
/// as [`file_gamma`] says, alpha becoming `transmit = 1 − alpha`; `filter all` and
/// `transmit all` then set those channels of every texel.
pub fn decode_image(
    bytes: &[u8],
    format: &str,
    mode: GammaMode,
    options: ImageOptions,
) -> Result<ImageMap, String> {
    use image::ImageFormat;
    let fmt = match format {
        "gif" => ImageFormat::Gif,
        "png" => ImageFormat::Png,
        "jpeg" => ImageFormat::Jpeg,
        "tga" => ImageFormat::Tga,
        "ppm" | "pgm" => ImageFormat::Pnm,
        _ => image::guess_format(bytes).map_err(|e| e.to_string())?,
    };
    let img = image::load_from_memory_with_format(bytes, fmt).map_err(|e| e.to_string())?;
    let (png_srgb, png_gama) = if fmt == ImageFormat::Png {
        png_gamma_chunks(bytes)
    } else {
        (false, None)
    };
    let kind = match fmt {
        ImageFormat::Pnm => "ppm",
        ImageFormat::Png => "png",
        _ => "other",
    };
    // `Parse_Image`: a `gamma` written overrides the file's; without gamma correction
    // the values are only decoded by that gamma, not encoded for the working gamma.
    let (fg, mode) = match (options.gamma, options.raw) {
        (Some(g), true) => (g, GammaMode::Legacy),
        (None, true) => (FileGamma::None, mode),
        (Some(g), false) => (g, mode),
        _ => (file_gamma(mode, kind, png_srgb, png_gama), mode),
    };
    let (w, h) = (img.width() as usize, img.height() as usize);
    if w == 0 || h == 0 {
        return Err("the image is empty".into());
    }
    let sixteen = img.color().bytes_per_pixel() / img.color().channel_count() > 1;
    let raw: Vec<[f32; 4]> = if sixteen {
        img.to_rgba16()
            .pixels()
            .map(|p| p.0.map(|v| v as f32 / 65535.0))
            .collect()
    } else {
        img.to_rgba8()
            .pixels()
            .map(|p| p.0.map(|v| v as f32 / 255.0))
            .collect()
    };
    // POV-Ray reads a grey PNG of up to 8 bits through a grey colour table into an 8-bit
    // grey image: each decoded level stored back as `(u8)(grey · 255)` of its weighted grey.
    let grey_table =
        fmt == ImageFormat::Png && !img.color().has_color() && !sixteen && !img.color().has_alpha();
    let (indices, palette_len) = palette_indices(bytes, fmt, w * h).unwrap_or_default();
    let indexed = !indices.is_empty();
    let texels = raw
        .iter()
        .map(|p| {
            let d = |v: f32| {
                let d = decode_texel(v, fg, mode);
                if grey_table {
                    ((d * 0.297 + d * 0.589 + d * 0.114) * 255.0) as u8 as f32 / 255.0
                } else {
                    d
                }
            };
            // `transmit all` replaces the transmit of a palette's colours
            // (`Parse_Image_Map`) but adds to that of the alpha channel of other images
            // (`image_colour_at`).
            let alpha = 1.0 - p[3];
            let transmit = match options.transmit_all {
                Some(t) if !indexed => (alpha as f64 + t as f64) as f32,
                Some(t) => t,
                None => alpha,
            };
            Colour {
                rgb: glam::Vec3::new(d(p[0]), d(p[1]), d(p[2])),
                filter: options.filter_all.unwrap_or(0.0),
                transmit,
            }
        })
        .collect::<Vec<Colour>>();
    Ok(ImageMap {
        indices,
        palette_len,
        has_alpha: img.color().has_alpha(),
        width: w,
        height: h,
        opaque: !options.once && texels.iter().all(|t| t.is_opaque()),
        texels,
        map_type: options.map_type,
        interpolation: options.interpolation,
        once: options.once,
        repeat: (1.0, 1.0),
        offset: (0.0, 0.0),
    })
}

/// The palette index of every pixel (top row first) of a GIF's first image, with its
/// width, its height and the number of colours of its palette (the frame's own, else the
/// global one).
pub fn gif_indices(bytes: &[u8]) -> Result<(Vec<u8>, usize, usize, usize), String> {
    let mut options = gif::DecodeOptions::new();
    options.set_color_output(gif::ColorOutput::Indexed);
    let mut decoder = options
        .read_info(std::io::Cursor::new(bytes))
        .map_err(|e| e.to_string())?;
    let global = decoder.global_palette().map_or(0, |p| p.len() / 3);
    let frame = decoder
        .read_next_frame()
        .map_err(|e| e.to_string())?
        .ok_or("the file has no image")?;
    let size = frame.palette.as_ref().map_or(global, |p| p.len() / 3);
    let (w, h) = (frame.width as usize, frame.height as usize);
    Ok((frame.buffer.to_vec(), w, h, size))
}

/// The palette index of every pixel (top row first) of the images POV-Ray keeps as a
/// palette, GIF and palette PNG, with the palette's size; `None` for the others.
fn palette_indices(
    bytes: &[u8],
    fmt: image::ImageFormat,
    count: usize,
) -> Option<(Vec<u16>, usize)> {
    match fmt {
        image::ImageFormat::Gif => {
            let (indices, _, _, size) = gif_indices(bytes).ok()?;
            let v: Vec<u16> = indices.into_iter().map(u16::from).collect();
            (v.len() == count).then_some((v, size))
        }
        image::ImageFormat::Png => {
            let mut decoder = png::Decoder::new(std::io::Cursor::new(bytes));
            decoder.set_transformations(png::Transformations::IDENTITY);
            let mut reader = decoder.read_info().ok()?;
            let mut buf = vec![0; reader.output_buffer_size()?];
            let size = reader.info().palette.as_ref().map_or(0, |p| p.len() / 3);
            let info = reader.next_frame(&mut buf).ok()?;
            let bits = info.bit_depth as usize;
            if info.color_type != png::ColorType::Indexed {
                return None;
            }
            let (w, h) = (info.width as usize, info.height as usize);
            let per = 8 / bits;
            let mut v = Vec::with_capacity(w * h);
            for y in 0..h {
                let row = &buf[y * info.line_size..(y + 1) * info.line_size];
                for x in 0..w {
                    let byte = row[x / per];
                    let shift = 8 - bits * (x % per + 1);
                    v.push(((byte >> shift) & ((1u16 << bits) - 1) as u8) as u16);
                }
            }
            (v.len() == count).then_some((v, size))
        }
        _ => None,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn map(map_type: MapType) -> ImageMap {
        ImageMap {
            width: 4,
            height: 2,
            texels: (0..8).map(|i| Colour::rgb(i as f32, 0.0, 0.0)).collect(),
            map_type,
            interpolation: Interpolation::Nearest,
            once: false,
            opaque: true,
            indices: Vec::new(),
            palette_len: 0,
            has_alpha: false,
            repeat: (1.0, 1.0),
            offset: (0.0, 0.0),
        }
    }

    fn close(a: (f64, f64), b: (f64, f64)) -> bool {
        (a.0 - b.0).abs() < 1e-9 && (a.1 - b.1).abs() < 1e-9
    }

    #[test]
    fn planar_uv_and_texels() {
        let m = map(MapType::Planar);
        assert!(close(m.uv(DVec3::new(0.3, 0.6, 5.0)).unwrap(), (1.2, 1.2)));
        // y = 0.75 is the top row, y = 0.25 the bottom row.
        assert_eq!(m.colour_at(DVec3::new(0.1, 0.75, 0.0)).rgb.x, 0.0);
        assert_eq!(m.colour_at(DVec3::new(0.9, 0.25, 0.0)).rgb.x, 7.0);
        // Repeats.
        assert_eq!(m.colour_at(DVec3::new(1.1, 1.75, 0.0)).rgb.x, 0.0);
        let mut once = map(MapType::Planar);
        once.once = true;
        assert_eq!(once.colour_at(DVec3::new(1.1, 0.5, 0.0)).transmit, 1.0);
    }

    #[test]
    fn spherical_uv() {
        let m = map(MapType::Spherical);
        // Facing the default camera (−z): u = 0.75, equator.
        assert!(close(m.uv(DVec3::new(0.0, 0.0, -1.0)).unwrap(), (3.0, 1.0)));
        assert!(close(m.uv(DVec3::new(1.0, 0.0, 0.0)).unwrap(), (0.0, 1.0)));
        assert!(close(m.uv(DVec3::new(0.0, 0.0, 1.0)).unwrap(), (1.0, 1.0)));
        assert!(close(m.uv(DVec3::new(-1.0, 0.0, 0.0)).unwrap(), (2.0, 1.0)));
        assert!(close(m.uv(DVec3::new(0.0, 1.0, 0.0)).unwrap(), (0.0, 2.0)));
    }

    #[test]
    fn cylindrical_and_torus_uv() {
        let c = map(MapType::Cylindrical);
        assert!(close(
            c.uv(DVec3::new(0.0, 0.25, -2.0)).unwrap(),
            (3.0, 0.5)
        ));
        let t = map(MapType::Torus);
        // Inner equator v = 0, outer 0.5, bottom 0.25, top 0.75.
        assert!(close(t.uv(DVec3::new(0.5, 0.0, 0.0)).unwrap(), (0.0, 0.0)));
        assert!(close(t.uv(DVec3::new(1.5, 0.0, 0.0)).unwrap(), (0.0, 1.0)));
        assert!(close(t.uv(DVec3::new(1.0, -0.5, 0.0)).unwrap(), (0.0, 0.5)));
        assert!(close(t.uv(DVec3::new(1.0, 0.5, 0.0)).unwrap(), (0.0, 1.5)));
    }

    #[test]
    fn bilinear_blends_neighbours() {
        let mut m = map(MapType::Planar);
        m.interpolation = Interpolation::Bilinear;
        // Between the centres of texels 0 and 1 of the top row.
        let c = m.colour_at(DVec3::new(0.25, 0.75, 0.0));
        assert!((c.rgb.x - 0.5).abs() < 1e-6);
    }

    #[test]
    fn file_decoding_per_gamma_mode() {
        let a37 = GammaMode::Assumed37(WorkingGamma::Power(1.0));
        let a36 = GammaMode::Assumed36(WorkingGamma::Power(1.0));
        assert_eq!(
            file_gamma(GammaMode::Legacy, "png", true, None),
            FileGamma::None
        );
        assert_eq!(file_gamma(a37, "other", false, None), FileGamma::Srgb);
        assert_eq!(
            file_gamma(a37, "png", false, Some(0.45455)),
            FileGamma::Power(0.45455)
        );
        assert_eq!(file_gamma(a37, "ppm", false, None), FileGamma::None);
        assert_eq!(file_gamma(a36, "other", false, None), FileGamma::None);
        assert_eq!(file_gamma(a36, "png", true, Some(0.45455)), FileGamma::Srgb);
        // 0.5 in an sRGB file is 0.214 linear.
        let v = decode_texel(0.5, FileGamma::Srgb, a37);
        assert!((v - 0.214_041_14).abs() < 1e-6);
    }

    #[test]
    fn decodes_a_ppm_with_filter_and_transmit_all() {
        let mut bytes = b"P6\n2 1\n255\n".to_vec();
        bytes.extend_from_slice(&[255, 0, 51, 0, 128, 255]);
        let options = ImageOptions {
            filter_all: Some(0.25),
            transmit_all: Some(0.5),
            ..Default::default()
        };
        let m = decode_image(&bytes, "ppm", GammaMode::Legacy, options).unwrap();
        assert_eq!((m.width, m.height), (2, 1));
        assert_eq!(m.texels[0].rgb, glam::Vec3::new(1.0, 0.0, 0.2));
        assert_eq!(m.texels[1].rgb.y, 128.0 / 255.0);
        assert_eq!((m.texels[0].filter, m.texels[0].transmit), (0.25, 0.5));
        assert!(!m.is_opaque());
        assert!(decode_image(b"junk", "gif", GammaMode::Legacy, options).is_err());
    }
}
