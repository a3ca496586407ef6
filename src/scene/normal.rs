//! `normal { }`: POV-Ray 3.7's normal perturbation (bump mapping), as `Perturb_Normal` in
//! normal.cpp: the patterns with their own perturbation (`bumps`, `dents`, `wrinkles`,
//! `ripples`, `waves`, `quilted`, `facets`) and the generic slope of any other pattern, with
//! the pattern's transforms and turbulence.

use glam::DVec3;

use super::image_map::ImageMap;
use super::noise::{NoiseGenerator, Turbulence, dnoise, noise};
use super::pattern::cellular::{knight_offsets, pick_in_cube};
use super::pattern::geometric::quilted_vector;
use super::pattern::warp::Warp;
use super::pattern::waves::{DEFAULT_WAVES, wave_sources};
use super::pattern::{Pattern, PatternKind, Surface, Wave, cycloidal};
use super::transform::Transform;

/// `facets` and its modifiers.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Facets {
    /// `size F` (default 0.1): the cell size.
    pub size: f64,
    /// `coords F` (default 0): 0 facets the normal itself; otherwise cells in space and
    /// this much of the noise perturbation.
    pub coords: f64,
    /// `metric M` (default 2).
    pub metric: f64,
}

impl Default for Facets {
    fn default() -> Self {
        Facets {
            size: 0.1,
            coords: 0.0,
            metric: 2.0,
        }
    }
}

/// The perturbation function.
#[derive(Debug, Clone, PartialEq)]
pub enum NormalKind {
    /// `bumps`: `n += A·DNoise(T)`.
    Bumps,
    /// `dents`: `n += A·Noise(T)³·DNoise(T)`.
    Dents,
    /// `wrinkles`: `n += A·Σ_{i<10} |DNoise(2^i·T)|/2^i`.
    Wrinkles,
    /// `ripples`: concentric sine waves around the wave sources.
    Ripples,
    /// `waves`: like ripples with a frequency `f_i` per centre and amplitude `A/f_i`.
    Waves,
    /// `quilted`: `n += A·quilted_vector(T)`.
    Quilted {
        /// `control0` (default 1).
        c0: f64,
        /// `control1` (default 1).
        c1: f64,
    },
    /// `facets`: the normal replaced by (or perturbed towards) the nearest cell point.
    Facets(Facets),
    /// `bump_map`: the slope of an image's grey (or palette index) under three texels.
    BumpMap {
        /// The image, read without gamma handling unless a `gamma` is given.
        image: std::sync::Arc<ImageMap>,
        /// `use_index`: heights from the palette indices of a palette image.
        use_index: bool,
    },
    /// Any other pattern used as a height field: its slope, sampled at four points around
    /// the pattern point.
    Pattern(PatternKind),
}

/// A normal pattern with its amount, modifiers and transform.
#[derive(Debug, Clone, PartialEq)]
pub struct Normal {
    /// The perturbation.
    pub kind: NormalKind,
    /// Bump height (default 0.5).
    pub amount: f64,
    /// `turbulence`, applied to the pattern point.
    pub turbulence: Option<Turbulence>,
    /// `frequency` (ripples, waves and generic patterns; default 1).
    pub frequency: f64,
    /// `phase` (ripples, waves and generic patterns; default 0).
    pub phase: f64,
    /// A wave form given to a generic pattern (else the pattern's default).
    pub wave: Option<Wave>,
    /// `accuracy` of a generic pattern: the sampling distance, kept in single precision
    /// (default 0.02).
    pub delta: f64,
    /// `noise_generator` of the pattern (dents), else the scene's.
    pub noise_generator: Option<NoiseGenerator>,
    /// The scene's `number_of_waves` (resolved when the scene is built).
    pub waves: u32,
    /// `no_bump_scale`: the normal is not renormalised in pattern space, so the bumps keep
    /// their size whatever the scale.
    pub no_bump_scale: bool,
    /// Pattern space → world: the normal's transforms after its last warp, then the
    /// texture's and the object's.
    pub transform: Transform,
    /// The warps (and the transforms between them), applied after `transform`.
    pub warps: Vec<Warp>,
    /// `slope_map`: `(value, <height, slope>)` entries (values in single precision, as
    /// POV-Ray stores them) that reshape a generic pattern's value; empty for none.
    pub slope_map: Vec<(f32, [f64; 2])>,
    /// `normal_map`, the normals of a block pattern (entries at 0, 1, 2, …) or the
    /// weighted normals of an `average`: the normals around the pattern value perturb the
    /// normal at the pattern point and are blended; empty for none. Each keeps only its own
    /// transforms (POV-Ray moves the outer normal alone with its texture).
    pub map: Vec<(f32, Normal)>,
}

