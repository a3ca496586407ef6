//! POV-Ray 3.7's patterns (the value of a texture at a point) and colour maps.
//!
//! A pattern is evaluated at the *pattern point*: the hit point mapped through the inverse
//! of the pattern's total transform, then displaced by turbulence. Geometric (block)
//! patterns give a colour index; the others a value in [0, 1] that frequency, phase and the
//! wave form shape before the colour map turns it into a colour (`Evaluate_TPat` in
//! pattern.cpp). The pattern functions live in modules by kind.

pub mod block;
pub mod cellular;
pub mod density;
pub mod fractal;
pub mod geometric;
pub mod noise_based;
pub mod pavement;
pub mod surface;
pub mod tiling;
pub mod warp;
pub mod waves;

use std::f64::consts::PI;

use glam::DVec3;

use super::colour::Colour;
use super::noise::{NoiseGenerator, Turbulence, noise};
pub use block::{brick, checker, cubic, hexagon, square, triangular};
pub use cellular::Crackle;
pub use fractal::{Fractal, FractalKind};
pub use pavement::Pavement;
pub use surface::{ObjectPattern, Slope, Surface};

/// What a pattern computes.
#[derive(Debug, Clone, PartialEq)]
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
    /// `square`: four colours on the unit squares of the x-z plane.
    Square,
    /// `triangular`: six colours on equilateral triangles in the x-z plane.
    Triangular,
    /// `cubic`: six colours on the pyramids around the six half axes.
    Cubic,
    /// `bozo`: the scalar noise.
    Bozo,
    /// `spotted`: the scalar noise (its own default colour map).
    Spotted,
    /// `bumps` as a value: the scalar noise.
    Bumps,
    /// `dents` as a value: the cube of the scalar noise.
    Dents,
    /// `granite`: six octaves of absolute noise.
    Granite,
    /// `wrinkles` as a value: ten octaves of noise.
    Wrinkles,
    /// `marble`: x plus scalar turbulence, triangle wave by default.
    Marble,
    /// `wood`: distance from the z axis after a turbulent sine displacement, triangle
    /// wave by default.
    Wood,
    /// `agate`: a sine of z and scalar turbulence (on top of the turbulence warp).
    Agate {
        /// `agate_turb` (default 1).
        turb: f64,
    },
    /// `spiral1 N`: a spiral of N arms around z (triangle wave by default).
    Spiral1 {
        /// The number of arms (POV-Ray keeps it as a `short`).
        arms: f64,
    },
    /// `spiral2 N`: two spirals crossing (triangle wave by default).
    Spiral2 {
        /// The number of arms.
        arms: f64,
    },
    /// `gradient <v>`: `P·v̂` (v normalised), wrapped to [0, 1) when above 1.
    Gradient(DVec3),
    /// `onion`: concentric spheres.
    Onion,
    /// `leopard`: `((sin x + sin y + sin z)/3)²`.
    Leopard,
    /// `radial`: the angle around y.
    Radial,
    /// `planar`, `spherical`, `cylindrical`, `boxed`: `1 − distance` within distance 1.
    Planar,
    /// `spherical`.
    Spherical,
    /// `cylindrical`.
    Cylindrical,
    /// `boxed`.
    Boxed,
    /// `quilted` with `control0`, `control1` (default 1, 1).
    Quilted {
        /// `control0`.
        c0: f64,
        /// `control1`.
        c1: f64,
    },
    /// `crackle` and its modifiers.
    Crackle(Crackle),
    /// `cells`: one random value per unit cube.
    Cells,
    /// `ripples` as a value.
    Ripples,
    /// `waves` as a value.
    Waves,
    /// `tiling N`: one of the 27 tilings of the x-z plane.
    Tiling(u8),
    /// `pavement` and its options.
    Pavement(Pavement),
    /// `mandel`, `julia`, `magnet`.
    Fractal(Fractal),
    /// `average`: the weighted mean of the pigments of its map (no value of its own).
    Average,
    /// `pigment_pattern { … }`: the grey of a pigment at the pattern point
    /// (`pigment_pattern` in pattern.cpp).
    PigmentPattern(std::sync::Arc<crate::scene::texture::Pigment>),
    /// `function { … }`: the function of the pattern point, wrapped with `fmod(v, 1)`
    /// above 1 (`function_pattern`).
    Function(std::sync::Arc<crate::vm::Function>),
    /// An `image_map` (the colour comes from the image, not from a value).
    Image,
    /// `density_file df3 "file"` with its `interpolate` (0 none, 1 trilinear, 2 tricubic).
    DensityFile {
        /// The voxels.
        data: std::sync::Arc<density::DensityData>,
        /// `interpolate N` (default 0).
        interpolation: i32,
    },
    /// `slope { … }`: the surface's slope against a direction (or towards a point),
    /// optionally blended with the pattern point's altitude.
    Slope(Slope),
    /// `aoi`: the angle between the surface normal and the ray.
    Aoi,
    /// `object { OBJ … }`: 1 inside the object, 0 outside (frequency 0 by default).
    Object(ObjectPattern),
    /// `material_map { … }` of a texture: the number of the texture at the pattern point,
    /// from the image's palette index or red level (`material_map` in imageutil.cpp).
    MaterialMap {
        /// The image, read without gamma handling.
        image: std::sync::Arc<crate::scene::image_map::ImageMap>,
        /// How many textures the map has.
        count: usize,
    },
    /// `image_pattern { … }`: the grey of the image (or its alpha) at the pattern point.
    ImagePattern {
        /// The image, read without gamma handling unless a `gamma` is given.
        image: std::sync::Arc<crate::scene::image_map::ImageMap>,
        /// `use_alpha`.
        alpha: bool,
    },
}

