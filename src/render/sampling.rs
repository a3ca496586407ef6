//! Pixel sampling: one centre ray per pixel, or POV-Ray's anti-aliasing method 1
//! (non-adaptive supersampling of the pixels whose colour differs from a neighbour's),
//! reproduced block by block so the output matches POV-Ray's sample for sample.

use glam::Vec4;

use super::jitter::jitter;
use crate::options::AntialiasOptions;
use crate::scene::GammaMode;

/// A rectangle of pixels: columns `left..left + width`, rows `top..top + height`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Block {
    /// First column.
    pub left: u32,
    /// First row.
    pub top: u32,
    /// Number of columns.
    pub width: u32,
    /// Number of rows.
    pub height: u32,
}

/// Splits a `width × height` image into square blocks of `size` pixels from the top-left,
/// in row-major order (edge blocks are smaller), as POV-Ray's render blocks.
pub fn blocks(width: u32, height: u32, size: u32) -> Vec<Block> {
    let mut out = Vec::new();
    for top in (0..height).step_by(size as usize) {
        for left in (0..width).step_by(size as usize) {
            out.push(Block {
                left,
                top,
                width: size.min(width - left),
                height: size.min(height - top),
            });
        }
    }
    out
}

/// The anti-aliasing difference test: colours are mapped by `g(x) = max(decode(x),0)^(1/γ)`
/// (γ = anti-aliasing gamma, 2.5 by default) and compared by the sum of absolute channel
/// differences, transmit included, against the threshold (POV-Ray
/// `Colour_Distance_RGBT`). Samples are `(r, g, b, transmit)`: a sample where the camera
/// sends no ray is transparent black.
#[derive(Debug, Clone, Copy)]
pub struct Difference {
    threshold: f32,
    inv_gamma: f32,
    gamma: GammaMode,
}

impl Difference {
    /// The test for these options in this gamma mode.
    pub fn new(aa: &AntialiasOptions, gamma: GammaMode) -> Self {
        Difference {
            threshold: aa.threshold as f32,
            inv_gamma: (1.0 / aa.gamma) as f32,
            gamma,
        }
    }

    /// `g` of each channel: the form in which colours are compared.
    pub fn map(&self, c: Vec4) -> Vec4 {
        let g = |x: f32| self.gamma.decode(x).max(0.0).powf(self.inv_gamma);
        Vec4::new(g(c.x), g(c.y), g(c.z), c.w)
    }

    /// True when `a` and `b` differ enough to supersample.
    pub fn differs(&self, a: Vec4, b: Vec4) -> bool {
        self.mapped_differ(self.map(a), self.map(b))
    }

    /// [`Difference::differs`] for colours already passed through [`Difference::map`].
    #[inline]
    pub fn mapped_differ(&self, a: Vec4, b: Vec4) -> bool {
        let d = (a - b).abs();
        d.x + d.y + d.z + d.w >= self.threshold
    }
}

/// Renders one block without anti-aliasing: the centre sample (colour and transmit) of
/// each pixel, row-major.
pub fn render_block_plain(block: Block, sample: &impl Fn(f64, f64) -> Vec4) -> Vec<Vec4> {
    let mut out = Vec::with_capacity((block.width * block.height) as usize);
    for y in block.top..block.top + block.height {
        for x in block.left..block.left + block.width {
            out.push(sample(x as f64, y as f64));
        }
    }
    out
}

/// Renders one block with anti-aliasing method 1, returning its pixels (colour and
/// transmit) row-major.
///
/// The block gets a frame of extra centre samples — the row above it and the column to its
/// left, never refined and not shared with neighbouring blocks. Pixels are visited
/// row-major; when a pixel differs from its left or upper neighbour, that neighbour (if not
/// refined yet) and then the pixel itself are supersampled: `depth × depth` jittered
/// sub-samples at offsets `−r, −r + 1/d, … , r` (`r = 0.5 − 1/(2d)`) plus the centre
/// sample, all equally weighted.
pub fn render_block_aa(
    block: Block,
    aa: &AntialiasOptions,
    diff: &Difference,
    sample: &impl Fn(f64, f64) -> Vec4,
) -> Vec<Vec4> {
    let bw = block.width as usize + 1;
    let bh = block.height as usize + 1;
    // Buffer index (i, j): column left-1+i, row top-1+j.
    let mut colour = vec![Vec4::ZERO; bw * bh];
    // `diff.map` of each colour, kept beside it: every colour is compared up to four
    // times, and mapping costs two or more `powf` per channel.
    let mut mapped = vec![Vec4::ZERO; bw * bh];
    let mut refined = vec![false; bw * bh];
    let col = |i: usize| block.left as f64 - 1.0 + i as f64;
    let row = |j: usize| block.top as f64 - 1.0 + j as f64;

    for i in 1..bw {
        colour[i] = sample(col(i), row(0));
        mapped[i] = diff.map(colour[i]);
        refined[i] = true;
    }
    let refine = |i: usize, j: usize, c0: Vec4| supersample(col(i), row(j), c0, aa, sample);
    for j in 1..bh {
        colour[j * bw] = sample(col(0), row(j));
        mapped[j * bw] = diff.map(colour[j * bw]);
        refined[j * bw] = true;
        for i in 1..bw {
            let here = j * bw + i;
            let left = here - 1;
            let up = here - bw;
            colour[here] = sample(col(i), row(j));
            mapped[here] = diff.map(colour[here]);
            refined[here] = false;
            let ld = diff.mapped_differ(mapped[left], mapped[here]);
            let td = diff.mapped_differ(mapped[up], mapped[here]);
            if ld && !refined[left] {
                colour[left] = refine(i - 1, j, colour[left]);
                mapped[left] = diff.map(colour[left]);
                refined[left] = true;
            }
            if td && !refined[up] {
                colour[up] = refine(i, j - 1, colour[up]);
                mapped[up] = diff.map(colour[up]);
                refined[up] = true;
            }
            if ld || td {
                colour[here] = refine(i, j, colour[here]);
                mapped[here] = diff.map(colour[here]);
                refined[here] = true;
            }
        }
    }
    let mut out = Vec::with_capacity((block.width * block.height) as usize);
    for j in 1..bh {
        out.extend_from_slice(&colour[j * bw + 1..(j + 1) * bw]);
    }
    out
}

