//! Colours as POV-Ray keeps them: single-precision red, green, blue, filter and transmit.

use glam::Vec3;

/// A five-channel colour (`rgbft`), stored in `f32` as POV-Ray does.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Colour {
    /// Red, green, blue in working space (not clamped).
    pub rgb: Vec3,
    /// Filtering transparency (tints what is behind by the colour).
    pub filter: f32,
    /// Non-filtering transparency.
    pub transmit: f32,
}

impl Colour {
    /// An opaque colour.
    pub fn rgb(r: f32, g: f32, b: f32) -> Self {
        Colour {
            rgb: Vec3::new(r, g, b),
            filter: 0.0,
            transmit: 0.0,
        }
    }

    /// Converts parsed (double) channels to POV-Ray's single precision.
    pub fn from_channels(c: [f64; 5]) -> Self {
        Colour {
            rgb: Vec3::new(c[0] as f32, c[1] as f32, c[2] as f32),
            filter: c[3] as f32,
            transmit: c[4] as f32,
        }
    }

    /// What light passing through this colour is multiplied by: `C·filter + transmit`
    /// (POV-Ray's filter colour of a surface in a shadow or transparency ray).
    pub fn filter_colour(&self) -> Vec3 {
        self.rgb * self.filter + Vec3::splat(self.transmit)
    }

    /// True when the colour lets no light through (no filter, no transmit).
    pub fn is_opaque(&self) -> bool {
        self.filter == 0.0 && self.transmit == 0.0
    }
}

/// A colour scaled by a double-precision factor as POV-Ray's `RGBColour * DBL` does it:
/// each channel is widened to `f64`, multiplied by `k` and rounded back to `f32` once,
/// `float(double(c) · k)`. Rounding `k` to `f32` first and multiplying in single precision
/// differs from this in the last bit now and then.
pub fn scale(c: Vec3, k: f64) -> Vec3 {
    Vec3::new(
        (f64::from(c.x) * k) as f32,
        (f64::from(c.y) * k) as f32,
        (f64::from(c.z) * k) as f32,
    )
}

/// POV-Ray's grey weighting `0.297 R + 0.589 G + 0.114 B`, used for transparency amounts.
pub fn greyscale(c: Vec3) -> f32 {
    0.297 * c.x + 0.589 * c.y + 0.114 * c.z
}

/// POV-Ray's `Colour::greyscale()` of a pattern's or image's colour: the same weights in
/// double precision, the sum rounded to single precision.
pub fn grey_level(c: Vec3) -> f64 {
    (0.297 * c.x as f64 + 0.589 * c.y as f64 + 0.114 * c.z as f64) as f32 as f64
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn scale_rounds_once() {
        // 0.7 · 0.10000000533: rounding the factor to f32 first gives another f32.
        let c = Vec3::splat(0.7);
        let k = 0.100_000_005_33;
        let once = scale(c, k).x;
        assert_eq!(once, (0.7f32 as f64 * k) as f32);
        assert_ne!(once, 0.7f32 * k as f32);
        assert_eq!(scale(c, 2.0), Vec3::splat(1.4));
    }
}
