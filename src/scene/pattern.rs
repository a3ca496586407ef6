//! POV-Ray 3.7's patterns (the value of a texture at a point) and colour maps.
//!
//! A pattern is evaluated at the *pattern point*: the hit point mapped through the inverse
//! of the pattern's total transform, then displaced by turbulence. Geometric (block)
//! patterns give a colour index; the others a value in [0, 1] that frequency, phase and the
//! wave form shape before the colour map turns it into a colour.

use std::f64::consts::PI;

use glam::DVec3;

use super::colour::Colour;
use super::noise::{NoiseGenerator, Turbulence, noise};

/// What a pattern computes.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum PatternKind {
    /// `checker`: unit cubes alternating between colour 0 and 1.
    Checker,
    /// `hexagon`: hexagonal columns along y, three colours.
    Hexagon,
    /// `brick`: bricks of `size` with mortar of width `mortar` (colour 0 mortar, 1 brick).
    Brick {
        /// `brick_size` (default <8, 3, 4.5>).
        size: DVec3,
        /// `mortar` (default 0.5).
        mortar: f64,
    },
    /// `bozo`: the scalar noise.
    Bozo,
    /// `spotted`: the scalar noise (its own default colour map).
    Spotted,
    /// `granite`: six octaves of absolute noise.
    Granite,
    /// `marble`: x plus scalar turbulence, triangle wave by default.
    Marble,
    /// `agate`: a sine of z and scalar turbulence (on top of the turbulence warp).
    Agate {
        /// `agate_turb` (default 1).
        turb: f64,
    },
    /// `gradient <v>`: `P·v̂` (v normalised), wrapped to [0, 1) when above 1.
    Gradient(DVec3),
    /// An `image_map` (the colour comes from the image, not from a value).
    Image,
}

/// How a value in [0, 1] is shaped after frequency and phase.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Wave {
    /// `ramp_wave`: unchanged (the default of most patterns).
    #[default]
    Ramp,
    /// `triangle_wave`: up and back down (marble's default).
    Triangle,
    /// `sine_wave`: `(1 + sin 2πv)/2`.
    Sine,
    /// `scallop_wave`: `|sin πv|`.
    Scallop,
    /// `cubic_wave`: `v²(3 − 2v)`.
    Cubic,
}

/// `cycloidal(v) = sin(2πv)`.
pub fn cycloidal(v: f64) -> f64 {
    (v * (2.0 * PI)).sin()
}

/// A pattern with its modifiers.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Pattern {
    /// The pattern function.
    pub kind: PatternKind,
    /// `turbulence` and its `octaves`, `omega`, `lambda`.
    pub turbulence: Option<Turbulence>,
    /// `frequency` (default 1).
    pub frequency: f64,
    /// `phase` (default 0).
    pub phase: f64,
    /// Wave form.
    pub wave: Wave,
    /// `noise_generator` of the pattern, else the scene's (resolved when the scene is built).
    pub noise_generator: Option<NoiseGenerator>,
}

impl Pattern {
    /// A pattern with default modifiers (marble gets its triangle wave).
    pub fn new(kind: PatternKind) -> Self {
        Pattern {
            kind,
            turbulence: None,
            frequency: 1.0,
            phase: 0.0,
            wave: if kind == PatternKind::Marble {
                Wave::Triangle
            } else {
                Wave::Ramp
            },
            noise_generator: None,
        }
    }

    /// True for the patterns that pick one of a list of colours (checker, hexagon, brick).
    pub fn is_block(&self) -> bool {
        matches!(
            self.kind,
            PatternKind::Checker | PatternKind::Hexagon | PatternKind::Brick { .. }
        )
    }

    /// Number of colours of a block pattern.
    pub fn block_colours(&self) -> usize {
        match self.kind {
            PatternKind::Hexagon => 3,
            _ => 2,
        }
    }

    fn generator(&self) -> NoiseGenerator {
        self.noise_generator.unwrap_or_default()
    }

    /// Applies the turbulence warp, except for marble, which uses its turbulence itself
    /// (agate gets both the warp and its own turbulence, as POV-Ray renders it).
    pub fn warp(&self, p: DVec3) -> DVec3 {
        match (&self.turbulence, self.kind) {
            (_, PatternKind::Marble) => p,
            (Some(t), _) => t.warp(p),
            (None, _) => p,
        }
    }

