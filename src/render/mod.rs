//! The integration stage: camera rays, sampling and anti-aliasing, in POV-Ray's 32-pixel
//! blocks rendered in parallel by rayon. Blocks are independent, so the image is the same
//! for any number of threads; a scene that draws from POV-Ray's random sequence (jittered
//! area lights) is rendered block after block in POV-Ray's order instead.

pub mod gouraud;
pub mod jitter;
pub mod random;
pub mod sampling;
pub mod shading;
pub mod spectral;
pub mod stats;
pub mod trace;

use std::time::Instant;

use glam::Vec3;
use rayon::prelude::*;

use crate::options::{RenderOptions, Shading};
use crate::scene::Scene;
use sampling::{Difference, blocks, render_block_aa, render_block_plain};
use stats::{RayCounts, RenderStats};
use trace::Tracer;

/// POV-Ray's default render block size (`+BS32`); anti-aliasing method 1 depends on it.
pub const BLOCK_SIZE: u32 = 32;

/// Unclipped working-space pixel colours, row-major, top row first.
#[derive(Debug, Clone, PartialEq)]
pub struct Framebuffer {
    /// Width in pixels.
    pub width: u32,
    /// Height in pixels.
    pub height: u32,
    /// `width × height` colours.
    pub pixels: Vec<Vec3>,
}

/// Whether tracing `scene` draws from POV-Ray's random sequence: a jittered area light.
fn uses_random_sequence(scene: &Scene) -> bool {
    scene
        .lights
        .iter()
        .chain(scene.light_groups.iter().flatten())
        .any(|l| l.area.is_some_and(|a| a.jitter))
}

/// Renders `scene` at the size and sampling of `options`.
pub fn render(scene: &Scene, options: &RenderOptions) -> Framebuffer {
    render_with(scene, options, &|_| {}).0
}

/// Renders like [`render`] and also returns the [`RenderStats`]. `progress` is called from
/// the worker threads after each block with the number of pixels it finished; it has no
/// effect on the image.
pub fn render_with(
    scene: &Scene,
    options: &RenderOptions,
    progress: &(dyn Fn(u64) + Sync),
) -> (Framebuffer, RenderStats) {
    in_pool(options, || render_in_current_pool(scene, options, progress))
}

/// Runs `f` on a rayon pool of `options.threads` threads (the global pool when `None`, or
/// when the current pool already has that size), so that the BVH build, the blocks and the
/// image conversion all keep to the requested thread count.
pub fn in_pool<R: Send>(options: &RenderOptions, f: impl FnOnce() -> R + Send) -> R {
    match options.threads {
        Some(n) if rayon::current_thread_index().is_none() || rayon::current_num_threads() != n => {
            match rayon::ThreadPoolBuilder::new().num_threads(n).build() {
                Ok(pool) => pool.install(f),
                Err(_) => f(),
            }
        }
        _ => f(),
    }
}

fn render_in_current_pool(
    scene: &Scene,
    options: &RenderOptions,
    progress: &(dyn Fn(u64) + Sync),
) -> (Framebuffer, RenderStats) {
    let build_start = Instant::now();
    let tracer = match options.shading {
        Shading::Pov => Tracer::new(scene),
        Shading::Gouraud => Tracer::new(scene).with_gouraud(),
    };
    let bvh_build = build_start.elapsed();
    let trace_start = Instant::now();
    let (w, h) = (options.width, options.height);
    let (wf, hf) = (w as f64, h as f64);
    let sample = |sx: f64, sy: f64| {
        stats::count_primary();
        tracer.trace_primary(&scene.camera.ray(sx, sy, wf, hf))
    };
    let diff = options
        .antialias
        .as_ref()
        .map(|aa| Difference::new(aa, scene.settings.gamma));
    let work = blocks(w, h, BLOCK_SIZE);
    let one_block = |b: &sampling::Block| {
        let before = stats::thread_counts();
        let px = match (&options.antialias, &diff) {
            (Some(aa), Some(d)) => render_block_aa(*b, aa, d, &sample),
            _ => render_block_plain(*b, &sample),
        };
        let counts = stats::thread_counts() - before;
        progress(u64::from(b.width * b.height));
        (px, counts)
    };
    let run = || -> Vec<(Vec<Vec3>, RayCounts)> {
        if uses_random_sequence(scene) {
            random::reset();
            return work.iter().map(one_block).collect();
        }
        work.par_iter().map(one_block).collect()
    };
    let results = run();
    let mut pixels = vec![Vec3::ZERO; (w * h) as usize];
    let mut rays = RayCounts::default();
    for (b, (px, counts)) in work.iter().zip(results) {
        rays += counts;
        for (row, chunk) in px.chunks(b.width as usize).enumerate() {
            let start = ((b.top as usize + row) * w as usize) + b.left as usize;
            pixels[start..start + chunk.len()].copy_from_slice(chunk);
        }
    }
    let stats = RenderStats {
        rays,
        pixels: u64::from(w) * u64::from(h),
        primitives: scene.objects.len(),
        bvh_build,
        trace: trace_start.elapsed(),
    };
    let fb = Framebuffer {
        width: w,
        height: h,
        pixels,
    };
    (fb, stats)
}
