//! The suite's cache of POV-Ray renders and the keys that decide when one is stale.
//!
//! A render is stored under its key, a 64-bit FNV-1a hash of everything that can change
//! POV-Ray's image: the POV-Ray version banner, the render switches, the scene file, the
//! other files in its folder (which it may include or read: include files, images, data
//! files) and the files of the standard include folder. Changing any of them gives a new
//! key and so a new render; an old entry is simply never read again.
//!
//! Each entry is `<key>.png` (POV-Ray's image, byte for byte) and `<key>.txt`, a few
//! `name: value` lines with the outcome (see [`Record`]).

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

/// 64-bit FNV-1a, a small stable hash (the same value on every platform and Rust release,
/// unlike `std`'s hasher).
#[derive(Debug, Clone, Copy)]
pub struct Fnv(u64);

impl Default for Fnv {
    fn default() -> Self {
        Fnv::new()
    }
}

impl Fnv {
    /// A hasher in its initial state.
    pub fn new() -> Self {
        Fnv(0xcbf2_9ce4_8422_2325)
    }

    /// Adds bytes.
    pub fn write(&mut self, bytes: &[u8]) {
        for &b in bytes {
            self.0 ^= u64::from(b);
            self.0 = self.0.wrapping_mul(0x0000_0100_0000_01b3);
        }
    }

    /// Adds a field: its length, then its bytes, so that `("ab", "c")` and `("a", "bc")`
    /// differ.
    pub fn field(&mut self, bytes: &[u8]) {
        self.write(&(bytes.len() as u64).to_le_bytes());
        self.write(bytes);
    }

    /// The hash so far.
    pub fn finish(&self) -> u64 {
        self.0
    }
}

/// The digest of the regular files directly in `dir` (names and contents, in name order);
/// sub-folders are not read. Files that cannot be read count by name only.
pub fn folder_digest(dir: &Path) -> u64 {
    let mut files: BTreeMap<String, PathBuf> = BTreeMap::new();
    if let Ok(entries) = std::fs::read_dir(dir) {
        for e in entries.flatten() {
            if e.file_type().is_ok_and(|t| t.is_file()) {
                files.insert(e.file_name().to_string_lossy().into_owned(), e.path());
            }
        }
    }
    let mut h = Fnv::new();
    for (name, path) in files {
        h.field(name.as_bytes());
        match std::fs::read(&path) {
            Ok(bytes) => h.field(&bytes),
            Err(_) => h.field(b"(unreadable)"),
        }
    }
    h.finish()
}

/// The cache key of one POV-Ray render.
///
/// `banner` is POV-Ray's version line, `switches` the render switches that do not depend
/// on the machine (size, anti-aliasing), `name` the scene's file name (a scene can read
/// its own name, and two scenes of a folder may have the same text), `scene` the scene
/// file's contents, `folder` the [`folder_digest`] of the scene's folder and `include`
/// that of the standard include folder.
pub fn key(
    banner: &str,
    switches: &str,
    name: &str,
    scene: &[u8],
    folder: u64,
    include: u64,
) -> u64 {
    let mut h = Fnv::new();
    h.field(b"povrs suite cache 2");
    h.field(banner.as_bytes());
    h.field(switches.as_bytes());
    h.field(name.as_bytes());
    h.field(scene);
    h.write(&folder.to_le_bytes());
    h.write(&include.to_le_bytes());
    h.finish()
}

/// A key as the cache's file names and `povray.tsv` write it: 16 hex digits.
pub fn key_text(key: u64) -> String {
    format!("{key:016x}")
}