impl Normal {
    /// A normal pattern with POV-Ray's defaults.
    pub fn new(kind: NormalKind) -> Self {
        Normal {
            kind,
            amount: 0.5,
            turbulence: None,
            frequency: 1.0,
            phase: 0.0,
            wave: None,
            delta: 0.02f32 as f64,
            noise_generator: None,
            waves: DEFAULT_WAVES,
            no_bump_scale: false,
            transform: Transform::IDENTITY,
            warps: Vec::new(),
            slope_map: Vec::new(),
            map: Vec::new(),
        }
    }

    /// The perturbed unit normal at world point `p`, for the unit normal `n0` already turned
    /// towards the ray:
    /// 1. `n = normalize(Mᵀ-map(n0))` into pattern space (`n_i = Σ_j n_j·M[i][j]` in
    ///    POV-Ray's row-vector form; for a scale S, `n_i·S_i`);
    /// 2. `T = P·M⁻¹`, then turbulence;
    /// 3. `n = perturbation(n, T)`;
    /// 4. `n = normalize(n)`, mapped back with `M⁻¹` (`n_i = Σ_j n_j·M⁻¹[i][j]`), normalised.
    ///
    /// With `no_bump_scale` the normalisations of steps 1 and 4 are skipped; the result is
    /// normalised once at the end.
    pub fn perturb(&self, n0: DVec3, p: DVec3) -> DVec3 {
        self.perturb_on(n0, p, None)
    }

    /// [`Normal::perturb`] on `surface`, if any (what a `slope` or `aoi` pattern of the
    /// normal sees).
    pub fn perturb_on(&self, n0: DVec3, p: DVec3, surface: Option<&Surface>) -> DVec3 {
        let m = &self.transform;
        // Into pattern space (`Warp_Normal`): the front transform, then the transforms
        // between warps.
        let mut into = m.matrix.transpose().transform_vector3(n0.normalize());
        for w in &self.warps {
            if let Warp::Transform(tr) = w {
                into = tr.matrix.transpose().transform_vector3(into);
            }
        }
        let n = if self.no_bump_scale {
            into
        } else {
            into.normalize()
        };
        let mut t = m.inverse_point(p);
        for w in &self.warps {
            t = w.apply(t);
        }
        if let NormalKind::Pattern(kind) = &self.kind {
            // Marble and wood use their turbulence themselves.
            t = self.value_pattern(kind).warp(t);
        } else if let Some(turb) = &self.turbulence {
            t = turb.warp(t);
        }
        let mut n = if self.map.is_empty() {
            self.perturbed(n, t, surface)
        } else {
            self.perturbed_by_map(n, t, surface)
        };
        if !self.no_bump_scale {
            n = n.normalize();
        }
        // Back to world space (`UnWarp_Normal`): the list from its end.
        for w in self.warps.iter().rev() {
            if let Warp::Transform(tr) = w {
                n = tr.normal(n);
            }
        }
        m.normal(n).normalize()
    }

