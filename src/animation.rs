//! Animation as POV-Ray 3.7 runs it: the frame and clock options (`Initial_Frame`,
//! `Final_Frame`, `Initial_Clock`, `Final_Clock`, `Cyclic_Animation`, the subset and
//! `Frame_Step`), the frames they make, the values each frame's parse sees (`clock`,
//! `clock_delta`, `frame_number`, …) and the numbered output file names.
//!
//! POV-Ray's rules, read from its front end (`frontend/animationprocessing.cpp`,
//! `frontend/imageprocessing.cpp`, `vfe/vfe.cpp`) and checked against its renders:
//! - The render is an animation unless the initial and final frame options are both
//!   unset (0) or both 1. Unset, the initial frame is 1 and the final frame the initial
//!   one; negative frames count as 0.
//! - `Cyclic_Animation` adds one to the final frame, so that the last frame rendered
//!   stops one step short of `Final_Clock`; the `final_frame` identifier and the digit
//!   count see the frame added (`+KFF12 +KC` declares `final_frame` 13).
//! - `clock_delta = (Final_Clock − Initial_Clock) / (final − initial frame)` and the
//!   clock of frame `n` is `Initial_Clock + clock_delta × (n − initial frame)`, in
//!   double precision. With the initial and final frames equal, `clock_delta` is
//!   infinite and `clock` is not a number, as in POV-Ray.
//! - A subset bound of 0 or at least 1 is a frame number; between 0 and 1 it is a
//!   fraction of the frame count, `(final − initial + 1) × fraction`, truncated. The
//!   start is raised to the initial frame, the end to the start.
//! - Frames run from the subset start by `Frame_Step` (at least 1) while they stay
//!   within the subset end.
//! - Outside an animation `clock_delta`, `frame_number`, `initial_frame`, `final_frame`,
//!   `initial_clock` and `final_clock` are all 0, and `clock` is the `Clock` option (0
//!   when unset); `clock_on` says whether a clock was given, which every animation frame
//!   does.

use std::path::{Path, PathBuf};

/// The animation options as given (`None`: not given).
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct AnimationOptions {
    /// `Clock` (`+K`): the clock of a single-frame render.
    pub clock: Option<f64>,
    /// `Initial_Frame` (`+KFI`).
    pub initial_frame: Option<i64>,
    /// `Final_Frame` (`+KFF`).
    pub final_frame: Option<i64>,
    /// `Initial_Clock` (`+KI`); 0 when unset.
    pub initial_clock: Option<f64>,
    /// `Final_Clock` (`+KF`); 1 when unset.
    pub final_clock: Option<f64>,
    /// `Cyclic_Animation` (`+KC`).
    pub cyclic: bool,
    /// `Subset_Start_Frame` (`+SF`): a frame number, or a fraction of the frames.
    pub subset_start: Option<f64>,
    /// `Subset_End_Frame` (`+EF`): a frame number, or a fraction of the frames.
    pub subset_end: Option<f64>,
    /// `Frame_Step` (`+STP`); 1 when unset.
    pub frame_step: Option<i64>,
}

/// What a frame's parse sees: the `clock` and `clock_on` keywords and the identifiers
/// POV-Ray declares before each frame.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FrameClock {
    /// `clock`.
    pub clock: f64,
    /// `clock_on`: whether a clock was given (always, in an animation).
    pub clock_on: bool,
    /// `clock_delta`.
    pub clock_delta: f64,
    /// `frame_number`.
    pub frame_number: f64,
    /// `initial_frame`.
    pub initial_frame: f64,
    /// `final_frame`.
    pub final_frame: f64,
    /// `initial_clock`.
    pub initial_clock: f64,
    /// `final_clock`.
    pub final_clock: f64,
}

impl Default for FrameClock {
    /// A still without a clock: every value 0.
    fn default() -> Self {
        FrameClock {
            clock: 0.0,
            clock_on: false,
            clock_delta: 0.0,
            frame_number: 0.0,
            initial_frame: 0.0,
            final_frame: 0.0,
            initial_clock: 0.0,
            final_clock: 0.0,
        }
    }
}

impl FrameClock {
    /// The identifiers declared before the scene is read, with their values, in
    /// POV-Ray's order (`clock` and `clock_on` are keywords, not among them).
    pub fn declared(&self) -> [(&'static str, f64); 6] {
        [
            ("clock_delta", self.clock_delta),
            ("final_clock", self.final_clock),
            ("final_frame", self.final_frame),
            ("frame_number", self.frame_number),
            ("initial_clock", self.initial_clock),
            ("initial_frame", self.initial_frame),
        ]
    }
}

/// One frame of an animation.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Frame {
    /// The frame number.
    pub number: i64,
    /// What the frame's parse sees.
    pub clock: FrameClock,
}

/// The frames an animation renders.
#[derive(Debug, Clone, PartialEq)]
pub struct Animation {
    /// The frames, in order.
    pub frames: Vec<Frame>,
    /// Digits of the frame numbers in file names: those of the final frame.
    pub digits: usize,
    /// The first frame of the subset.
    pub start: i64,
    /// The last frame of the subset (a step may stop short of it).
    pub end: i64,
}