/// `png` without its date and text chunks (`tIME`, `tEXt`, `zTXt`, `iTXt`: POV-Ray writes
/// the render date there), the other chunks byte for byte, as `reference/render.sh` does,
/// so that two renders of a scene are the same bytes. An error if it is not a whole PNG.
pub fn strip_png_metadata(png: &[u8]) -> Result<Vec<u8>, String> {
    const SIGNATURE: &[u8] = b"\x89PNG\r\n\x1a\n";
    if !png.starts_with(SIGNATURE) {
        return Err("not a PNG file".into());
    }
    let mut out = SIGNATURE.to_vec();
    let mut pos = SIGNATURE.len();
    while pos + 12 <= png.len() {
        let length = u32::from_be_bytes([png[pos], png[pos + 1], png[pos + 2], png[pos + 3]]);
        let kind = &png[pos + 4..pos + 8];
        let end = pos + 12 + length as usize;
        if end > png.len() {
            return Err(format!("truncated chunk at byte {pos}"));
        }
        if !matches!(kind, b"tIME" | b"tEXt" | b"zTXt" | b"iTXt") {
            out.extend_from_slice(&png[pos..end]);
        }
        if kind == b"IEND" {
            return Ok(out);
        }
        pos = end;
    }
    Err("no IEND chunk".into())
}

/// How POV-Ray's render of a scene ended.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum PovrayStatus {
    /// It wrote an image.
    Rendered,
    /// It stopped with an error (or wrote no image).
    Failed,
    /// It ran out of time.
    Timeout,
}

impl PovrayStatus {
    /// The word used in files.
    pub fn as_str(self) -> &'static str {
        match self {
            PovrayStatus::Rendered => "rendered",
            PovrayStatus::Failed => "failed",
            PovrayStatus::Timeout => "timeout",
        }
    }

    /// The status named by [`PovrayStatus::as_str`].
    pub fn parse(s: &str) -> Option<PovrayStatus> {
        match s {
            "rendered" => Some(PovrayStatus::Rendered),
            "failed" => Some(PovrayStatus::Failed),
            "timeout" => Some(PovrayStatus::Timeout),
            _ => None,
        }
    }
}

/// The outcome of one POV-Ray render, as cached.
#[derive(Debug, Clone, PartialEq)]
pub struct Record {
    /// How it ended.
    pub status: PovrayStatus,
    /// Wall-clock seconds of the `povray` process.
    pub seconds: f64,
    /// The time limit it ran under, in seconds: a timeout is only final for limits up to
    /// this one.
    pub limit: f64,
    /// For a failure, POV-Ray's own words (one line); empty otherwise.
    pub message: String,
}

impl Record {
    /// The `<key>.txt` text.
    pub fn to_text(&self) -> String {
        format!(
            "status: {}\nseconds: {:.3}\nlimit: {}\nmessage: {}\n",
            self.status.as_str(),
            self.seconds,
            self.limit,
            self.message.replace(['\n', '\r'], " ")
        )
    }

    /// Reads [`Record::to_text`]'s text; `None` if it is not one.
    pub fn from_text(text: &str) -> Option<Record> {
        let mut fields = BTreeMap::new();
        for line in text.lines() {
            if let Some((k, v)) = line.split_once(": ") {
                fields.insert(k, v);
            } else if let Some(k) = line.strip_suffix(':') {
                fields.insert(k, "");
            }
        }
        Some(Record {
            status: PovrayStatus::parse(fields.get("status")?)?,
            seconds: fields.get("seconds")?.parse().ok()?,
            limit: fields.get("limit")?.parse().ok()?,
            message: fields.get("message").copied().unwrap_or("").to_string(),
        })
    }

    /// Whether this record answers a render under time limit `limit`: a finished render
    /// always does; a timeout only if it ran under at least that limit.
    pub fn answers(&self, limit: f64) -> bool {
        self.status != PovrayStatus::Timeout || self.limit >= limit
    }
}

/// The cache folder.
#[derive(Debug, Clone)]
pub struct Cache {
    /// Where the entries are.
    pub dir: PathBuf,
}