    /// The pattern-space normal `n` perturbed at pattern point `t` by the normals of the
    /// map: for `average`, `Σ w_i·n_i / Σ w_i` with every entry's perturbation (weights and
    /// sums in single precision, as `Do_Average_Normals`); otherwise the entry at or below
    /// the pattern value, or the linear blend `(1 − f)·n_prev + f·n_cur` of the two around
    /// it (the `normal_map` branch of `Perturb_Normal`).
    ///
    /// The entries are chained as POV-Ray chains them through `PNormal`: each call of
    /// `Perturb_Normal` leaves its result there, so the patterns of an entry (a `slope`,
    /// say) see the normal the entry before it made: in an `average`, the previous entry's;
    /// in a map, the entry below the value sees the one above it, which is perturbed first.
    fn perturbed_by_map(&self, n: DVec3, t: DVec3, surface: Option<&Surface>) -> DVec3 {
        let NormalKind::Pattern(kind) = &self.kind else {
            return self.perturbed(n, t, surface);
        };
        // What the next entry sees of the surface: its normal is the last entry's result.
        let after = |r: DVec3| surface.map(|s| Surface { normal: r, ..*s });
        if *kind == PatternKind::Average {
            let mut sum = DVec3::ZERO;
            let mut total = 0.0f32;
            let mut seen = surface.copied();
            for (w, sub) in &self.map {
                let r = sub.perturb_on(n, t, seen.as_ref());
                seen = after(r);
                sum += *w as f64 * r;
                total += *w;
            }
            return sum / total as f64;
        }
        let v = self.value_pattern(kind).value_on(t, surface);
        let Some((prev, cur)) = crate::scene::texture::search_blend_map(&self.map, v) else {
            return n;
        };
        let c = self.map[cur].1.perturb_on(n, t, surface);
        if prev == cur {
            return c;
        }
        let p = self.map[prev].1.perturb_on(n, t, after(c).as_ref());
        let f = (v - self.map[prev].0 as f64) / (self.map[cur].0 as f64 - self.map[prev].0 as f64);
        (1.0 - f) * p + f * c
    }

    /// The value pattern of a generic normal, with this normal's modifiers.
    fn value_pattern(&self, kind: &PatternKind) -> Pattern {
        let mut pattern = Pattern::new(kind.clone());
        pattern.turbulence = self.turbulence;
        pattern.frequency = self.frequency;
        pattern.phase = self.phase;
        if let Some(w) = self.wave {
            pattern.wave = w;
        }
        pattern.noise_generator = self.noise_generator;
        pattern.waves = self.waves;
        pattern
    }

    /// The pattern-space normal `n` perturbed at pattern point `t`.
    fn perturbed(&self, n: DVec3, t: DVec3, surface: Option<&Surface>) -> DVec3 {
        let a = self.amount;
        match &self.kind {
            NormalKind::Bumps => n + a * dnoise(t),
            NormalKind::Dents => {
                let v = noise(t, self.noise_generator.unwrap_or_default());
                n + (v * v * v * a) * dnoise(t)
            }
            NormalKind::Wrinkles => {
                let mut r = DVec3::ZERO;
                let mut scale = 1.0;
                for _ in 0..10 {
                    let d = dnoise(t * scale);
                    r += (d / scale).abs();
                    scale *= 2.0;
                }
                n + a * r
            }
            NormalKind::Quilted { c0, c1 } => n + a * quilted_vector(t, *c0, *c1),
            NormalKind::Facets(f) => facets(f, n, t),
            NormalKind::BumpMap { image, use_index } => bump_map(image, *use_index, a, n, t),
            NormalKind::Pattern(kind) => {
                // Generic normal pattern: the slope of the pattern value sampled `delta`
                // away along the four directions d_k of a regular tetrahedron,
                // Σ_k −5·A·(0.02/δ)·value(T + δ·d_k)·d_k.
                const PYRAMID: [DVec3; 4] = [
                    DVec3::new(0.942809041, -0.333333333, 0.0),
                    DVec3::new(-0.471404521, -0.333333333, 0.816496581),
                    DVec3::new(-0.471404521, -0.333333333, -0.816496581),
                    DVec3::new(0.0, 1.0, 0.0),
                ];
                let pattern = self.value_pattern(kind);
                let mut amount = a * -5.0;
                amount *= 0.02 / self.delta;
                let mut r = n;
                for d in PYRAMID {
                    let v = self.slope(pattern.value_on(t + self.delta * d, surface));
                    r += (v * amount) * d;
                }
                r
            }
            NormalKind::Ripples | NormalKind::Waves => {
                let count = self.waves as f64;
                let mut r = n;
                for (src, freq) in wave_sources(self.waves) {
                    let d = t - src;
                    let mut len = d.length();
                    if len == 0.0 {
                        len = 1.0;
                    }
                    let index = if self.kind == NormalKind::Ripples {
                        len * self.frequency + self.phase
                    } else {
                        len * self.frequency * freq + self.phase
                    };
                    // Waves: the amplitude of each centre is inversely proportional to its
                    // frequency.
                    let s = if self.kind == NormalKind::Waves {
                        cycloidal(index) * a / freq
                    } else {
                        cycloidal(index) * a
                    };
                    r += (s / (len * count)) * d;
                }
                r
            }
        }
    }
}

