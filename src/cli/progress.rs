//! The progress bar of long renders and the statistics printed by `--verbose` / `+V`.

use std::io::IsTerminal;
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::{Duration, Instant};

use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};

use crate::render::stats::RenderStats;

/// How long a render runs before its progress bar appears.
pub const SHOW_AFTER: Duration = Duration::from_secs(1);

/// A progress bar over the pixels of one render, drawn on standard error only when it is a
/// terminal and only once the render has run for [`SHOW_AFTER`]; short renders and
/// redirected output never see it. It only counts finished blocks, so it cannot change
/// the image.
pub struct Progress {
    bar: ProgressBar,
    start: Instant,
    enabled: bool,
    shown: AtomicBool,
}

impl Progress {
    /// A bar over `pixels`, drawn if `wanted` and standard error is a terminal.
    pub fn new(pixels: u64, wanted: bool) -> Self {
        let bar = ProgressBar::with_draw_target(Some(pixels), ProgressDrawTarget::hidden());
        if let Ok(style) = ProgressStyle::with_template(
            "{prefix} [{bar:40}] {percent:>3}% {elapsed_precise} elapsed, ETA {eta_precise}",
        ) {
            bar.set_style(style.progress_chars("=> "));
        }
        bar.set_prefix("povrs: rendering");
        Progress {
            bar,
            start: Instant::now(),
            enabled: wanted && std::io::stderr().is_terminal(),
            shown: AtomicBool::new(false),
        }
    }

    /// Records `pixels` more finished pixels (called from the worker threads).
    pub fn advance(&self, pixels: u64) {
        self.bar.inc(pixels);
        if self.enabled
            && !self.shown.load(Ordering::Relaxed)
            && self.start.elapsed() >= SHOW_AFTER
            && !self.shown.swap(true, Ordering::Relaxed)
        {
            self.bar.set_draw_target(ProgressDrawTarget::stderr());
        }
    }

    /// Removes the bar from the terminal.
    pub fn finish(&self) {
        self.bar.finish_and_clear();
    }
}

/// Timings of one render from file to image.
#[derive(Debug, Clone, Copy, Default)]
pub struct Timings {
    /// Reading, parsing and resolving the scene.
    pub parse: Duration,
    /// What the render stage measured (BVH build and trace).
    pub render: RenderStats,
    /// Worker threads used.
    pub threads: usize,
}

fn seconds(d: Duration) -> String {
    format!("{:.3} s", d.as_secs_f64())
}

fn with_unit(v: f64) -> String {
    if v >= 1e6 {
        format!("{:.2} M", v / 1e6)
    } else if v >= 1e3 {
        format!("{:.1} k", v / 1e3)
    } else {
        format!("{v:.0} ")
    }
}

/// POV-Ray style statistics of one render, as printed by `--verbose` / `+V`.
pub fn statistics(width: u32, height: u32, t: &Timings) -> String {
    let s = &t.render;
    let rule = "-".repeat(72);
    let total = t.parse + s.bvh_build + s.trace;
    format!(
        "{rule}\n\
         Render Statistics\n\
         Image Resolution {width} x {height}\n\
         {rule}\n\
         Primitives:      {:>12}\n\
         Pixels:          {:>12}   Samples:     {:>12}   Smpls/Pxl: {:.2}\n\
         Rays:            {:>12}   Rays/second: {:>11}rays/s\n\
         {rule}\n\
         Camera Rays:     {:>12}\n\
         Shadow Ray Tests:{:>12}\n\
         Transmitted Rays:{:>12}\n\
         Reflected Rays:  {:>12}\n\
         {rule}\n\
         Parse Time:      {:>12}\n\
         BVH Build Time:  {:>12}\n\
         Trace Time:      {:>12}   ({} thread{})\n\
         Total Time:      {:>12}\n\
         {rule}",
        s.primitives,
        s.pixels,
        s.rays.primary,
        s.samples_per_pixel(),
        s.rays.total(),
        with_unit(s.rays_per_second()),
        s.rays.primary,
        s.rays.shadow,
        s.rays.transmitted,
        s.rays.reflected,
        seconds(t.parse),
        seconds(s.bvh_build),
        seconds(s.trace),
        t.threads,
        if t.threads == 1 { "" } else { "s" },
        seconds(total),
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::render::stats::RayCounts;

    #[test]
    fn statistics_name_every_figure() {
        let t = Timings {
            parse: Duration::from_millis(2),
            render: RenderStats {
                rays: RayCounts {
                    primary: 200,
                    shadow: 150,
                    transmitted: 50,
                    reflected: 0,
                },
                pixels: 100,
                primitives: 3,
                bvh_build: Duration::from_micros(10),
                trace: Duration::from_millis(4),
            },
            threads: 2,
        };
        let text = statistics(10, 10, &t);
        for want in [
            "Image Resolution 10 x 10",
            "Smpls/Pxl: 2.00",
            "Shadow Ray Tests:         150",
            "Reflected Rays:             0",
            "Parse Time:",
            "BVH Build Time:",
            "Trace Time:",
            "100.0 krays/s",
            "(2 threads)",
        ] {
            assert!(text.contains(want), "{want:?} missing from\n{text}");
        }
    }

    #[test]
    fn hidden_progress_counts_without_drawing() {
        let p = Progress::new(10, false);
        p.advance(4);
        p.advance(6);
        assert_eq!(p.bar.position(), 10);
        p.finish();
    }
}