impl Cache {
    /// The default folder: `$XDG_CACHE_HOME/povrs/suite` when that is set, else
    /// `target/suite-cache` under the current folder.
    pub fn default_dir() -> PathBuf {
        match std::env::var_os("XDG_CACHE_HOME").filter(|v| !v.is_empty()) {
            Some(x) => PathBuf::from(x).join("povrs").join("suite"),
            None => PathBuf::from("target").join("suite-cache"),
        }
    }

    /// The image of entry `key`.
    pub fn image_path(&self, key: u64) -> PathBuf {
        self.dir.join(format!("{}.png", key_text(key)))
    }

    fn record_path(&self, key: u64) -> PathBuf {
        self.dir.join(format!("{}.txt", key_text(key)))
    }

    /// The entry for `key` if there is one that answers a render under `limit` seconds
    /// (a rendered entry whose image is missing does not).
    pub fn get(&self, key: u64, limit: f64) -> Option<Record> {
        let text = std::fs::read_to_string(self.record_path(key)).ok()?;
        let record = Record::from_text(&text)?;
        if !record.answers(limit) {
            return None;
        }
        if record.status == PovrayStatus::Rendered && !self.image_path(key).is_file() {
            return None;
        }
        Some(record)
    }

    /// Stores an entry: the image first (when there is one), then the record, each written
    /// to a temporary file and renamed, so a reader never sees half an entry.
    pub fn put(&self, key: u64, record: &Record, image: Option<&[u8]>) -> std::io::Result<()> {
        std::fs::create_dir_all(&self.dir)?;
        if let Some(bytes) = image {
            crate::image_out::write_atomic(&self.image_path(key), bytes)?;
        }
        crate::image_out::write_atomic(&self.record_path(key), record.to_text().as_bytes())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fnv_matches_the_published_values() {
        let hash = |s: &str| {
            let mut h = Fnv::new();
            h.write(s.as_bytes());
            h.finish()
        };
        assert_eq!(hash(""), 0xcbf2_9ce4_8422_2325);
        assert_eq!(hash("a"), 0xaf63_dc4c_8601_ec8c);
        assert_eq!(hash("foobar"), 0x8594_4171_f739_67e8);
    }

    #[test]
    fn every_input_of_the_key_counts() {
        let (v, w) = ("POV-Ray 3.7.0.10", "+W160 +H120 -A");
        let k = key(v, w, "a.pov", b"sphere{0,1}", 1, 2);
        assert_eq!(k, key(v, w, "a.pov", b"sphere{0,1}", 1, 2));
        assert_ne!(k, key("POV-Ray 3.7.0.9", w, "a.pov", b"sphere{0,1}", 1, 2));
        assert_ne!(k, key(v, "+W320 +H240 -A", "a.pov", b"sphere{0,1}", 1, 2));
        assert_ne!(k, key(v, w, "b.pov", b"sphere{0,1}", 1, 2));
        assert_ne!(k, key(v, w, "a.pov", b"sphere{0,2}", 1, 2));
        assert_ne!(k, key(v, w, "a.pov", b"sphere{0,1}", 3, 2));
        assert_ne!(k, key(v, w, "a.pov", b"sphere{0,1}", 1, 3));
        // Fields are delimited: moving a byte from one to the next changes the key.
        assert_ne!(key("ab", "c", "", b"", 0, 0), key("a", "bc", "", b"", 0, 0));
        assert_eq!(key_text(0xab), "00000000000000ab");
    }

    #[test]
    fn folder_digest_follows_names_and_contents() {
        let d = std::env::temp_dir().join(format!("povrs-digest-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&d);
        std::fs::create_dir_all(d.join("sub")).unwrap();
        std::fs::write(d.join("a.pov"), "sphere").unwrap();
        std::fs::write(d.join("b.inc"), "#declare A = 1;").unwrap();
        let first = folder_digest(&d);
        assert_eq!(first, folder_digest(&d));
        // Sub-folders are not read.
        std::fs::write(d.join("sub").join("c.inc"), "x").unwrap();
        assert_eq!(first, folder_digest(&d));
        std::fs::write(d.join("b.inc"), "#declare A = 2;").unwrap();
        let changed = folder_digest(&d);
        assert_ne!(first, changed);
        std::fs::rename(d.join("b.inc"), d.join("c.inc")).unwrap();
        assert_ne!(changed, folder_digest(&d));
        let _ = std::fs::remove_dir_all(&d);
    }

    #[test]
    fn records_round_trip_and_timeouts_answer_only_shorter_limits() {
        let r = Record {
            status: PovrayStatus::Failed,
            seconds: 0.54,
            limit: 120.0,
            message: "Parse Error: Cannot open file.\nmore".into(),
        };
        let back = Record::from_text(&r.to_text()).unwrap();
        assert_eq!(back.status, PovrayStatus::Failed);
        assert_eq!(back.message, "Parse Error: Cannot open file. more");
        assert!(back.answers(1000.0));
        let t = Record {
            status: PovrayStatus::Timeout,
            message: String::new(),
            ..r
        };
        let t = Record::from_text(&t.to_text()).unwrap();
        assert_eq!(t.message, "");
        assert!(t.answers(60.0) && t.answers(120.0));
        assert!(!t.answers(300.0), "a longer limit renders again");
        assert_eq!(Record::from_text("status: nonsense\n"), None);
    }

    #[test]
    fn png_dates_and_texts_are_stripped() {
        let chunk = |kind: &[u8], data: &[u8]| {
            let mut c = (data.len() as u32).to_be_bytes().to_vec();
            c.extend_from_slice(kind);
            c.extend_from_slice(data);
            c.extend_from_slice(&[1, 2, 3, 4]);
            c
        };
        let sig = b"\x89PNG\r\n\x1a\n".to_vec();
        let ihdr = chunk(b"IHDR", &[0; 13]);
        let idat = chunk(b"IDAT", b"pixels");
        let iend = chunk(b"IEND", b"");
        let full = [
            sig.clone(),
            ihdr.clone(),
            chunk(b"tIME", &[7; 7]),
            chunk(b"tEXt", b"Comment\0Render Date: 2026"),
            idat.clone(),
            chunk(b"zTXt", b"x"),
            iend.clone(),
        ]
        .concat();
        let want = [sig.clone(), ihdr.clone(), idat.clone(), iend.clone()].concat();
        assert_eq!(strip_png_metadata(&full).unwrap(), want);
        assert_eq!(strip_png_metadata(&want).unwrap(), want, "idempotent");
        assert!(strip_png_metadata(b"GIF89a").is_err());
        assert!(strip_png_metadata(&[sig.clone(), ihdr.clone()].concat()).is_err());
        assert!(strip_png_metadata(&full[..full.len() - 3]).is_err());
        // A real PNG stays decodable.
        let mut bytes = Vec::new();
        image::RgbImage::new(3, 2)
            .write_to(
                &mut std::io::Cursor::new(&mut bytes),
                image::ImageFormat::Png,
            )
            .unwrap();
        let stripped = strip_png_metadata(&bytes).unwrap();
        assert_eq!(image::load_from_memory(&stripped).unwrap().width(), 3);
    }

    #[test]
    fn cache_entries_are_found_by_key() {
        let d = std::env::temp_dir().join(format!("povrs-cache-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&d);
        let cache = Cache { dir: d.clone() };
        let r = Record {
            status: PovrayStatus::Rendered,
            seconds: 1.0,
            limit: 120.0,
            message: String::new(),
        };
        assert!(cache.get(7, 120.0).is_none());
        cache.put(7, &r, Some(b"png bytes")).unwrap();
        assert_eq!(cache.get(7, 120.0), Some(r.clone()));
        assert!(cache.get(8, 120.0).is_none());
        // A rendered entry without its image is no entry.
        std::fs::remove_file(cache.image_path(7)).unwrap();
        assert!(cache.get(7, 120.0).is_none());
        let _ = std::fs::remove_dir_all(&d);
    }
}