impl PatternKind {
    /// The wave form the pattern starts with: triangle for marble, wood and the spirals
    /// (`Parse_Pattern` sets it), ramp for the others.
    pub fn default_wave(&self) -> Wave {
        match self {
            PatternKind::Marble
            | PatternKind::Wood
            | PatternKind::Spiral1 { .. }
            | PatternKind::Spiral2 { .. } => Wave::Triangle,
            _ => Wave::Ramp,
        }
    }

    /// True for the patterns that pick one of a list (checker, hexagon, brick, square,
    /// triangular, cubic).
    pub fn is_block(&self) -> bool {
        matches!(
            self,
            PatternKind::Checker
                | PatternKind::Hexagon
                | PatternKind::Brick { .. }
                | PatternKind::Square
                | PatternKind::Triangular
                | PatternKind::Cubic
        )
    }

    /// The default frequency: 0 for quilted (as POV-Ray's parser sets it), else 1.
    pub fn default_frequency(&self) -> f64 {
        match self {
            PatternKind::Quilted { .. }
            | PatternKind::ImagePattern { .. }
            | PatternKind::Object(_) => 0.0,
            _ => 1.0,
        }
    }
}

/// How a value in [0, 1] is shaped after frequency and phase.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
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
    /// `poly_wave E`: `v^E` (default exponent 1).
    Poly(f64),
}

/// POV-Ray's `cycloidal(v)`: `sin(2π·frac(v))`, the fraction taken as
/// `((v − ⌊v⌋)·50000)/50000` (mirrored for negative `v`).
pub fn cycloidal(v: f64) -> f64 {
    const TWO_PI: f64 = 2.0 * PI;
    if v >= 0.0 {
        ((v - v.floor()) * 50000.0 / 50000.0 * TWO_PI).sin()
    } else {
        0.0 - ((0.0 - (v + (0.0 - v).floor())) * 50000.0 / 50000.0 * TWO_PI).sin()
    }
}

/// POV-Ray's `Triangle_Wave(v)`: with `o` the fraction of `v`, `2o` below 0.5, else
/// `2(1 − o)`.
pub fn triangle_wave(v: f64) -> f64 {
    let offset = if v >= 0.0 {
        v - v.floor()
    } else {
        v + 1.0 + v.abs().floor()
    };
    if offset >= 0.5 {
        2.0 * (1.0 - offset)
    } else {
        2.0 * offset
    }
}

/// A pattern with its modifiers.
#[derive(Debug, Clone, PartialEq)]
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
    /// The scene's `number_of_waves` (ripples and waves; resolved when the scene is built).
    pub waves: u32,
}

impl Pattern {
    /// A pattern with default modifiers (marble, wood and the spirals get their triangle
    /// wave).
    pub fn new(kind: PatternKind) -> Self {
        Pattern {
            frequency: kind.default_frequency(),
            wave: kind.default_wave(),
            kind,
            turbulence: None,
            phase: 0.0,
            noise_generator: None,
            waves: waves::DEFAULT_WAVES,
        }
    }

    /// True for the patterns that pick one of a list of colours (checker, hexagon, brick,
    /// square, triangular, cubic).
    pub fn is_block(&self) -> bool {
        self.kind.is_block()
    }

    /// Number of colours of a block pattern.
    pub fn block_colours(&self) -> usize {
        match self.kind {
            PatternKind::Hexagon => 3,
            PatternKind::Square => 4,
            PatternKind::Triangular | PatternKind::Cubic => 6,
            _ => 2,
        }
    }

    fn generator(&self) -> NoiseGenerator {
        self.noise_generator.unwrap_or_default()
    }