impl Normal {
    /// `Do_Slope_Map`: the value unchanged without a slope map; else the height of the
    /// map's entry at or around `v`, a Hermite cubic between two entries' heights and
    /// slopes.
    fn slope(&self, v: f64) -> f64 {
        let m = &self.slope_map;
        // `Search_Blend_Map`.
        let Some((p, i)) = crate::scene::texture::search_blend_map(m, v) else {
            return v;
        };
        let (prev, cur) = (&m[p], &m[i]);
        if p == i {
            return cur.1[0];
        }
        let t = (v - prev.0 as f64) / (cur.0 as f64 - prev.0 as f64);
        hermite_cubic(t, prev.1, cur.1)
    }
}

/// `Hermite_Cubic`: the cubic from height `a[0]` with slope `a[1]` to `b[0]` with slope
/// `b[1]` over [0, 1], summed as POV-Ray writes it.
fn hermite_cubic(t: f64, a: [f64; 2], b: [f64; 2]) -> f64 {
    let tt = t * t;
    let ttt = tt * t;
    let mut rv = ttt * (a[1] + b[1] + 2.0 * (a[0] - b[0]));
    rv += -tt * (2.0 * a[1] + b[1] + 3.0 * (a[0] - b[0]));
    rv += t * a[1] + a[0];
    rv
}

/// `bump_map` (imageutil.cpp): with the texel point `(x, y)` of `t` and the two texels
/// `(x − 1, y + 1)`, `(x + 1, y + 1)` (wrapped once), heights `h = A·grey` (or `A·index`
/// with `use_index` on a palette image) make the triangle `(0, h₁, 0)`, `(−1, h₂, 1)`,
/// `(1, h₃, 1)`; its unit normal `b` is carried onto the frame `x' = n × ŷ / |n × ŷ|`,
/// `y' = n`, `z' = normalize(x' × y')` as `b.x·x' + b.y·y' − b.z·z'`. Off a `once`
/// image the normal is left as it is.
fn bump_map(image: &ImageMap, use_index: bool, a: f64, n: DVec3, t: DVec3) -> DVec3 {
    const EPSILON: f64 = 1e-10;
    let Some((mut x, mut y)) = image.map_pos(t) else {
        return n;
    };
    let (w, h) = (image.width as f64, image.height as f64);
    let wrap_once = |v: f64, m: f64| {
        if v < 0.0 {
            v + m
        } else if v >= m {
            v - m
        } else {
            v
        }
    };
    let mut samples = [(0.0, None); 3];
    let grey = |c: super::colour::Colour| super::colour::grey_level(c.rgb);
    let sample = |x: f64, y: f64| {
        let c = image.colour_at_texel(x, y);
        (grey(c), image.index_at_texel(x, y))
    };
    samples[0] = sample(x, y);
    x = wrap_once(x - 1.0, w);
    y = wrap_once(y + 1.0, h);
    samples[1] = sample(x, y);
    x = wrap_once(x + 2.0, w);
    samples[2] = sample(x, y);
    let by_index = use_index && samples.iter().all(|s| s.1.is_some());
    let height = |k: usize| {
        if by_index {
            a * samples[k].1.unwrap_or(0.0)
        } else {
            a * samples[k].0
        }
    };
    let p1 = DVec3::new(0.0, height(0), 0.0);
    let p2 = DVec3::new(-1.0, height(1), 1.0);
    let p3 = DVec3::new(1.0, height(2), 1.0);
    let bump = (p3 - p2).cross(p1 - p2).normalize();
    let mut yp = n;
    let mut xp = yp.cross(DVec3::Y);
    let mut len = xp.length();
    if len < EPSILON {
        yp = if (n.y - 1.0).abs() < EPSILON {
            DVec3::Y
        } else {
            -DVec3::Y
        };
        xp = DVec3::X;
        len = 1.0;
    }
    xp *= 1.0 / len;
    let zp = xp.cross(yp).normalize();
    (xp * bump.x + yp * bump.y) + -(zp * bump.z)
}

