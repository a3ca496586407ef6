//! Render options (size, anti-aliasing, threads, search paths), with POV-Ray's defaults.

use std::path::PathBuf;

/// Anti-aliasing method 1 settings (`+A<threshold> +R<depth> +J<amount> +AG<gamma>`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AntialiasOptions {
    /// Colour difference that triggers supersampling (`+A0.3`).
    pub threshold: f64,
    /// Sub-samples per axis (`+R3`, clamped to 1..=9).
    pub depth: u32,
    /// Jitter amount (`+J1.0`), `None` for `-J`.
    pub jitter: Option<f64>,
    /// Gamma applied before comparing colours (`+AG2.5`).
    pub gamma: f64,
}

impl Default for AntialiasOptions {
    /// POV-Ray 3.7's defaults: threshold 0.3, depth 3, jitter 1, gamma 2.5.
    fn default() -> Self {
        AntialiasOptions {
            threshold: 0.3,
            depth: 3,
            jitter: Some(1.0),
            gamma: 2.5,
        }
    }
}

/// How meshes are shaded.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Shading {
    /// As POV-Ray: face normals for flat triangles, interpolated normals for smooth ones.
    #[default]
    Pov,
    /// Gouraud (a povrs extension): vertices lit once, colours interpolated.
    Gouraud,
}

/// Everything about a render that is not in the scene file.
#[derive(Debug, Clone, PartialEq)]
pub struct RenderOptions {
    /// Image width in pixels (`+W`).
    pub width: u32,
    /// Image height in pixels (`+H`).
    pub height: u32,
    /// Anti-aliasing, `None` for `-A`.
    pub antialias: Option<AntialiasOptions>,
    /// Worker threads (`+WT`); `None` uses every core.
    pub threads: Option<usize>,
    /// Extra folders searched for included and image files (`+L`).
    pub library_paths: Vec<PathBuf>,
    /// Mesh shading mode (`--shading`).
    pub shading: Shading,
    /// Largest image accepted, in pixels (`--max-pixels`).
    pub max_pixels: u64,
    /// Largest scene file read into memory, in bytes (`--max-file-size`).
    pub max_file_bytes: u64,
    /// Most runs of one `#while`/`#for` loop (`--max-loop-iterations`).
    pub max_loop_iterations: u64,
    /// Whether `#debug` text goes to standard error while the scene is parsed.
    pub echo_debug: bool,
    /// Whether include files are also looked for where POV-Ray's `povray.ini` and
    /// installation put them (after the scene's folder and the library paths).
    pub system_includes: bool,
    /// Which files a scene may read and write (POV-Ray's `povray.conf` rules; the
    /// default is Debian's shipped file, the command line reads the installed ones).
    pub file_access: crate::file_access::FileAccess,
    /// A shard (`--shard`): only its band of rows is rendered, the rest left black, and
    /// only the band is written, with what `povrs merge` checks.
    pub shard: Option<crate::render::shard::Band>,
    /// A partial render (`+SR +ER +SC +EC`, `--rows`, `--columns`): only this rectangle
    /// is rendered, in its own render blocks, and the rest of the full-size image is left
    /// black, as POV-Ray 3.7 writes it. `None` renders the whole image.
    pub region: Option<crate::render::region::Region>,
    /// The image file's format (`+F`, `--format`).
    pub output_format: crate::image_out::OutputFormat,
    /// Floats declared before the scene is read (POV-Ray's `Declare=NAME=VALUE`).
    pub declares: Vec<(String, f64)>,
    /// The clock and frame values the scene's parse sees (an animation's frame, or `+K`).
    pub frame: crate::animation::FrameClock,
}

impl Default for RenderOptions {
    /// 800×600 without anti-aliasing, as POV-Ray with Debian's stock `povray.ini`.
    fn default() -> Self {
        RenderOptions {
            width: 800,
            height: 600,
            antialias: None,
            threads: None,
            library_paths: Vec::new(),
            shading: Shading::Pov,
            max_pixels: MAX_PIXELS,
            max_file_bytes: MAX_FILE_BYTES,
            max_loop_iterations: crate::sdl::parser::DEFAULT_MAX_LOOP_ITERATIONS,
            echo_debug: false,
            system_includes: true,
            file_access: crate::file_access::FileAccess::default(),
            shard: None,
            region: None,
            output_format: Default::default(),
            declares: Vec::new(),
            frame: crate::animation::FrameClock::default(),
        }
    }
}