    /// Applies the turbulence warp, except for marble and wood, which use their
    /// turbulence themselves (`Warp_EPoint` skips the classic turbulence for them; agate
    /// and the spirals get both the warp and their own turbulence).
    pub fn warp(&self, p: DVec3) -> DVec3 {
        match (&self.turbulence, &self.kind) {
            (_, PatternKind::Marble | PatternKind::Wood) => p,
            (Some(t), _) => t.warp(p),
            (None, _) => p,
        }
    }

    /// The raw pattern value at pattern point `p` (already warped), off any surface.
    pub fn raw(&self, p: DVec3) -> f64 {
        self.raw_on(p, None)
    }

    /// The raw pattern value at pattern point `p` (already warped) on `surface`, if any
    /// (POV-Ray's `Evaluate_TPat` with its intersection and ray).
    pub fn raw_on(&self, p: DVec3, surface: Option<&Surface>) -> f64 {
        let generator = self.generator();
        let turb = self.turbulence.as_ref();
        match &self.kind {
            PatternKind::Checker => checker(p),
            PatternKind::Hexagon => hexagon(p),
            PatternKind::Brick { size, mortar } => brick(p, *size, *mortar),
            PatternKind::Square => square(p),
            PatternKind::Triangular => triangular(p),
            PatternKind::Cubic => cubic(p),
            PatternKind::Bozo | PatternKind::Spotted | PatternKind::Bumps => noise(p, generator),
            PatternKind::Dents => noise_based::dents(p, generator),
            PatternKind::Granite => noise_based::granite(p, generator),
            PatternKind::Wrinkles => noise_based::wrinkles(p, generator),
            PatternKind::Marble => noise_based::marble(p, turb, generator),
            PatternKind::Wood => noise_based::wood(p, turb),
            PatternKind::Agate { turb } => {
                // Agate always has turbulence octaves (POV-Ray adds a default turbulence).
                let t = self.turbulence.unwrap_or_default();
                noise_based::agate(p, *turb, &t, generator)
            }
            PatternKind::Spiral1 { arms } => noise_based::spiral1(p, *arms, turb, generator),
            PatternKind::Spiral2 { arms } => noise_based::spiral2(p, *arms, turb, generator),
            PatternKind::Gradient(g) => geometric::gradient(p, *g),
            PatternKind::Onion => geometric::onion(p),
            PatternKind::Leopard => geometric::leopard(p),
            PatternKind::Radial => geometric::radial(p),
            PatternKind::Planar => geometric::planar(p),
            PatternKind::Spherical => geometric::spherical(p),
            PatternKind::Cylindrical => geometric::cylindrical(p),
            PatternKind::Boxed => geometric::boxed(p),
            PatternKind::Quilted { c0, c1 } => geometric::quilted(p, *c0, *c1),
            PatternKind::Crackle(c) => c.value(p, generator),
            PatternKind::Cells => cellular::cells(p),
            PatternKind::Ripples => waves::ripples(p, self.waves, self.frequency, self.phase),
            PatternKind::Waves => waves::waves(p, self.waves, self.frequency, self.phase),
            PatternKind::Tiling(n) => tiling::tiling(*n, p),
            PatternKind::Pavement(pv) => pv.value(p),
            PatternKind::Fractal(f) => f.value(p.x, p.y),
            PatternKind::Function(f) => {
                // A failing call (a function povrs cannot evaluate) gives 0.
                let v = f.eval(&[p.x, p.y, p.z]).unwrap_or(0.0);
                if v > 1.0 { v % 1.0 } else { v }
            }
            PatternKind::PigmentPattern(pig) => {
                super::colour::grey_level(pig.colour_on(p, surface).rgb)
            }
            PatternKind::ImagePattern { image, alpha } => image_pattern(image, *alpha, p),
            PatternKind::DensityFile {
                data,
                interpolation,
            } => data.value(p, *interpolation),
            PatternKind::Slope(s) => s.value(p, surface),
            PatternKind::Aoi => surface::aoi(surface),
            PatternKind::Object(o) => o.value(p),
            PatternKind::MaterialMap { image, count } => material_number(image, *count, p),
            PatternKind::Average | PatternKind::Image => 0.0,
        }
    }

    /// The value used for a colour map: raw value, then
    /// `v = fmod(v·frequency + phase, 1.00001)` (made non-negative by `v −= floor(v)`), then
    /// the wave form.
    pub fn value(&self, p: DVec3) -> f64 {
        self.value_on(p, None)
    }