/// Most frames one animation may have, so that a typo cannot start a near-endless run.
pub const MAX_FRAMES: usize = 1_000_000;

impl AnimationOptions {
    /// What a single-frame render's parse sees: the `Clock` option, if any.
    pub fn still_clock(&self) -> FrameClock {
        FrameClock {
            clock: self.clock.unwrap_or(0.0),
            clock_on: self.clock.is_some(),
            ..FrameClock::default()
        }
    }

    /// The frames to render, or `None` when the options make a still.
    pub fn animation(&self) -> Result<Option<Animation>, String> {
        let (fi, ff) = (
            self.initial_frame.unwrap_or(0),
            self.final_frame.unwrap_or(0),
        );
        if (fi == 0 && ff == 0) || (fi == 1 && ff == 1) {
            return Ok(None);
        }
        let initial = self.initial_frame.unwrap_or(1).max(0);
        let mut last = self.final_frame.unwrap_or(1).max(initial);
        let initial_clock = self.initial_clock.unwrap_or(0.0);
        let final_clock = self.final_clock.unwrap_or(1.0);
        let step = self.frame_step.unwrap_or(1).max(1);
        if self.cyclic {
            last += 1;
        }
        let count = (last - initial + 1) as f64;
        // A bound of 0 or at least 1 is a frame number, else a share of the frames;
        // both truncate toward zero, as POV-Ray's conversion to an integer does.
        let bound = |v: f64| {
            let v = v.max(0.0);
            if v == 0.0 || v >= 1.0 {
                v as i64
            } else {
                (count * v) as i64
            }
        };
        let start = self.subset_start.map_or(initial, bound).max(initial);
        let end = match self.subset_end {
            Some(v) => bound(v).max(start),
            None if self.cyclic => last - 1,
            None => last,
        };
        let delta = (final_clock - initial_clock) / (last - initial) as f64;
        let total = if end >= start {
            ((end - start) / step + 1) as usize
        } else {
            0
        };
        if total > MAX_FRAMES {
            return Err(format!(
                "the animation has {total} frames, more than povrs renders in one run ({MAX_FRAMES}); use Subset_Start_Frame and Subset_End_Frame (+SF, +EF)"
            ));
        }
        let frames = (0..total as i64)
            .map(|i| {
                let number = start + i * step;
                Frame {
                    number,
                    clock: FrameClock {
                        clock: delta * (number - initial) as f64 + initial_clock,
                        clock_on: true,
                        clock_delta: delta,
                        frame_number: number as f64,
                        initial_frame: initial as f64,
                        final_frame: last as f64,
                        initial_clock,
                        final_clock,
                    },
                }
            })
            .collect();
        Ok(Some(Animation {
            frames,
            digits: last.max(0).to_string().len(),
            start,
            end,
        }))
    }
}