/// Supersamples the pixel at trace coordinates `(px, py)` whose centre sample is `c0`.
fn supersample(
    px: f64,
    py: f64,
    c0: Vec4,
    aa: &AntialiasOptions,
    sample: &impl Fn(f64, f64) -> Vec4,
) -> Vec4 {
    let d = aa.depth as f64;
    let step = 1.0 / d;
    let range = 0.5 - step / 2.0;
    let js = aa.jitter.map_or(0.0, |j| j.clamp(0.0, 1.0) / d);
    let mut sum = c0;
    let mut yy = -range;
    while yy <= range + 1e-10 {
        let mut xx = -range;
        while xx <= range + 1e-10 {
            let (sx, sy) = (px + xx, py + yy);
            sum += if js > 0.0 {
                let (jx, jy) = jitter(sx, sy);
                sample(sx + jx as f64 * js, sy + jy as f64 * js)
            } else {
                sample(sx, sy)
            };
            xx += step;
        }
        yy += step;
    }
    sum / (d * d + 1.0) as f32
}

#[cfg(test)]
mod tests {
    use super::*;
    use glam::Vec3;

    #[test]
    fn blocks_cover_the_image_once() {
        let bs = blocks(70, 33, 32);
        assert_eq!(bs.len(), 3 * 2);
        let area: u32 = bs.iter().map(|b| b.width * b.height).sum();
        assert_eq!(area, 70 * 33);
        assert_eq!(
            bs[2],
            Block {
                left: 64,
                top: 0,
                width: 6,
                height: 32
            }
        );
    }

    #[test]
    fn uniform_image_is_not_supersampled() {
        let aa = AntialiasOptions::default();
        let diff = Difference::new(&aa, GammaMode::Legacy);
        let calls = std::cell::Cell::new(0);
        let sample = |_x: f64, _y: f64| {
            calls.set(calls.get() + 1);
            Vec4::splat(0.5)
        };
        let b = Block {
            left: 0,
            top: 0,
            width: 4,
            height: 3,
        };
        let px = render_block_aa(b, &aa, &diff, &sample);
        assert_eq!(px.len(), 12);
        // 12 pixels + 4 frame-row samples + 3 frame-column samples.
        assert_eq!(calls.get(), 12 + 4 + 3);
    }

    #[test]
    fn an_edge_refines_both_sides_with_depth_squared_samples() {
        let aa = AntialiasOptions {
            jitter: None,
            ..Default::default()
        };
        let diff = Difference::new(&aa, GammaMode::Legacy);
        // Left half black, right half white at x >= 1.5 (between pixel 1 and 2).
        let sample = |x: f64, _y: f64| if x >= 1.5 { Vec4::ONE } else { Vec4::ZERO };
        let b = Block {
            left: 0,
            top: 0,
            width: 4,
            height: 1,
        };
        let px = render_block_aa(b, &aa, &diff, &sample);
        // Pixel 1: samples at 1-1/3, 1, 1+1/3 (all < 1.5) -> black.
        // Pixel 2: centre white counted twice, 3 columns at 5/3, 2, 7/3 all white -> white.
        assert_eq!(px[1].truncate(), Vec3::ZERO);
        assert_eq!(px[2].truncate(), Vec3::ONE);
        let b = Block {
            left: 0,
            top: 0,
            width: 4,
            height: 1,
        };
        let edge = |x: f64, _y: f64| if x >= 1.9 { Vec4::ONE } else { Vec4::ZERO };
        let px = render_block_aa(b, &aa, &diff, &edge);
        // Pixel 2: centre (2.0) white, sub-columns 5/3 black, 2 and 7/3 white: (1 + 6)/10.
        assert!((px[2].x - 0.7).abs() < 1e-6);
    }

    #[test]
    fn difference_uses_gamma_mapped_channels() {
        let aa = AntialiasOptions::default();
        let diff = Difference::new(&aa, GammaMode::Legacy);
        assert!(!diff.differs(Vec4::splat(0.5), Vec4::splat(0.5)));
        assert!(diff.differs(Vec4::ZERO, Vec4::new(0.1, 0.0, 0.0, 0.0)));
        // An untraced sample (transparent black) differs from a traced black one.
        assert!(diff.differs(Vec4::ZERO, Vec4::new(0.0, 0.0, 0.0, 1.0)));
        // 0.1^(1/2.5) = 0.398 > 0.3, but 0.02^(0.4) = 0.209 < 0.3.
        assert!(!diff.differs(Vec4::ZERO, Vec4::new(0.02, 0.0, 0.0, 0.0)));
    }
}