/// Facets (`facets` in normal.cpp): with `tv` the pattern point (`coords` ≠ 0) or the unit
/// normal (`coords` = 0), scaled by `1/size`, the nearest of the random points of the 81
/// cubes around `tv` (by `metric`; metric 1 sums the signed components, as POV-Ray does)
/// replaces the normal, or, with `coords`, the normal gets `coords` times the part of
/// `DNoise(nearest)` across it.
fn facets(f: &Facets, n: DVec3, t: DVec3) -> DVec3 {
    let n = n.normalize();
    let tv = if f.coords != 0.0 { t } else { n };
    let scale = if f.size < 1e-6 { 1e6 } else { 1.0 / f.size };
    let tv = tv * scale;
    let measure = |d: DVec3| {
        if f.metric == 2.0 {
            d.x * d.x + d.y * d.y + d.z * d.z
        } else if f.metric == 1.0 {
            d.x + d.y + d.z
        } else {
            d.x.abs().powf(f.metric) + d.y.abs().powf(f.metric) + d.z.abs().powf(f.metric)
        }
    };
    let mut best = DVec3::ZERO;
    let mut min = f64::INFINITY;
    for (i, o) in knight_offsets().iter().enumerate() {
        let add = DVec3::new(o[0] as f64, o[1] as f64, o[2] as f64);
        let (q, _) = pick_in_cube(tv + add);
        let s = measure(q - tv);
        if i == 0 || s < min {
            min = s;
            best = q;
        }
    }
    if f.coords != 0.0 {
        let pert = dnoise(best);
        let along = pert.x * n.x + pert.y * n.y + pert.z * n.z;
        let pert = pert - n * along;
        n + f.coords * pert
    } else {
        best
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sdl::ast::TransformOp;

    #[test]
    fn bumps_follow_the_published_steps() {
        // Uniform scale S: pattern point P/S, normal unchanged in direction by the maps.
        let mut b = Normal::new(NormalKind::Bumps);
        b.amount = 0.3;
        b.transform = Transform::from_op(&TransformOp::Scale(DVec3::splat(0.2)));
        let p = DVec3::new(0.06, 0.14, 0.02);
        let n0 = DVec3::new(0.0, 0.0, -1.0);
        let expected = (n0 + 0.3 * dnoise(p / 0.2)).normalize();
        assert!((b.perturb(n0, p) - expected).length() < 1e-12);
    }

    #[test]
    fn non_uniform_scale_maps_the_normal_both_ways() {
        let mut b = Normal::new(NormalKind::Bumps);
        let s = DVec3::new(2.0, 1.0, 0.5);
        b.transform = Transform::from_op(&TransformOp::Scale(s));
        let p = DVec3::new(0.3, 0.7, 0.1);
        let n0 = DVec3::new(0.6, 0.0, 0.8);
        let n = (n0 * s).normalize() + 0.5 * dnoise(p / s);
        let expected = (n.normalize() / s).normalize();
        assert!((b.perturb(n0, p) - expected).length() < 1e-12);
    }
}
