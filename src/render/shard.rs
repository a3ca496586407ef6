//! Shards: the K-th of N horizontal bands of an image, so that a render can be split
//! over the machines of an existing scheduler and joined again with `povrs merge`.
//!
//! A band is a run of whole rows of render blocks ([`super::BLOCK_SIZE`] pixels high):
//! every block of anti-aliasing method 1 samples its own frame of neighbours
//! ([`super::sampling::render_block_aa`]), so a block gives the same pixels whether the
//! rest of the image is rendered or not, and the bands of a merged image are the bytes of
//! a whole render. A scene that draws from POV-Ray's random sequence renders the blocks
//! above its band too (and drops them), as the sequence runs through the whole image.

/// The `k`-th (from 1) of `n` bands.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Shard {
    /// Which band, from 1 to `n`.
    pub k: u32,
    /// How many bands.
    pub n: u32,
}

impl Shard {
    /// Reads `K/N` (`auto/N` takes K from the scheduler, [`task_index`]).
    pub fn parse(text: &str) -> Result<Shard, String> {
        let bad = || format!("--shard `{text}`: expected K/N with 1 ≤ K ≤ N, or auto/N");
        let (k, n) = text.split_once('/').ok_or_else(bad)?;
        let n: u32 = n.trim().parse().map_err(|_| bad())?;
        let k: u32 = if k.trim().eq_ignore_ascii_case("auto") {
            task_index(&|v| std::env::var(v).ok())?
        } else {
            k.trim().parse().map_err(|_| bad())?
        };
        if n == 0 || k == 0 || k > n {
            return Err(format!(
                "--shard {k}/{n}: the band must be from 1 to the number of bands ({n})"
            ));
        }
        Ok(Shard { k, n })
    }

    /// The rows `top..bottom` of the band in an image `height` pixels high, or why the
    /// image cannot be cut in so many bands.
    pub fn rows(self, height: u32) -> Result<(u32, u32), String> {
        let size = super::BLOCK_SIZE;
        let block_rows = height.div_ceil(size);
        if self.n > block_rows {
            return Err(format!(
                "--shard {}/{}: an image {height} pixels high has {block_rows} rows of \
                 {size}-pixel render blocks, so it can be cut in at most {block_rows} bands",
                self.k, self.n
            ));
        }
        let cut = |i: u32| {
            ((u64::from(i) * u64::from(block_rows) / u64::from(self.n)) as u32 * size).min(height)
        };
        Ok((cut(self.k - 1), cut(self.k)))
    }
}

/// A shard of one render: its band of rows and the key of the scene and settings, which
/// every part of one image shares.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Band {
    /// Which band of how many.
    pub shard: Shard,
    /// First row of the band.
    pub top: u32,
    /// Row after the band.
    pub bottom: u32,
    /// [`key`] of the scene and the settings that shape the image.
    pub key: u64,
}

/// The PNG text keyword under which a part records its band.
pub const KEYWORD: &str = "povrs-shard";

impl Band {
    /// What a part records: `band K/N rows TOP-BOTTOM of WxH key HEX`.
    pub fn label(&self, width: u32, height: u32) -> String {
        format!(
            "band {}/{} rows {}-{} of {width}x{height} key {:016x}",
            self.shard.k, self.shard.n, self.top, self.bottom, self.key
        )
    }

    /// Reads [`Band::label`]: the band and the image size.
    pub fn from_label(text: &str) -> Option<(Band, u32, u32)> {
        let words: Vec<&str> = text.split_whitespace().collect();
        let ["band", kn, "rows", rows, "of", size, "key", key] = words[..] else {
            return None;
        };
        let (k, n) = kn.split_once('/')?;
        let (top, bottom) = rows.split_once('-')?;
        let (width, height) = size.split_once('x')?;
        Some((
            Band {
                shard: Shard {
                    k: k.parse().ok()?,
                    n: n.parse().ok()?,
                },
                top: top.parse().ok()?,
                bottom: bottom.parse().ok()?,
                key: u64::from_str_radix(key, 16).ok()?,
            },
            width.parse().ok()?,
            height.parse().ok()?,
        ))
    }
}