    /// The raw pattern value at pattern point `p` (already warped).
    pub fn raw(&self, p: DVec3) -> f64 {
        let generator = self.generator();
        match self.kind {
            PatternKind::Checker => checker(p),
            PatternKind::Hexagon => hexagon(p),
            PatternKind::Brick { size, mortar } => brick(p, size, mortar),
            PatternKind::Bozo | PatternKind::Spotted => noise(p, generator),
            PatternKind::Granite => granite(p, generator),
            PatternKind::Marble => {
                let turb = match &self.turbulence {
                    Some(t) => t.amount.x * t.scalar(p, generator),
                    None => 0.0,
                };
                p.x + turb
            }
            PatternKind::Agate { turb } => {
                // Agate always has turbulence octaves (POV-Ray adds a default turbulence).
                let t = self.turbulence.unwrap_or_default();
                let tv = turb * t.scalar(p, generator);
                let v = 0.5 * (cycloidal(1.3 * tv + 1.1 * p.z) + 1.0);
                if v < 0.0 { 0.0 } else { v.min(1.0).powf(0.77) }
            }
            PatternKind::Gradient(g) => {
                // Values above 1 wrap with period 1 before frequency and phase (measured:
                // just above x = 1 POV-Ray gives x − 1, not x − 1.00001); negative values
                // are left to the frequency step.
                let v = p.x * g.x + p.y * g.y + p.z * g.z;
                if v > 1.0 { v % 1.0 } else { v }
            }
            PatternKind::Image => 0.0,
        }
    }

    /// The value used for a colour map: raw value, then
    /// `v = fmod(v·frequency + phase, 1.00001)` (made non-negative by `v −= floor(v)`), then
    /// the wave form.
    pub fn value(&self, p: DVec3) -> f64 {
        let mut v = self.raw(p);
        if self.frequency != 0.0 {
            v = (v * self.frequency + self.phase) % 1.00001;
        }
        if v < 0.0 {
            v -= v.floor();
        }
        match self.wave {
            Wave::Ramp => v,
            Wave::Triangle => {
                let off = v - v.floor();
                if off >= 0.5 {
                    2.0 * (1.0 - off)
                } else {
                    2.0 * off
                }
            }
            Wave::Sine => (1.0 + cycloidal(v)) * 0.5,
            Wave::Scallop => cycloidal(v * 0.5).abs(),
            Wave::Cubic => v * v * (3.0 - 2.0 * v),
        }
    }
}

/// Checker: 1 when `⌊x+1e-10⌋ + ⌊y+1e-10⌋ + ⌊z+1e-10⌋` is odd, else 0.
pub fn checker(p: DVec3) -> f64 {
    let s = (p.x + 1e-10).floor() + (p.y + 1e-10).floor() + (p.z + 1e-10).floor();
    if (s as i64).rem_euclid(2) == 1 {
        1.0
    } else {
        0.0
    }
}

/// Hexagon: flat-sided hexagonal cells of side 1 in the x-z plane (vertices on ±x), centred
/// on the lattice `i·(1.5, √3/2) + j·(0, √3)`; the cell takes colour `(2i + j) mod 3`, so the
/// cell around the origin has colour 0, the one above it (+z) colour 1, the ones at
/// (±1.5, +√3/2) colour 2. Derived from POV-Ray renders.
pub fn hexagon(p: DVec3) -> f64 {
    const H: f64 = 0.866_025_403_784_438_6;
    let fi = p.x / 1.5;
    let fj = p.z / (2.0 * H) - fi * 0.5;
    let (i0, j0) = (fi.floor(), fj.floor());
    let mut best = (f64::INFINITY, 0i64, 0i64);
    for (di, dj) in [(0.0, 0.0), (1.0, 0.0), (0.0, 1.0), (1.0, 1.0)] {
        let (i, j) = (i0 + di, j0 + dj);
        let cx = 1.5 * i;
        let cz = H * i + 2.0 * H * j;
        let d = (p.x - cx).powi(2) + (p.z - cz).powi(2);
        if d < best.0 {
            best = (d, i as i64, j as i64);
        }
    }
    (2 * best.1 + best.2).rem_euclid(3) as f64
}

/// Fraction of `v` in [0, 1), computed as POV-Ray does (`v − (int)v`, plus 1 if negative).
fn frac_trunc(v: f64) -> f64 {
    let mut f = v - v.trunc();
    if f < 0.0 {
        f += 1.0;
    }
    f
}