/// The output file POV-Ray writes for the scene `input`, given `Output_File_Name`
/// (`None` when unset), the format's extension (with its dot) and, in an animation,
/// the frame number and its digit count.
///
/// As POV-Ray names it: with no name, or a name that is only the extension or a folder
/// (`+Oframes/`), the scene's file name without its extension, in the scene's folder or
/// the one named. A name ending in `.` or in the format's own extension (compared with
/// case) loses it; any other extension stays, and the format's is added
/// (`+Ofoo.jpg` writes `foo.jpg.png`). The frame number, padded with zeros to the
/// digits of the final frame, comes before the extension (`foo007.png`).
pub fn output_path(
    output: Option<&Path>,
    input: &Path,
    ext: &str,
    frame: Option<(i64, usize)>,
) -> PathBuf {
    let named = output.filter(|p| !p.as_os_str().is_empty());
    let given_file = named.and_then(|p| {
        let text = p.to_string_lossy();
        if text.ends_with('/') {
            None
        } else {
            p.file_name().map(|f| f.to_string_lossy().into_owned())
        }
    });
    let (dir, mut stem) = match given_file {
        Some(f) if f != ext => {
            let dir = named.and_then(Path::parent).map(Path::to_path_buf);
            let stem = match f.rfind('.') {
                Some(pos) if pos == f.len() - 1 || f[pos..] == *ext => f[..pos].to_string(),
                _ => f,
            };
            (dir, stem)
        }
        _ => {
            let dir = match named {
                // A folder named (`frames/`), or a name that is only the extension.
                Some(p) if p.to_string_lossy().ends_with('/') => Some(p.to_path_buf()),
                Some(p) => p.parent().map(Path::to_path_buf),
                None => input.parent().map(Path::to_path_buf),
            };
            let f = input
                .file_name()
                .map(|f| f.to_string_lossy().into_owned())
                .unwrap_or_else(|| "object.pov".into());
            let stem = match f.rfind('.') {
                Some(pos) => f[..pos].to_string(),
                None => f,
            };
            (dir, stem)
        }
    };
    if let Some((number, digits)) = frame {
        stem.push_str(&format!("{:0digits$}", number.max(0)));
    }
    let file = format!("{stem}{ext}");
    match dir {
        Some(d) if !d.as_os_str().is_empty() => d.join(file),
        _ => PathBuf::from(file),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn frames(o: AnimationOptions) -> Vec<(i64, f64)> {
        o.animation()
            .unwrap()
            .map(|a| a.frames.iter().map(|f| (f.number, f.clock.clock)).collect())
            .unwrap_or_default()
    }

    #[test]
    fn stills_are_frames_zero_and_one_or_nothing() {
        let o = AnimationOptions::default();
        assert_eq!(o.animation().unwrap(), None);
        let one = AnimationOptions {
            initial_frame: Some(1),
            final_frame: Some(1),
            ..o
        };
        assert_eq!(one.animation().unwrap(), None);
        let k = AnimationOptions {
            clock: Some(0.5),
            ..o
        };
        assert_eq!(
            k.still_clock(),
            FrameClock {
                clock: 0.5,
                clock_on: true,
                ..FrameClock::default()
            }
        );
        assert!(!o.still_clock().clock_on);
    }

    #[test]
    fn clocks_cyclic_and_digits_as_pov_ray() {
        // +KFI1 +KFF12 +KC: 12 frames, clock 0 to 11/12, final_frame 13, two digits.
        let o = AnimationOptions {
            initial_frame: Some(1),
            final_frame: Some(12),
            cyclic: true,
            ..Default::default()
        };
        let a = o.animation().unwrap().unwrap();
        assert_eq!(a.frames.len(), 12);
        assert_eq!(a.digits, 2);
        let last = a.frames[11].clock;
        assert_eq!(last.final_frame, 13.0);
        assert!((last.clock - 11.0 / 12.0).abs() < 1e-12);
        assert!((last.clock_delta - 1.0 / 12.0).abs() < 1e-12);
        // +KFF3 alone: frames 1..3, clock 0, 0.5, 1.
        let o = AnimationOptions {
            final_frame: Some(3),
            ..Default::default()
        };
        assert_eq!(frames(o), vec![(1, 0.0), (2, 0.5), (3, 1.0)]);
    }

    #[test]
    fn subsets_and_steps_as_pov_ray() {
        // +KFI3 +KFF12 +KI2 +KF4 +SF4 +EF0.9 +STP2: frames 4, 6, 8 (the end is 10 × 0.9).
        let o = AnimationOptions {
            initial_frame: Some(3),
            final_frame: Some(12),
            initial_clock: Some(2.0),
            final_clock: Some(4.0),
            subset_start: Some(4.0),
            subset_end: Some(0.9),
            frame_step: Some(2),
            ..Default::default()
        };
        let f = frames(o);
        assert_eq!(f.iter().map(|f| f.0).collect::<Vec<_>>(), vec![4, 6, 8]);
        assert!((f[0].1 - (2.0 + 2.0 / 9.0)).abs() < 1e-12);
        // A start below the first frame is raised to it; an end below the start to it.
        let o = AnimationOptions {
            initial_frame: Some(5),
            final_frame: Some(9),
            subset_start: Some(2.0),
            subset_end: Some(3.0),
            ..Default::default()
        };
        assert_eq!(frames(o).iter().map(|f| f.0).collect::<Vec<_>>(), vec![5]);
    }

    #[test]
    fn equal_frames_give_pov_rays_clock() {
        let o = AnimationOptions {
            initial_frame: Some(5),
            final_frame: Some(5),
            ..Default::default()
        };
        let a = o.animation().unwrap().unwrap();
        assert_eq!(a.frames.len(), 1);
        assert!(a.frames[0].clock.clock.is_nan());
        assert!(a.frames[0].clock.clock_delta.is_infinite());
    }

    #[test]
    fn output_names_as_pov_ray() {
        let p = |o: Option<&str>, i: &str, f: Option<(i64, usize)>| {
            output_path(o.map(Path::new), Path::new(i), ".png", f)
                .display()
                .to_string()
        };
        assert_eq!(p(None, "a.pov", None), "a.png");
        assert_eq!(p(None, "d/a.pov", Some((3, 2))), "d/a03.png");
        assert_eq!(p(Some("foo.png"), "a.pov", Some((1, 1))), "foo1.png");
        assert_eq!(p(Some("foo.jpg"), "a.pov", Some((1, 1))), "foo.jpg1.png");
        assert_eq!(p(Some("foo.jpg"), "a.pov", None), "foo.jpg.png");
        assert_eq!(p(Some("foo.PNG"), "a.pov", None), "foo.PNG.png");
        assert_eq!(p(Some("foo."), "a.pov", None), "foo.png");
        assert_eq!(p(Some("out/"), "s/a.pov", Some((4, 2))), "out/a04.png");
        assert_eq!(p(Some(".png"), "s/a.pov", None), "a.png");
        assert_eq!(p(Some("x/y.png"), "a.pov", Some((12, 3))), "x/y012.png");
    }
}
