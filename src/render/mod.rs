//! The integration stage: camera rays, sampling and anti-aliasing, in POV-Ray's 32-pixel
//! blocks rendered in parallel by rayon. Blocks are independent, so the image is the same
//! for any number of threads.

pub mod gouraud;
pub mod jitter;
pub mod sampling;
pub mod shading;
pub mod trace;

use glam::Vec3;
use rayon::prelude::*;

use crate::options::{RenderOptions, Shading};
use crate::scene::Scene;
use sampling::{Difference, blocks, render_block_aa, render_block_plain};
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

/// Renders `scene` at the size and sampling of `options`.
pub fn render(scene: &Scene, options: &RenderOptions) -> Framebuffer {
    let tracer = match options.shading {
        Shading::Pov => Tracer::new(scene),
        Shading::Gouraud => Tracer::new(scene).with_gouraud(),
    };
    let (w, h) = (options.width, options.height);
    let (wf, hf) = (w as f64, h as f64);
    let sample = |sx: f64, sy: f64| tracer.trace_primary(&scene.camera.ray(sx, sy, wf, hf));
    let diff = options
        .antialias
        .as_ref()
        .map(|aa| Difference::new(aa, scene.settings.gamma));
    let work = blocks(w, h, BLOCK_SIZE);
    let run = || -> Vec<Vec<Vec3>> {
        work.par_iter()
            .map(|b| match (&options.antialias, &diff) {
                (Some(aa), Some(d)) => render_block_aa(*b, aa, d, &sample),
                _ => render_block_plain(*b, &sample),
            })
            .collect()
    };
    let results = match options.threads {
        Some(n) => match rayon::ThreadPoolBuilder::new().num_threads(n).build() {
            Ok(pool) => pool.install(run),
            Err(_) => run(),
        },
        None => run(),
    };
    let mut pixels = vec![Vec3::ZERO; (w * h) as usize];
    for (b, px) in work.iter().zip(results) {
        for (row, chunk) in px.chunks(b.width as usize).enumerate() {
            let start = ((b.top as usize + row) * w as usize) + b.left as usize;
            pixels[start..start + chunk.len()].copy_from_slice(chunk);
        }
    }
    Framebuffer {
        width: w,
        height: h,
        pixels,
    }
}