    /// [`Pattern::value`] on `surface`, if any.
    pub fn value_on(&self, p: DVec3, surface: Option<&Surface>) -> f64 {
        let mut v = self.raw_on(p, surface);
        if self.frequency != 0.0 {
            let x = v * self.frequency + self.phase;
            // `fmod(x, y)` is `x` itself when `|x| < y`: the usual case, without the call.
            v = if x.abs() < 1.00001 { x } else { x % 1.00001 };
        }
        if v < 0.0 {
            v -= v.floor();
        }
        match self.wave {
            Wave::Ramp => v,
            Wave::Triangle => triangle_wave(v),
            Wave::Sine => (1.0 + cycloidal(v)) * 0.5,
            Wave::Scallop => cycloidal(v * 0.5).abs(),
            Wave::Cubic => v * v * ((-2.0 * v) + 3.0),
            Wave::Poly(e) => v.powf(e),
        }
    }
}

/// `material_map` (imageutil.cpp): texture 0 off a `once` image; else the palette index
/// at the point, or for an image without a palette `⌊255·red⌋`; a number above the count
/// of textures taken modulo the count, then the last texture for any number past it.
fn material_number(image: &crate::scene::image_map::ImageMap, count: usize, p: DVec3) -> f64 {
    let Some((x, y)) = image.map_pos(p) else {
        return 0.0;
    };
    let mut n = match image.index_at_texel(x, y) {
        Some(i) => i as i64,
        None => (image.colour_at_texel(x, y).rgb.x as f64 * 255.0) as i64,
    };
    let count = count.max(1) as i64;
    if n > count {
        n %= count;
    }
    n.clamp(0, count - 1) as f64
}

/// `image_pattern` (imageutil.cpp): 0 off a `once` image; the image's transmit with
/// `use_alpha` when it has an alpha channel (else its red), otherwise its grey
/// `0.297 r + 0.589 g + 0.114 b`; clipped to [0, 1]. POV-Ray's test for the palette index
/// never holds for an image pattern, so `use_index` reads the grey too.
fn image_pattern(image: &crate::scene::image_map::ImageMap, alpha: bool, p: DVec3) -> f64 {
    let Some((x, y)) = image.map_pos(p) else {
        return 0.0;
    };
    let c = image.colour_at_texel(x, y);
    let v = if alpha {
        if image.has_alpha {
            c.transmit as f64
        } else {
            c.rgb.x as f64
        }
    } else {
        super::colour::grey_level(c.rgb)
    };
    v.clamp(0.0, 1.0)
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
    /// The map used when a pattern has none (pigment.cpp's default maps): black at 0 to
    /// white at 1, except bozo (white, green, blue, red bands), marble (pink to red, black
    /// above 0.9), agate (white to brown), wood (two browns switching at 0.6), radial
    /// (cyan, yellow, magenta, cyan) and mandel of exponent 2 (black inside, then cyan,
    /// yellow, magenta, cyan bands).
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
            PatternKind::Fractal(Fractal {
                kind: FractalKind::Mandel,
                exponent: 2,
                ..
            }) => vec![
                entry(0.001, 0.0, 0.0, 0.0),
                entry(0.001, 0.0, 1.0, 1.0),
                entry(0.012, 1.0, 1.0, 0.0),
                entry(0.015, 1.0, 0.0, 1.0),
                entry(0.1, 0.0, 1.0, 1.0),
            ],
            PatternKind::Wood => vec![
                entry(0.6, 0.666, 0.312, 0.2),
                entry(0.6, 0.4, 0.1333, 0.066),
            ],
            PatternKind::Radial => vec![
                entry(0.0, 0.0, 1.0, 1.0),
                entry(0.333, 1.0, 1.0, 0.0),
                entry(0.666, 1.0, 0.0, 1.0),
                entry(1.0, 0.0, 1.0, 1.0),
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
    fn material_numbers() {
        use crate::scene::image_map::{ImageMap, Interpolation, MapType};
        // Four texels in a row with palette indices 0, 2, 3 and 7.
        let image = ImageMap {
            width: 4,
            height: 1,
            texels: vec![Colour::rgb(0.0, 0.0, 0.0); 4],
            map_type: MapType::Planar,
            interpolation: Interpolation::Nearest,
            once: true,
            opaque: true,
            indices: vec![0, 2, 3, 7],
            palette_len: 8,
            has_alpha: false,
            repeat: (1.0, 1.0),
            offset: (0.0, 0.0),
        };
        let at = |x: f64| material_number(&image, 3, DVec3::new(x, 0.5, 0.0));
        assert_eq!(at(0.1), 0.0);
        assert_eq!(at(0.3), 2.0);
        // The count itself is the last texture; above it, modulo the count.
        assert_eq!(at(0.6), 2.0);
        assert_eq!(at(0.9), 1.0);
        // Off a `once` image: the first texture.
        assert_eq!(at(1.5), 0.0);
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
