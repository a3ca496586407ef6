//! Patterns built on the lattice noise and turbulence: `granite`, `wrinkles`, `dents`,
//! `agate`, `marble`, `wood`, `spiral1`, `spiral2`.

use std::f64::consts::{FRAC_PI_2, PI};

use glam::DVec3;

use super::{cycloidal, triangle_wave};
use crate::scene::noise::{NoiseGenerator, Turbulence, noise};

/// Granite: with `q_i = 2^i·4·T`, `Σ_{i=0..5} a_i / 2^i` where `a_i = |0.5 − Noise(q_i)|`
/// for generator 1 and `min(|1 − 2·Noise(q_i)|, 0.5)` otherwise.
pub fn granite(p: DVec3, generator: NoiseGenerator) -> f64 {
    let t4 = p * 4.0;
    let mut sum = 0.0;
    let mut freq = 1.0;
    for _ in 0..6 {
        let n = noise(t4 * freq, generator);
        let a = if generator == NoiseGenerator::Original {
            (0.5 - n).abs()
        } else {
            (1.0 - 2.0 * n).abs().min(0.5)
        };
        sum += a / freq;
        freq *= 2.0;
    }
    sum
}

/// The noise term of wrinkles and of the scalar turbulence: `Noise` for generator 1,
/// `clamp(2·Noise − 0.5, 0, 1)` for the others.
fn clamped_noise(p: DVec3, generator: NoiseGenerator) -> f64 {
    if generator == NoiseGenerator::Original {
        noise(p, generator)
    } else {
        (noise(p, generator) * 2.0 - 0.5).clamp(0.0, 1.0)
    }
}

/// Wrinkles as a value (POV-Ray's `wrinkles_pattern`): ten octaves
/// `Σ_{i<10} n(2^i·T)/2^i`, halved, where `n` is [`clamped_noise`].
pub fn wrinkles(p: DVec3, generator: NoiseGenerator) -> f64 {
    let mut value = clamped_noise(p, generator);
    let (mut lambda, mut omega) = (2.0, 0.5);
    for _ in 1..10 {
        value += omega * clamped_noise(p * lambda, generator);
        lambda *= 2.0;
        omega *= 0.5;
    }
    value / 2.0
}

/// Dents as a value: `Noise(T)³`.
pub fn dents(p: DVec3, generator: NoiseGenerator) -> f64 {
    let n = noise(p, generator);
    n * n * n
}

/// Agate: `(0.5·(sin(2π(1.3·turb·Turbulence(T) + 1.1·z)) + 1))^0.77`, clamped to [0, 1],
/// as `agate_pattern` (the pattern always has turbulence octaves).
pub fn agate(p: DVec3, turb: f64, t: &Turbulence, generator: NoiseGenerator) -> f64 {
    let tv = turb * t.scalar(p, generator);
    let v = 0.5 * (cycloidal(1.3 * tv + 1.1 * p.z) + 1.0);
    if v < 0.0 { 0.0 } else { v.min(1.0).powf(0.77) }
}

/// Marble: `x + turbulence.x·Turbulence(T)`.
pub fn marble(p: DVec3, t: Option<&Turbulence>, generator: NoiseGenerator) -> f64 {
    let turb = match t {
        Some(t) => t.amount.x * t.scalar(p, generator),
        None => 0.0,
    };
    p.x + turb
}

/// Wood (POV-Ray's `wood_pattern`): the distance from the z axis of
/// `(x + sin(2π(x + D.x)·A.x), y + sin(2π(y + D.y)·A.y))`, where `D = DTurbulence(T)` and
/// `A` the turbulence amount (no displacement without turbulence).
pub fn wood(p: DVec3, t: Option<&Turbulence>) -> f64 {
    let (mut px, mut py) = (0.0, 0.0);
    if let Some(t) = t {
        let d = t.dturb(p);
        px = cycloidal((p.x + d.x) * t.amount.x);
        py = cycloidal((p.y + d.y) * t.amount.y);
    }
    px += p.x;
    py += p.y;
    (px * px + py * py + 0.0).sqrt()
}

/// The part spiral1 and spiral2 share: `z + r + arms·φ/2π + turb`, with `r` the distance
/// from the z axis and `φ` the angle in the x-y plane from `asin(y/r)` (0 on the axis).
fn spiral_value(
    p: DVec3,
    arms: f64,
    t: Option<&Turbulence>,
    generator: NoiseGenerator,
) -> (f64, f64) {
    let turb = match t {
        Some(t) => t.amount.x * t.scalar(p, generator),
        None => 0.0,
    };
    let rad = (p.x * p.x + p.y * p.y).sqrt();
    let phi = if rad == 0.0 {
        0.0
    } else if p.x < 0.0 {
        3.0 * FRAC_PI_2 - (p.y / rad).asin()
    } else {
        FRAC_PI_2 + (p.y / rad).asin()
    };
    (p.z + rad + arms * phi / (2.0 * PI) + turb, rad)
}

/// Spiral1 (`spiral1_pattern`): [`spiral_value`] (its default wave is the triangle).
pub fn spiral1(p: DVec3, arms: f64, t: Option<&Turbulence>, generator: NoiseGenerator) -> f64 {
    spiral_value(p, arms, t, generator).0
}

/// Spiral2 (`spiral2_pattern`): `triangle(r) + triangle(spiral value)`.
pub fn spiral2(p: DVec3, arms: f64, t: Option<&Turbulence>, generator: NoiseGenerator) -> f64 {
    let (v, rad) = spiral_value(p, arms, t, generator);
    triangle_wave(rad) + triangle_wave(v)
}
