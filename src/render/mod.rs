//! The integration stage: camera rays, sampling and anti-aliasing, in POV-Ray's 32-pixel
//! blocks rendered in parallel by rayon. Blocks are independent, so the image is the same
//! for any number of threads; a scene that draws from POV-Ray's random sequence (jittered
//! area lights) is rendered block after block in POV-Ray's order instead.

pub mod gouraud;
pub mod jitter;
pub mod random;
pub mod region;
pub mod sampling;
pub mod shading;
pub mod shard;
pub mod spectral;
pub mod stats;
pub mod trace;

use std::time::Instant;

use glam::{Vec3, Vec4};
use rayon::prelude::*;

use crate::options::{RenderOptions, Shading};
use crate::scene::Scene;
use sampling::{Difference, render_block_aa, render_block_plain};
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
    /// `width × height` colours; with an alpha channel premultiplied by it (POV-Ray's
    /// associated alpha: the background behind is taken as black).
    pub pixels: Vec<Vec3>,
    /// `width × height` transmits (1 − alpha) when rendered with an alpha channel
    /// (`+UA`), else empty.
    pub transmit: Vec<f32>,
}

/// Whether tracing `scene` draws from POV-Ray's random sequence: a jittered area light
/// or a jittered rainbow.
fn uses_random_sequence(scene: &Scene) -> bool {
    scene
        .lights
        .iter()
        .chain(scene.light_groups.iter().flatten())
        .any(|l| l.area.is_some_and(|a| a.jitter))
        || scene.atmosphere.draws_random_numbers()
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

/// The transmit of the colour a camera ray just returned: the traced one with an alpha
/// channel, else 0 (without one every traced colour is opaque).
fn traced_transmit(tracer: &Tracer) -> f32 {
    if tracer.alpha() {
        trace::last_transmit()
    } else {
        0.0
    }
}

/// The colour and transmit of the sample at trace coordinates `(sx, sy)` (POV-Ray
/// `TracePixel::operator()`): the camera ray's colour, transparent black where the
/// projection sends no ray, and with focal blur the mean of lens samples.
fn camera_sample(tracer: &Tracer, sx: f64, sy: f64, width: f64, height: f64) -> Vec4 {
    let camera = &tracer.scene().camera;
    if let Some(lens) = &camera.focal_blur {
        return focal_blur_sample(tracer, lens, sx, sy, width, height);
    }
    if let Some(mesh) = &camera.mesh {
        // POV-Ray averages the rays a mesh camera traces for the pixel (the colours in
        // single precision); without any, the sample is transparent black.
        let mut sum = Vec3::ZERO;
        let mut transmit = 0.0f32;
        let mut traced = 0u32;
        for n in 0..mesh.rays as usize {
            if let Some(ray) = camera.mesh_ray(sx + 0.5, sy - 0.5, width, height, n) {
                stats::count_primary();
                sum += tracer.trace_camera_ray(&ray);
                transmit += traced_transmit(tracer);
                traced += 1;
            }
        }
        return if traced == 0 {
            Vec4::new(0.0, 0.0, 0.0, 1.0)
        } else {
            let n = f64::from(traced);
            Vec4::new(
                (f64::from(sum.x) / n) as f32,
                (f64::from(sum.y) / n) as f32,
                (f64::from(sum.z) / n) as f32,
                (f64::from(transmit) / n) as f32,
            )
        };
    }
    match camera.camera_ray(sx, sy, width, height, None) {
        Some(ray) => {
            stats::count_primary();
            let c = tracer.trace_camera_ray(&ray);
            c.extend(traced_transmit(tracer))
        }
        None => Vec4::new(0.0, 0.0, 0.0, 1.0),
    }
}

/// Size of the sub-pixel grid focal blur samples are placed on.
const SUB_PIXEL_GRID_SIZE: i32 = 16;

/// A focal-blurred sample (POV-Ray `TracePixel::TraceRayWithFocalBlur`): lens samples in
/// batches (a hexagonal grid's rings, else 4), each at a jittered sub-pixel position
/// chosen from the noise hash table by the sample position, until the colour variance
/// passes the confidence test (after the minimum) or the maximum is reached. A lens
/// sample that sends no ray counts as transparent black. The transmit is the mean of
/// the samples' transmits.
fn focal_blur_sample(
    tracer: &Tracer,
    lens: &crate::scene::focal_blur::Lens,
    x: f64,
    y: f64,
    width: f64,
    height: f64,
) -> Vec4 {
    let camera = &tracer.scene().camera;
    let ht = jitter::hash_table();
    let pseudo_random = |v: i32| i32::from(ht[(v & 0x0fff) as usize]);
    let seed = ((x * 313.0 + 11.0) as i32).wrapping_add((y * 311.0 + 17.0) as i32);
    let max = lens.settings.samples as usize;
    let min = lens.settings.min_samples as usize;
    // POV-Ray sums colours in single precision.
    let mut colour = Vec3::ZERO;
    // Sums and sums of squares of red, green, blue and transmit.
    let mut s1 = [0.0f32; 4];
    let mut s2 = [0.0f32; 4];
    let mut nr = 0usize;
    let mut level = 0usize;
    loop {
        let mut batch = 4;
        if let Some(&k) = lens.steps.get(level)
            && k > 0
        {
            batch = k as usize;
            level += 1;
        }
        let mut i = 0;
        while i < batch && nr < max {
            let n = nr as i32;
            let dxi = pseudo_random(seed.wrapping_add(n)) % SUB_PIXEL_GRID_SIZE;
            let dyi = pseudo_random(seed.wrapping_add(n).wrapping_add(1)) % SUB_PIXEL_GRID_SIZE;
            let g = f64::from(SUB_PIXEL_GRID_SIZE);
            let mut dx = f64::from(2 * dxi + 1) / (2.0 * g) - 0.5;
            let mut dy = f64::from(2 * dyi + 1) / (2.0 * g) - 0.5;
            let (rx, ry) = jitter::jitter(dx, dy);
            dx += (f64::from(rx) - 0.5) / g;
            dy += (f64::from(ry) - 0.5) / g;
            let c = match camera.camera_ray(x + dx, y + dy, width, height, Some(nr)) {
                Some(ray) => {
                    stats::count_primary();
                    let c = tracer.trace_camera_ray(&ray);
                    colour += c;
                    [c.x, c.y, c.z, traced_transmit(tracer)]
                }
                None => [0.0, 0.0, 0.0, 1.0],
            };
            for k in 0..4 {
                s1[k] += c[k];
                s2[k] += c[k] * c[k];
            }
            nr += 1;
            i += 1;
        }
        let n = nr as f64;
        let threshold = lens.threshold[nr - 1];
        let settled = (0..4).all(|k| {
            let mean = f64::from(s1[k]) / n;
            let variance = ((f64::from(s2[k]) / n - mean * mean) / n) as f32;
            f64::from(variance) < threshold
        });
        if (nr >= min && settled) || nr >= max {
            break;
        }
    }
    let n = nr as f64;
    Vec4::new(
        (f64::from(colour.x) / n) as f32,
        (f64::from(colour.y) / n) as f32,
        (f64::from(colour.z) / n) as f32,
        (f64::from(s1[3]) / n) as f32,
    )
}

fn render_in_current_pool(
    scene: &Scene,
    options: &RenderOptions,
    progress: &(dyn Fn(u64) + Sync),
) -> (Framebuffer, RenderStats) {
    let build_start = Instant::now();
    let alpha = options.output_format.alpha;
    let tracer = match options.shading {
        Shading::Pov => Tracer::new(scene),
        Shading::Gouraud => Tracer::new(scene).with_gouraud(),
    }
    .with_alpha(alpha);
    let bvh_build = build_start.elapsed();
    let trace_start = Instant::now();
    let (w, h) = (options.width, options.height);
    let (wf, hf) = (w as f64, h as f64);
    let sample = |sx: f64, sy: f64| camera_sample(&tracer, sx, sy, wf, hf);
    let diff = options
        .antialias
        .as_ref()
        .map(|aa| Difference::new(aa, scene.settings.gamma));
    // A partial render's rectangle has blocks of its own, from its corner; the whole
    // image's are the blocks of the rectangle that covers it. (`validate` refuses a
    // region that does not fit, and a region with a shard.)
    let area = options.area().unwrap_or_else(|_| region::Area::whole(w, h));
    let mut work = area.blocks(BLOCK_SIZE);
    let random = uses_random_sequence(scene) || scene.uses_crand();
    if let Some(shard::Band { top, bottom, .. }) = options.shard {
        // The blocks of the band; with a random sequence, the blocks above it too, whose
        // draws come first.
        work.retain(|b| b.top < bottom && (random || b.top >= top));
    }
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
    // A scene that draws from POV-Ray's random sequences (`crand`, jittered area lights,
    // rainbow jitter) is
    // rendered block after block on one thread, in POV-Ray's one-thread order (`+WT1`),
    // so that each draw gets the number POV-Ray's does, whatever the thread count.
    let results: Vec<(Vec<Vec4>, RayCounts)> = if random {
        random::reset();
        work.iter().map(one_block).collect()
    } else {
        work.par_iter().map(one_block).collect()
    };
    let mut pixels = vec![Vec3::ZERO; (w * h) as usize];
    let mut transmit = if alpha {
        vec![0.0; (w * h) as usize]
    } else {
        Vec::new()
    };
    let mut rays = RayCounts::default();
    for (b, (px, counts)) in work.iter().zip(results) {
        rays += counts;
        for (row, chunk) in px.chunks(b.width as usize).enumerate() {
            let start = ((b.top as usize + row) * w as usize) + b.left as usize;
            for (i, c) in chunk.iter().enumerate() {
                pixels[start + i] = c.truncate();
                if alpha {
                    transmit[start + i] = c.w;
                }
            }
        }
    }
    let stats = RenderStats {
        rays,
        pixels: work.iter().map(|b| u64::from(b.width * b.height)).sum(),
        primitives: scene.objects.len(),
        bvh_build,
        trace: trace_start.elapsed(),
    };
    let fb = Framebuffer {
        width: w,
        height: h,
        pixels,
        transmit,
    };
    (fb, stats)
}