/// Reads `NAME=VALUE` of POV-Ray's `Declare` option: an identifier (a letter or `_`, then
/// letters, digits and `_`) and a float.
pub fn parse_declare(text: &str) -> Result<(String, f64), String> {
    let (name, value) = text
        .split_once('=')
        .ok_or_else(|| format!("`{text}`: expected NAME=VALUE"))?;
    let name = name.trim();
    let mut chars = name.chars();
    let identifier = chars
        .next()
        .is_some_and(|c| c.is_ascii_alphabetic() || c == '_')
        && chars.all(|c| c.is_ascii_alphanumeric() || c == '_');
    if !identifier {
        return Err(format!("`{text}`: `{name}` is not an identifier"));
    }
    let x: f64 = value
        .trim()
        .parse()
        .ok()
        .filter(|x: &f64| x.is_finite())
        .ok_or_else(|| format!("`{text}`: `{}` is not a float", value.trim()))?;
    Ok((name.to_string(), x))
}

/// Default largest image, in pixels (16384 × 16384); `--max-pixels` changes it.
pub const MAX_PIXELS: u64 = 1 << 28;

/// Default largest scene file, in bytes (1 GiB); `--max-file-size` changes it.
pub const MAX_FILE_BYTES: u64 = 1 << 30;

impl RenderOptions {
    /// The pixels rendered: the [`region`](Self::region)'s rectangle, or the whole image;
    /// an error when the region does not fit the image.
    pub fn area(&self) -> Result<crate::render::region::Area, crate::Error> {
        match &self.region {
            None => Ok(crate::render::region::Area::whole(self.width, self.height)),
            Some(r) => r
                .area(self.width, self.height)
                .map_err(|e| crate::Error::Options(format!("partial render: {e}"))),
        }
    }

    /// Checks that the options describe a renderable image.
    pub fn validate(&self) -> Result<(), crate::Error> {
        if self.width == 0 || self.height == 0 {
            return Err(crate::Error::Options(format!(
                "image size {}x{} is empty: width and height must be at least 1",
                self.width, self.height
            )));
        }
        let pixels = self.width as u64 * self.height as u64;
        if pixels > self.max_pixels {
            return Err(crate::Error::Options(format!(
                "image size {}x{} is {pixels} pixels, more than the limit of {} (--max-pixels)",
                self.width, self.height, self.max_pixels
            )));
        }
        if self.shard.is_some() && self.output_format != Default::default() {
            return Err(crate::Error::Options(
                "a shard is written as an 8-bit RGB PNG part for `povrs merge`: leave the output \
                 format and the alpha channel (--alpha) out of a --shard render"
                    .into(),
            ));
        }
        if let Some(region) = &self.region {
            self.area()?;
            if self.shard.is_some() && !region.is_whole() {
                return Err(crate::Error::Options(
                    "a shard is a band of the whole image's render blocks and a partial \
                     render has blocks of its own: use --shard or --rows/--columns \
                     (+SR +ER +SC +EC), not both"
                        .into(),
                ));
            }
        }
        if let Some(aa) = &self.antialias {
            if aa.threshold.is_nan() || aa.threshold < 0.0 {
                return Err(crate::Error::Options(format!(
                    "anti-aliasing threshold must be 0 or more, found {}",
                    aa.threshold
                )));
            }
            if !(1..=9).contains(&aa.depth) {
                return Err(crate::Error::Options(format!(
                    "anti-aliasing depth must be 1 to 9, found {}",
                    aa.depth
                )));
            }
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::parse_declare;

    #[test]
    fn declares_are_an_identifier_and_a_float() {
        assert_eq!(parse_declare("Size=0.5"), Ok(("Size".into(), 0.5)));
        assert_eq!(parse_declare(" _n2 = -3e2 "), Ok(("_n2".into(), -300.0)));
        for bad in ["Size", "2x=1", "a b=1", "=1", "A=", "A=x", "A=inf", "A=1=2"] {
            assert!(parse_declare(bad).is_err(), "{bad}");
        }
    }
}
