//! Scene-wide settings: language version, gamma handling, ambient light, trace limits.

use glam::Vec3;

/// How POV-Ray treats gamma, decided by `#version` and `assumed_gamma`
/// (POV-Ray 3.7's three modes).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum GammaMode {
    /// Version < 3.7 and no `assumed_gamma`: no gamma handling, linear values written out.
    Legacy,
    /// `assumed_gamma` given with an effective version < 3.7.
    Assumed36(WorkingGamma),
    /// Version ≥ 3.7: `assumed_gamma` or 1.0.
    Assumed37(WorkingGamma),
}

/// The transfer function of the scene's working colour space.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum WorkingGamma {
    /// Power law `x^g` (values within 1% of 1 count as linear).
    Power(f64),
    /// The sRGB curve (`assumed_gamma srgb`).
    Srgb,
}

impl WorkingGamma {
    /// Working value → linear light.
    pub fn decode(&self, x: f32) -> f32 {
        let x = x.max(0.0);
        match *self {
            WorkingGamma::Power(g) if (g - 1.0).abs() <= 0.01 => x,
            WorkingGamma::Power(g) => x.powf(g as f32),
            WorkingGamma::Srgb => srgb_decode(x),
        }
    }
}

/// The sRGB encoding curve: `12.92·x` up to 0.0031308, else `1.055·x^(1/2.4) − 0.055`.
pub fn srgb_encode(x: f32) -> f32 {
    if x <= 0.003_130_8 {
        12.92 * x
    } else {
        1.055 * x.powf(1.0 / 2.4) - 0.055
    }
}

/// Inverse of [`srgb_encode`].
pub fn srgb_decode(x: f32) -> f32 {
    if x <= 0.040_45 {
        x / 12.92
    } else {
        ((x + 0.055) / 1.055).powf(2.4)
    }
}

impl GammaMode {
    /// Maps a working-space channel to the output file's encoding (before clipping):
    /// identity in legacy mode, else `sRGB_encode(decode_G(x))`.
    pub fn encode_output(&self, x: f32) -> f32 {
        match self {
            GammaMode::Legacy => x,
            GammaMode::Assumed36(g) | GammaMode::Assumed37(g) => srgb_encode(g.decode(x)),
        }
    }

    /// Working value → linear light (identity in legacy mode).
    pub fn decode(&self, x: f32) -> f32 {
        match self {
            GammaMode::Legacy => x,
            GammaMode::Assumed36(g) | GammaMode::Assumed37(g) => g.decode(x),
        }
    }

    /// True in the modes where POV-Ray keeps its pre-3.7 rules (opacity from
    /// `f·max(r,g,b) + t`, background transmit forced to 0).
    pub fn pre_37(&self) -> bool {
        !matches!(self, GammaMode::Assumed37(_))
    }
}

/// `global_settings` and other scene-wide values.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GlobalSettings {
    /// Gamma mode.
    pub gamma: GammaMode,
    /// `ambient_light` (default white).
    pub ambient_light: Vec3,
    /// `max_trace_level` (default 5).
    pub max_trace_level: u32,
    /// `adc_bailout` (default 1/255).
    pub adc_bailout: f64,
    /// `irid_wavelength` (default <0.70, 0.52, 0.48>).
    pub irid_wavelength: Vec3,
    /// `noise_generator` (default 2), for what uses noise outside patterns (`irid`).
    pub noise_generator: crate::scene::noise::NoiseGenerator,
}

impl Default for GlobalSettings {
    fn default() -> Self {
        GlobalSettings {
            gamma: GammaMode::Legacy,
            ambient_light: Vec3::ONE,
            max_trace_level: 5,
            adc_bailout: 1.0 / 255.0,
            irid_wavelength: Vec3::new(0.70, 0.52, 0.48),
            noise_generator: crate::scene::noise::NoiseGenerator::default(),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn output_encoding_per_mode() {
        // Values from POV-Ray renders: A37 0.5 → 188/255, legacy 0.5 → 128/255,
        // A37 with assumed_gamma 2.2: 0.25 → 61/255.
        let q = |x: f32| (x.clamp(0.0, 1.0) * 255.0 + 0.5).floor() as u8;
        let a37 = GammaMode::Assumed37(WorkingGamma::Power(1.0));
        assert_eq!(q(a37.encode_output(0.5)), 188);
        assert_eq!(q(GammaMode::Legacy.encode_output(0.5)), 128);
        let g22 = GammaMode::Assumed37(WorkingGamma::Power(2.2));
        assert_eq!(q(g22.encode_output(0.25)), 61);
        assert_eq!(q(g22.encode_output(0.5)), 128);
    }

    #[test]
    fn srgb_round_trip() {
        for x in [0.0f32, 0.001, 0.2, 0.5, 1.0] {
            assert!((srgb_decode(srgb_encode(x)) - x).abs() < 1e-6);
        }
    }
}