/// Brick: 0 in the mortar, 1 in a brick. Courses of height `size.y`; odd courses have
/// their vertical joints offset by half a brick in x and z. The point is first shifted by
/// `mortar + 1e-10` on every axis (the tolerance measured on POV-Ray renders).
pub fn brick(p: DVec3, size: DVec3, mortar: f64) -> f64 {
    let shift = 1e-10 + mortar;
    let (x, y, z) = (p.x + shift, p.y + shift, p.z + shift);
    let (mw, mh, md) = (mortar / size.x, mortar / size.y, mortar / size.z);
    if frac_trunc(y / size.y) <= mh {
        return 0.0;
    }
    let course = frac_trunc((y / size.y) * 0.5);
    let lower = course <= 0.5;
    if frac_trunc(x / size.x) <= mw && lower {
        return 0.0;
    }
    if frac_trunc(x / size.x + 0.5) <= mw && !lower {
        return 0.0;
    }
    if frac_trunc(z / size.z) <= md && !lower {
        return 0.0;
    }
    if frac_trunc(z / size.z + 0.5) <= md && lower {
        return 0.0;
    }
    1.0
}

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

/// `a + f·(b − a)` per channel as POV-Ray's `Compute_Pigment` blends two map entries: the
/// difference in single precision, its product with the double-precision fraction rounded
/// to single precision, then the sum.
pub fn blend(a: Colour, b: Colour, f: f64) -> Colour {
    let mix = |a: f32, b: f32| a + (((b - a) as f64) * f) as f32;
    Colour {
        rgb: glam::Vec3::new(
            mix(a.rgb.x, b.rgb.x),
            mix(a.rgb.y, b.rgb.y),
            mix(a.rgb.z, b.rgb.z),
        ),
        filter: mix(a.filter, b.filter),
        transmit: mix(a.transmit, b.transmit),
    }
}

/// One `[value colour]` entry of a colour map (value in single precision, as POV-Ray stores
/// it).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MapEntry {
    /// Position in [0, 1].
    pub value: f32,
    /// Colour at that position.
    pub colour: Colour,
}

/// A colour map: entries in ascending order of value.
#[derive(Debug, Clone, PartialEq)]
pub struct ColourMap(pub Vec<MapEntry>);

fn entry(v: f32, r: f32, g: f32, b: f32) -> MapEntry {
    MapEntry {
        value: v,
        colour: Colour::rgb(r, g, b),
    }
}

impl ColourMap {
    /// The map used when a pattern has none: black at 0 to white at 1, except bozo (white,
    /// green, blue, red bands), marble (pink to red, black above 0.9) and agate (white to
    /// brown). Values from POV-Ray renders of the patterns without a map.
    pub fn default_for(kind: PatternKind) -> ColourMap {
        ColourMap(match kind {
            PatternKind::Bozo => vec![
                entry(0.4, 1.0, 1.0, 1.0),
                entry(0.4, 0.0, 1.0, 0.0),
                entry(0.6, 0.0, 1.0, 0.0),
                entry(0.6, 0.0, 0.0, 1.0),
                entry(0.8, 0.0, 0.0, 1.0),
                entry(0.8, 1.0, 0.0, 0.0),
            ],
            PatternKind::Marble => vec![
                entry(0.0, 0.9, 0.8, 0.8),
                entry(0.9, 0.9, 0.08, 0.08),
                entry(0.9, 0.0, 0.0, 0.0),
            ],
            PatternKind::Agate { .. } => vec![
                entry(0.0, 1.0, 1.0, 1.0),
                entry(0.5, 0.95, 0.75, 0.5),
                entry(0.5, 0.9, 0.7, 0.5),
                entry(0.6, 0.9, 0.7, 0.4),
                entry(0.6, 1.0, 0.7, 0.4),
                entry(1.0, 0.6, 0.3, 0.0),
            ],
            _ => vec![entry(0.0, 0.0, 0.0, 0.0), entry(1.0, 1.0, 1.0, 1.0)],
        })
    }

    /// The colour at `v`: below the first entry the first colour, at or above the last the
    /// last colour; otherwise, with the first entry whose value is `≥ v`, that colour when it
    /// is the first entry or equals `v`, else
    /// `c_prev + (v − v_prev)/(v_cur − v_prev)·(c_cur − c_prev)` (all five channels).
    pub fn lookup(&self, v: f64) -> Colour {
        let e = &self.0;
        let Some(last) = e.last() else {
            return Colour::default();
        };
        if v >= last.value as f64 {
            return last.colour;
        }
        let i = e
            .iter()
            .position(|m| m.value as f64 >= v)
            .unwrap_or(e.len() - 1);
        let cur = &e[i];
        if i == 0 || v == cur.value as f64 {
            return cur.colour;
        }
        let prev = &e[i - 1];
        let f = (v - prev.value as f64) / (cur.value as f64 - prev.value as f64);
        blend(prev.colour, cur.colour, f)
    }

