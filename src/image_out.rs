//! Image output: gamma encoding, clipping and 8-bit quantisation as POV-Ray writes PNG
//! files, and writing through a temporary file so that no partial file is ever left.

use std::fs;
use std::io::{BufWriter, Write};
use std::path::{Path, PathBuf};
use std::sync::Mutex;

use image::RgbImage;

use crate::render::Framebuffer;
use crate::scene::GammaMode;

/// Quantises one encoded channel: `floor(clamp(x, 0, 1)·255 + 0.5)` (no dithering).
pub fn quantise(x: f32) -> u8 {
    (x.clamp(0.0, 1.0) * 255.0 + 0.5).floor() as u8
}

/// Converts working-space colours to 8-bit RGB as POV-Ray's PNG output: `Q(E(c))` per
/// channel, with `E` the gamma mode's output encoding.
pub fn encode(fb: &Framebuffer, gamma: GammaMode) -> RgbImage {
    let mut img = RgbImage::new(fb.width, fb.height);
    for (px, c) in img.pixels_mut().zip(&fb.pixels) {
        px.0 = [
            quantise(gamma.encode_output(c.x)),
            quantise(gamma.encode_output(c.y)),
            quantise(gamma.encode_output(c.z)),
        ];
    }
    img
}

/// Encodes `img` as PNG with the `sRGB` and `gAMA 0.45455` chunks POV-Ray writes.
pub fn png_bytes(img: &RgbImage) -> Result<Vec<u8>, png::EncodingError> {
    let mut out = Vec::new();
    {
        let mut enc = png::Encoder::new(&mut out, img.width(), img.height());
        // Quick compression: large renders spent a tenth of their time in deflate.
        enc.set_compression(png::Compression::Fast);
        enc.set_color(png::ColorType::Rgb);
        enc.set_depth(png::BitDepth::Eight);
        enc.set_source_srgb(png::SrgbRenderingIntent::Perceptual);
        enc.set_source_gamma(png::ScaledFloat::from_scaled(45455));
        let mut w = enc.write_header()?;
        w.write_image_data(img.as_raw())?;
        w.finish()?;
    }
    Ok(out)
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
