//! Point light sources.

use glam::{DVec3, Vec3};

/// `light_source { <location> color C ... }`: a point light.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LightSource {
    /// World position (after the light's transforms).
    pub location: DVec3,
    /// Colour (single precision as in POV-Ray).
    pub colour: Vec3,
    /// `fade_distance` (0 = no fading).
    pub fade_distance: f64,
    /// `fade_power` (0 = no fading).
    pub fade_power: f64,
    /// `shadowless`: no shadow test and no highlights.
    pub shadowless: bool,
}

impl LightSource {
    /// Distance attenuation factor at distance `d`:
    /// `2 / (1 + (d / fade_distance)^fade_power)` when both are set, else 1.
    pub fn fade(&self, d: f64) -> f64 {
        if self.fade_power > 0.0 && self.fade_distance.abs() > 1e-10 {
            2.0 / (1.0 + (d / self.fade_distance).powf(self.fade_power))
        } else {
            1.0
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fade_is_one_at_half_distance_power_law() {
        let l = LightSource {
            location: DVec3::ZERO,
            colour: Vec3::ONE,
            fade_distance: 2.0,
            fade_power: 2.0,
            shadowless: false,
        };
        // At d = fade_distance the factor is exactly 1; at 2·fade_distance 2/(1+4) = 0.4.
        assert_eq!(l.fade(2.0), 1.0);
        assert!((l.fade(4.0) - 0.4).abs() < 1e-15);
        let unfaded = LightSource {
            fade_power: 0.0,
            ..l
        };
        assert_eq!(unfaded.fade(100.0), 1.0);
    }
}
