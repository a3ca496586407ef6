//! Spectral bands for `dispersion`: a refracted ray split into bands of wavelength, each
//! bent by its own index of refraction and tinted by its hue (POV-Ray's `SpectralBand`,
//! spectral.h and spectral.cpp).

use glam::Vec3;

use crate::scene::colour::scale;

/// Shortest wavelength, extreme violet (nm).
const VIOLET: f64 = 380.0;
/// Longest wavelength, extreme red (nm).
const RED: f64 = 730.0;
/// The whole visible band (nm).
const BANDWIDTH: f64 = RED - VIOLET;
/// The middle of the visible band, where the index of refraction is the nominal one.
const CENTER: f64 = (VIOLET + RED) / 2.0;

/// Wavelength of the first entry of [`HUE_INTEGRAL`] (nm) and the step between entries.
const HUE_BASE: f64 = 375.0;
const HUE_STEP: f64 = 5.0;

/// The hue integrated over wavelength from [`HUE_BASE`], every [`HUE_STEP`] nm: the table
/// POV-Ray 3.7 uses (its third variant, from the formula of earlier versions).
const HUE_INTEGRAL: [[f32; 3]; 74] = [
    [0.0000, 0.0000, 0.0000],
    [0.0009, 0.0000, 0.0038],
    [0.0029, 0.0000, 0.0113],
    [0.0058, 0.0000, 0.0222],
    [0.0094, 0.0000, 0.0363],
    [0.0135, 0.0000, 0.0534],
    [0.0178, 0.0000, 0.0734],
    [0.0223, 0.0000, 0.0960],
    [0.0267, 0.0000, 0.1210],
    [0.0308, 0.0000, 0.1482],
    [0.0344, 0.0000, 0.1775],
    [0.0374, 0.0000, 0.2085],
    [0.0394, 0.0000, 0.2412],
    [0.0404, 0.0000, 0.2753],
    [0.0404, 0.0000, 0.3106],
    [0.0404, 0.0000, 0.3470],
    [0.0404, 0.0000, 0.3841],
    [0.0404, 0.0000, 0.4219],
    [0.0404, 0.0000, 0.4600],
    [0.0404, 0.0000, 0.4984],
    [0.0404, 0.0000, 0.5368],
    [0.0404, 0.0000, 0.5750],
    [0.0404, 0.0000, 0.6128],
    [0.0404, 0.0000, 0.6500],
    [0.0404, 0.0000, 0.6864],
    [0.0404, 0.0045, 0.7218],
    [0.0404, 0.0131, 0.7560],
    [0.0404, 0.0256, 0.7888],
    [0.0404, 0.0417, 0.8200],
    [0.0404, 0.0612, 0.8494],
    [0.0404, 0.0839, 0.8768],
    [0.0404, 0.1095, 0.9020],
    [0.0404, 0.1378, 0.9248],
    [0.0404, 0.1684, 0.9449],
    [0.0404, 0.2013, 0.9623],
    [0.0404, 0.2360, 0.9767],
    [0.0404, 0.2724, 0.9878],
    [0.0404, 0.3102, 0.9956],
    [0.0404, 0.3492, 0.9997],
    [0.0404, 0.3891, 1.0000],
    [0.0429, 0.4297, 1.0000],
    [0.0502, 0.4707, 1.0000],
    [0.0620, 0.5119, 1.0000],
    [0.0780, 0.5530, 1.0000],
    [0.0979, 0.5937, 1.0000],
    [0.1215, 0.6340, 1.0000],
    [0.1483, 0.6733, 1.0000],
    [0.1781, 0.7117, 1.0000],
    [0.2105, 0.7487, 1.0000],
    [0.2454, 0.7841, 1.0000],
    [0.2823, 0.8178, 1.0000],
    [0.3210, 0.8494, 1.0000],
    [0.3611, 0.8786, 1.0000],
    [0.4024, 0.9054, 1.0000],
    [0.4446, 0.9293, 1.0000],
    [0.4873, 0.9501, 1.0000],
    [0.5302, 0.9677, 1.0000],
    [0.5731, 0.9817, 1.0000],
    [0.6155, 0.9919, 1.0000],
    [0.6573, 0.9981, 1.0000],
    [0.6982, 1.0000, 1.0000],
    [0.7377, 1.0000, 1.0000],
    [0.7756, 1.0000, 1.0000],
    [0.8116, 1.0000, 1.0000],
    [0.8454, 1.0000, 1.0000],
    [0.8767, 1.0000, 1.0000],
    [0.9052, 1.0000, 1.0000],
    [0.9306, 1.0000, 1.0000],
    [0.9525, 1.0000, 1.0000],
    [0.9707, 1.0000, 1.0000],
    [0.9849, 1.0000, 1.0000],
    [0.9947, 1.0000, 1.0000],
    [0.9998, 1.0000, 1.0000],
    [1.0000, 1.0000, 1.0000],
];

/// One band of wavelengths, in single precision as POV-Ray keeps it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SpectralBand {
    /// Peak wavelength (nm).
    pub wavelength: f32,
    /// Width (nm).
    pub bandwidth: f32,
}

impl SpectralBand {
    /// Band `band` of `bands` equal bands from violet to red.
    pub fn nth(band: u32, bands: u32) -> SpectralBand {
        SpectralBand {
            wavelength: (VIOLET + BANDWIDTH * ((band as f32 as f64 + 0.5) / bands as f32 as f64))
                as f32,
            bandwidth: (BANDWIDTH / bands as f32 as f64) as f32,
        }
    }

    /// The index of refraction in this band for a nominal index and dispersion:
    /// `ior · dispersion^(−(λ − centre)/bandwidth)`.
    pub fn ior(&self, ior: f64, dispersion: f64) -> f64 {
        ior * dispersion.powf(-(self.wavelength as f64 - CENTER) / BANDWIDTH)
    }

    /// The band's colour: the hue integral across the band, scaled to the whole band.
    pub fn hue(&self) -> Vec3 {
        let half = self.bandwidth / 2.0;
        let d = hue_integral((self.wavelength + half) as f64)
            - hue_integral((self.wavelength - half) as f64);
        scale(d, BANDWIDTH / self.bandwidth as f64)
    }
}

/// The hue integral at a wavelength, interpolated linearly in the table.
fn hue_integral(wavelength: f64) -> Vec3 {
    let last = (HUE_INTEGRAL.len() - 1) as f64;
    let mut offset = ((wavelength - HUE_BASE) / HUE_STEP).clamp(0.0, last);
    let i = (offset as usize).min(HUE_INTEGRAL.len() - 2);
    offset -= i as f64;
    let a = Vec3::from_array(HUE_INTEGRAL[i]);
    let b = Vec3::from_array(HUE_INTEGRAL[i + 1]);
    scale(a, 1.0 - offset) + scale(b, offset)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bands_cover_the_spectrum() {
        let first = SpectralBand::nth(0, 7);
        let last = SpectralBand::nth(6, 7);
        assert!((first.wavelength - 405.0).abs() < 1e-3);
        assert!((last.wavelength - 705.0).abs() < 1e-3);
        // The centre band keeps the nominal index; violet bends more.
        assert!((SpectralBand::nth(3, 7).ior(1.5, 1.1) - 1.5).abs() < 1e-6);
        assert!(first.ior(1.5, 1.1) > 1.5);
        // The hues of all bands add up to about white times the number of bands.
        let sum: Vec3 = (0..7).map(|i| SpectralBand::nth(i, 7).hue()).sum();
        assert!((sum / 7.0 - Vec3::ONE).abs().max_element() < 0.05, "{sum}");
    }
}
