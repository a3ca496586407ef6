//! `normal { }`: POV-Ray 3.7's normal perturbation (bump mapping) for `bumps`, `dents`,
//! `wrinkles`, `ripples` and `waves`, with the pattern's transforms and turbulence.

use std::sync::OnceLock;

use glam::DVec3;

use super::noise::{NoiseGenerator, Turbulence, dnoise, noise};
use super::pattern::{Pattern, PatternKind, cycloidal};
use super::transform::Transform;

/// The perturbation function.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum NormalKind {
    /// `bumps`: `n += A·DNoise(T)`.
    Bumps,
    /// `dents`: `n += A·Noise(T)³·DNoise(T)`.
    Dents,
    /// `wrinkles`: `n += A·Σ_{i<10} |DNoise(2^i·T)|/2^i`.
    Wrinkles,
    /// `ripples`: concentric sine waves around ten fixed centres.
    Ripples,
    /// A value pattern (`bozo`, `spotted`, `granite`, `marble`, `agate`) used as a height
    /// field: its slope, sampled at four points around the pattern point.
    Pattern(PatternKind),
    /// `waves`: like ripples with a frequency `f_i` per centre and amplitude `A/f_i`.
    Waves,
}

/// A normal pattern with its amount, modifiers and transform.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Normal {
    /// The perturbation.
    pub kind: NormalKind,
    /// Bump height (default 0.5).
    pub amount: f64,
    /// `turbulence`, applied to the pattern point.
    pub turbulence: Option<Turbulence>,
    /// `frequency` (ripples and waves; default 1).
    pub frequency: f64,
    /// `phase` (ripples and waves; default 0).
    pub phase: f64,
    /// `noise_generator` of the pattern (dents), else the scene's.
    pub noise_generator: Option<NoiseGenerator>,
    /// `no_bump_scale`: the normal is not renormalised in pattern space, so the bumps keep
    /// their size whatever the scale.
    pub no_bump_scale: bool,
    /// Pattern space → world: the normal's transforms, then the texture's and the object's.
    pub transform: Transform,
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
            noise_generator: None,
            no_bump_scale: false,
            transform: Transform::IDENTITY,
        }
    }

    /// The perturbed unit normal at world point `p`, for the unit normal `n0` already turned
    /// towards the ray:
    /// 1. `n = normalize(Mᵀ-map(n0))` into pattern space (`n_i = Σ_j n_j·M[i][j]` in
    ///    POV-Ray's row-vector form; for a scale S, `n_i·S_i`);
    /// 2. `T = P·M⁻¹`, then turbulence;
    /// 3. `n += perturbation(T)`;
    /// 4. `n = normalize(n)`, mapped back with `M⁻¹` (`n_i = Σ_j n_j·M⁻¹[i][j]`), normalised.
    ///
    /// With `no_bump_scale` the normalisations of steps 1 and 4 are skipped; the result is
    /// normalised once at the end.
    pub fn perturb(&self, n0: DVec3, p: DVec3) -> DVec3 {
        let m = &self.transform;
        let into = m.matrix.transpose().transform_vector3(n0.normalize());
        let n = if self.no_bump_scale {
            into
        } else {
            into.normalize()
        };
        let mut t = m.inverse_point(p);
        if let NormalKind::Pattern(kind) = self.kind {
            // Marble uses its turbulence itself.
            t = self.value_pattern(kind).warp(t);
        } else if let Some(turb) = &self.turbulence {
            t = turb.warp(t);
        }
        let n = n + self.offset(t);
        if self.no_bump_scale {
            m.normal(n).normalize()
        } else {
            m.normal(n.normalize()).normalize()
        }
    }

    /// The value pattern of a generic normal, with this normal's modifiers.
    fn value_pattern(&self, kind: PatternKind) -> Pattern {
        let mut pattern = Pattern::new(kind);
        pattern.turbulence = self.turbulence;
        pattern.frequency = self.frequency;
        pattern.phase = self.phase;
        pattern.noise_generator = self.noise_generator;
        pattern
    }

    /// What the pattern adds to the pattern-space normal at pattern point `t`.
    fn offset(&self, t: DVec3) -> DVec3 {
        let a = self.amount;
        match self.kind {
            NormalKind::Bumps => a * dnoise(t),
            NormalKind::Dents => {
                let v = noise(t, self.noise_generator.unwrap_or_default());
                (v * v * v * a) * dnoise(t)
            }
            NormalKind::Wrinkles => {
                let mut r = DVec3::ZERO;
                let mut scale = 1.0;
                for _ in 0..10 {
                    let d = dnoise(t * scale);
                    r += (d / scale).abs();
                    scale *= 2.0;
                }
                a * r
            }
            NormalKind::Pattern(kind) => {
                // Generic normal pattern: the slope of the pattern value sampled 0.02 away
                // along the four directions d_k of a regular tetrahedron,
                // Σ_k −5·A·value(T + 0.02·d_k)·d_k.
                const PYRAMID: [DVec3; 4] = [
                    DVec3::new(0.942809041, -0.333333333, 0.0),
                    DVec3::new(-0.471404521, -0.333333333, 0.816496581),
                    DVec3::new(-0.471404521, -0.333333333, -0.816496581),
                    DVec3::new(0.0, 1.0, 0.0),
                ];
                const DELTA: f64 = 0.02;
                let pattern = self.value_pattern(kind);
                let amount = a * -5.0;
                let mut r = DVec3::ZERO;
                for d in PYRAMID {
                    r += (pattern.value(t + DELTA * d) * amount) * d;
                }
                r
            }
            NormalKind::Ripples | NormalKind::Waves => {
                let waves = wave_sources();
                let count = waves.len() as f64;
                let mut r = DVec3::ZERO;
                for (src, freq) in waves {
                    let d = t - *src;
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

/// The ten wave centres of ripples and waves, `normalize(DNoise(<i, 0, 0>))`, and the
/// per-centre frequencies of waves, `r/32767 + 0.01` with `r` drawn from POV-Ray's 15-bit
/// LCG (seed −560851967); checked against POV-Ray renders.
pub fn wave_sources() -> &'static [(DVec3, f64); 10] {
    static WAVES: OnceLock<[(DVec3, f64); 10]> = OnceLock::new();
    WAVES.get_or_init(|| {
        let mut s: i32 = -560_851_967;
        std::array::from_fn(|i| {
            let src = dnoise(DVec3::new(i as f64, 0.0, 0.0)).normalize();
            s = s.wrapping_mul(1_812_433_253).wrapping_add(12_345);
            let r = (s >> 16) & 0x7FFF;
            (src, r as f64 / 32767.0 + 0.01)
        })
    })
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