    /// True when every colour of the map is opaque.
    pub fn is_opaque(&self) -> bool {
        self.0.iter().all(|m| m.colour.is_opaque())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn checker_cells() {
        assert_eq!(checker(DVec3::new(0.5, 0.5, 0.5)), 0.0);
        assert_eq!(checker(DVec3::new(1.5, 0.5, 0.5)), 1.0);
        assert_eq!(checker(DVec3::new(-0.5, 0.5, 0.5)), 1.0);
        assert_eq!(checker(DVec3::new(-0.5, -0.5, 0.5)), 0.0);
        assert_eq!(checker(DVec3::new(1.5, 1.5, 1.5)), 1.0);
        // Boundaries belong to the upper cell.
        assert_eq!(checker(DVec3::new(1.0, 0.5, 0.5)), 1.0);
        assert_eq!(checker(DVec3::new(1.0 - 1e-11, 0.5, 0.5)), 1.0);
    }

    #[test]
    fn brick_cells() {
        let (size, mortar) = (DVec3::new(8.0, 3.0, 4.5), 0.5);
        // Inside a brick, in the horizontal mortar, in a vertical joint of the first
        // course and of the second course (offset by half a brick).
        assert_eq!(brick(DVec3::new(2.0, 1.5, 1.0), size, mortar), 1.0);
        assert_eq!(brick(DVec3::new(2.0, -0.3, 1.0), size, mortar), 0.0);
        assert_eq!(brick(DVec3::new(-0.2, 1.5, 1.0), size, mortar), 0.0);
        assert_eq!(brick(DVec3::new(3.8, 4.5, 1.0), size, mortar), 0.0);
        assert_eq!(brick(DVec3::new(-0.2, 4.5, 1.0), size, mortar), 1.0);
    }

    #[test]
    fn hexagon_cells() {
        assert_eq!(hexagon(DVec3::ZERO), 0.0);
        assert_eq!(hexagon(DVec3::new(0.0, 0.0, 1.732)), 1.0);
        assert_eq!(hexagon(DVec3::new(1.5, 0.0, 0.866)), 2.0);
        assert_eq!(hexagon(DVec3::new(1.5, 0.0, -0.866)), 1.0);
        assert_eq!(hexagon(DVec3::new(0.0, 0.0, -1.732)), 2.0);
        assert_eq!(hexagon(DVec3::new(0.95, 0.0, 0.0)), 0.0);
    }

    #[test]
    fn colour_map_lookup() {
        let m = ColourMap(vec![
            entry(0.2, 1.0, 0.0, 0.0),
            entry(0.6, 0.0, 1.0, 0.0),
            entry(0.6, 0.0, 0.0, 1.0),
            entry(0.8, 1.0, 1.0, 1.0),
        ]);
        assert_eq!(m.lookup(0.0).rgb, glam::Vec3::new(1.0, 0.0, 0.0));
        let c = m.lookup(0.4).rgb;
        assert!((c - glam::Vec3::new(0.5, 0.5, 0.0)).abs().max_element() < 1e-6);
        // Exactly at a repeated value: the first of the two entries.
        assert_eq!(
            m.lookup(0.6000000238418579).rgb,
            glam::Vec3::new(0.0, 1.0, 0.0)
        );
        assert_eq!(m.lookup(0.9).rgb, glam::Vec3::ONE);
        let bozo = ColourMap::default_for(PatternKind::Bozo);
        assert_eq!(bozo.lookup(0.3).rgb, glam::Vec3::ONE);
        assert_eq!(bozo.lookup(0.5).rgb, glam::Vec3::new(0.0, 1.0, 0.0));
        assert_eq!(bozo.lookup(0.7).rgb, glam::Vec3::new(0.0, 0.0, 1.0));
        assert_eq!(bozo.lookup(0.85).rgb, glam::Vec3::new(1.0, 0.0, 0.0));
    }

    #[test]
    fn frequency_phase_and_waves() {
        let mut g = Pattern::new(PatternKind::Gradient(DVec3::X));
        assert!((g.value(DVec3::new(0.25, 0.0, 0.0)) - 0.25).abs() < 1e-12);
        assert!((g.value(DVec3::new(-0.25, 0.0, 0.0)) - 0.75).abs() < 1e-4);
        g.frequency = 2.0;
        g.phase = 0.1;
        assert!((g.value(DVec3::new(0.25, 0.0, 0.0)) - 0.6).abs() < 1e-12);
        let m = Pattern::new(PatternKind::Marble);
        assert!((m.value(DVec3::new(0.75, 0.0, 0.0)) - 0.5).abs() < 1e-4);
    }
}