/// The key of a scene's text and the settings that shape its image (FNV-1a of both, with
/// povrs's version): parts with different keys are not parts of one image.
pub fn key(scene_text: &[u8], settings: &str) -> u64 {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    let version = env!("CARGO_PKG_VERSION").as_bytes();
    for b in version
        .iter()
        .chain(&[0])
        .chain(scene_text)
        .chain(&[0])
        .chain(settings.as_bytes())
    {
        h ^= u64::from(*b);
        h = h.wrapping_mul(0x0000_0100_0000_01b3);
    }
    h
}

/// K of `--shard auto/N`, from the scheduler's task index: a Slurm job array's
/// `SLURM_ARRAY_TASK_ID` (counted from `SLURM_ARRAY_TASK_MIN`), a Kubernetes Indexed
/// Job's `JOB_COMPLETION_INDEX` (from 0) or GNU parallel's `PARALLEL_SEQ` (from 1).
pub fn task_index(var: &dyn Fn(&str) -> Option<String>) -> Result<u32, String> {
    let num = |name: &str| -> Result<Option<i64>, String> {
        var(name)
            .map(|v| {
                v.trim()
                    .parse::<i64>()
                    .map_err(|_| format!("--shard auto: {name}=`{v}` is not a number"))
            })
            .transpose()
    };
    let index = if let Some(id) = num("SLURM_ARRAY_TASK_ID")? {
        id - num("SLURM_ARRAY_TASK_MIN")?.unwrap_or(1) + 1
    } else if let Some(i) = num("JOB_COMPLETION_INDEX")? {
        i + 1
    } else if let Some(s) = num("PARALLEL_SEQ")? {
        s
    } else {
        return Err(
            "--shard auto: none of SLURM_ARRAY_TASK_ID, JOB_COMPLETION_INDEX \
                    (Kubernetes Indexed Job) or PARALLEL_SEQ (GNU parallel) is set"
                .into(),
        );
    };
    u32::try_from(index)
        .ok()
        .filter(|&k| k > 0)
        .ok_or_else(|| format!("--shard auto: the task index gives band {index}"))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bands_cover_the_image_once_on_block_rows() {
        for height in [1u32, 31, 32, 33, 100, 256, 257, 1080] {
            let block_rows = height.div_ceil(32);
            for n in 1..=block_rows.min(9) {
                let mut next = 0;
                for k in 1..=n {
                    let (top, bottom) = Shard { k, n }.rows(height).unwrap();
                    assert_eq!(top, next, "{height} {k}/{n}");
                    assert!(bottom > top && (top % 32 == 0));
                    next = bottom;
                }
                assert_eq!(next, height);
            }
            assert!(
                Shard {
                    k: 1,
                    n: block_rows + 1
                }
                .rows(height)
                .is_err()
            );
        }
    }

    #[test]
    fn parse_and_scheduler_indices() {
        assert_eq!(Shard::parse("2/4"), Ok(Shard { k: 2, n: 4 }));
        for bad in ["0/4", "5/4", "1/0", "a/b", "3", "-1/4"] {
            assert!(Shard::parse(bad).is_err(), "{bad}");
        }
        let env = |pairs: &[(&'static str, &'static str)]| {
            let pairs = pairs.to_vec();
            move |v: &str| {
                pairs
                    .iter()
                    .find(|(k, _)| *k == v)
                    .map(|(_, x)| x.to_string())
            }
        };
        assert_eq!(task_index(&env(&[("SLURM_ARRAY_TASK_ID", "3")])), Ok(3));
        let slurm = [("SLURM_ARRAY_TASK_ID", "0"), ("SLURM_ARRAY_TASK_MIN", "0")];
        assert_eq!(task_index(&env(&slurm)), Ok(1));
        assert_eq!(task_index(&env(&[("JOB_COMPLETION_INDEX", "0")])), Ok(1));
        assert_eq!(task_index(&env(&[("PARALLEL_SEQ", "4")])), Ok(4));
        assert!(task_index(&env(&[])).is_err());
        assert!(task_index(&env(&[("PARALLEL_SEQ", "x")])).is_err());
    }

    #[test]
    fn labels_read_back() {
        let b = Band {
            shard: Shard { k: 3, n: 8 },
            top: 64,
            bottom: 96,
            key: key(b"sphere {}", "640x480"),
        };
        assert_eq!(Band::from_label(&b.label(640, 480)), Some((b, 640, 480)));
        assert_eq!(Band::from_label("band 3/8 rows 64-96"), None);
        assert_ne!(key(b"a", "b"), key(b"a", "c"));
    }
}
