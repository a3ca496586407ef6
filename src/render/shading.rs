//! POV-Ray 3.7's local lighting formulas, as small pure functions so they can be checked
//! against hand-computed values. Geometry in `f64`, colours in `f32`, as POV-Ray does.

use glam::{DVec3, Vec3};

use crate::scene::colour::scale;
use crate::scene::noise::Turbulence;
use crate::scene::settings::GlobalSettings;
use crate::scene::texture::Finish;

/// Diffuse intensity factor `|N·L|^brilliance · (diffuse · att)` (POV-Ray
/// `ComputeDiffuseColour`, `intensity *= diffuse * attenuation`, so the two factors are
/// multiplied first; the power is skipped when brilliance is 1).
pub fn diffuse_intensity(cos_nl: f64, brilliance: f32, diffuse: f32, att: f64) -> f64 {
    // `fabs`: a `double_illuminate` surface is lit from behind as from the front.
    let mut i = cos_nl.abs();
    if brilliance != 1.0 {
        i = i.powf(brilliance as f64);
    }
    i * (diffuse as f64 * att)
}

/// Phong highlight intensity `phong · (R·L)^phong_size` with `R = I − 2(I·N)N` the mirror
/// of the eye ray; zero when `R·L ≤ 0`, and cut below 0.0008 for sizes ≥ 60
/// (POV-Ray `ComputePhongColour`).
pub fn phong_intensity(eye: DVec3, normal: DVec3, light: DVec3, phong: f32, size: f32) -> f64 {
    let k = -2.0 * eye.dot(normal);
    let reflected = eye + k * normal;
    let c = reflected.dot(light);
    if c > 0.0 && (size < 60.0 || c > 0.0008) {
        phong as f64 * c.powf(size as f64)
    } else {
        0.0
    }
}

/// Specular (Blinn half-vector) intensity `specular · (H·N/|H|)^(1/roughness)` with
/// `H = (L − I)/2` (POV-Ray `ComputeSpecularColour`).
pub fn specular_intensity(
    eye: DVec3,
    normal: DVec3,
    light: DVec3,
    specular: f32,
    exponent: f32,
) -> f64 {
    let half = (light - eye) * 0.5;
    let len = half.length();
    if len <= 0.0 {
        return 0.0;
    }
    let c = half.dot(normal) / len;
    if c > 0.0 {
        specular as f64 * c.powf(exponent as f64)
    } else {
        0.0
    }
}

/// Highlight colour: the light colour, tinted towards the surface colour by `metallic`
/// with POV-Ray's Fresnel-like falloff:
/// `x = |acos(N·L)|/(π/2)`, `F = clamp(0.014567225/(x − 1.12)² − 0.011612903, 0, 1)`,
/// `K = Lc · (1 + m·(1 − F)·(C − 1))`, the product `m·(1 − F)·(C − 1)` formed per channel
/// in double precision and rounded to `f32` once.
pub fn highlight_colour(light: Vec3, surface: Vec3, metallic: f32, cos_nl: f64) -> Vec3 {
    if metallic <= 0.0 {
        return light;
    }
    let x = cos_nl.clamp(-1.0, 1.0).acos().abs() / std::f64::consts::FRAC_PI_2;
    let f = (0.014567225 / ((x - 1.12) * (x - 1.12)) - 0.011612903).clamp(0.0, 1.0);
    // `(m·(1 − F))` stays a double; `double · RGBColour` rounds each channel once.
    let k = metallic as f64 * (1.0 - f);
    light * (Vec3::ONE + scale(surface - Vec3::ONE, k))
}

/// Reflectivity tinted by the surface colour for `reflection { metallic }`, with the
/// same Fresnel-like falloff as [`highlight_colour`] at the angle of incidence:
/// `R · (1 + m·(1 − F)·(C − 1))` per channel in double precision, rounded once
/// (POV-Ray `ComputeLightedTexture`). A cosine just past 1 gives `F = 0`, as POV-Ray's
/// `min(1, max(0, NaN))` does.
pub fn metallic_tint(reflec: Vec3, surface: Vec3, metallic: f32, cos_i: f64) -> Vec3 {
    let x = cos_i.acos().abs() / std::f64::consts::FRAC_PI_2;
    let f = 0.014567225 / ((x - 1.12) * (x - 1.12)) - 0.011612903;
    let f = if f > 0.0 { f.min(1.0) } else { 0.0 };
    let k = metallic as f64 * (1.0 - f);
    let tint = |r: f32, c: f32| (r as f64 * (1.0 + k * (c as f64 - 1.0))) as f32;
    Vec3::new(
        tint(reflec.x, surface.x),
        tint(reflec.y, surface.y),
        tint(reflec.z, surface.z),
    )
}

/// Thin-film interference of `irid`, as a factor on a colour (POV-Ray
/// `ComputeIridColour`): the film thickness, varied by turbulence (5 octaves, ω 0.5,
/// λ 2) at `p` when `irid { turbulence }` is set, gives the phase
/// `2π·thickness·(|N·L| + |N·E|)`, and each channel is scaled by
/// `1 + irid·cos(phase/wavelength)` with the `irid_wavelength` of that channel.
pub fn irid_factor(
    finish: &Finish,
    settings: &GlobalSettings,
    light: DVec3,
    eye: DVec3,
    n: DVec3,
    p: DVec3,
) -> Vec3 {
    let mut film = finish.irid_thickness as f64;
    if finish.irid_turbulence != 0.0 {
        let turb = Turbulence {
            octaves: 5,
            omega: 0.5,
            lambda: 2.0,
            ..Turbulence::default()
        };
        let noise = 2.0 * turb.scalar(p, settings.noise_generator) - 1.0;
        film *= 1.0 + noise * finish.irid_turbulence as f64;
    }
    let phase = 2.0 * std::f64::consts::PI * film * (n.dot(light).abs() + n.dot(eye).abs());
    let irid = finish.irid as f64;
    let wl = settings.irid_wavelength;
    let f = |w: f32| (1.0 + irid * (phase / w as f64).cos()) as f32;
    Vec3::new(f(wl.x), f(wl.y), f(wl.z))
}

/// Share of a surface's own colour that is opaque: `1 − f − t` in 3.7 mode,
/// `1 − (f·max(r,g,b) + t)` in the earlier modes.
pub fn opacity(rgb: Vec3, filter: f32, transmit: f32, pre_37: bool) -> f32 {
    if pre_37 {
        1.0 - (filter * rgb.max_element() + transmit)
    } else {
        1.0 - filter - transmit
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn diffuse_by_hand() {
        // cos 0.5, brilliance 2 -> 0.25; times diffuse 0.6 -> 0.15.
        let v = diffuse_intensity(0.5, 2.0, 0.6, 1.0);
        assert!((v - 0.25 * 0.6f32 as f64).abs() < 1e-12);
        assert_eq!(diffuse_intensity(0.5, 1.0, 1.0, 1.0), 0.5);
    }

    #[test]
    fn phong_by_hand() {
        // Eye looking straight at a surface facing it; light along the normal:
        // R = -I = N, R·L = 1 -> phong.
        let eye = DVec3::Z;
        let n = -DVec3::Z;
        assert_eq!(phong_intensity(eye, n, -DVec3::Z, 0.7, 40.0), 0.7f32 as f64);
        // Light at 60° from the mirror direction: cos = 0.5, size 2 -> 0.25.
        let l = DVec3::new(0.0, (60f64).to_radians().sin(), -(60f64).to_radians().cos());
        let v = phong_intensity(eye, n, l, 1.0, 2.0);
        assert!((v - 0.25).abs() < 1e-12);
        // Behind the mirror direction: none.
        assert_eq!(phong_intensity(eye, n, DVec3::Z, 1.0, 2.0), 0.0);
    }

    #[test]
    fn specular_by_hand() {
        // Eye along +z onto a surface with normal -z, light from 90° (along -x... ):
        // L = (-1, 0, 0)... use L at 90° so H bisects: H ∝ (L - I) = (-1,0,-1) ->
        // cos(H,N) = cos 45° = 0.7071; exponent 2 -> 0.5.
        let eye = DVec3::Z;
        let n = -DVec3::Z;
        let l = DVec3::new(-1.0, 0.0, 0.0);
        let v = specular_intensity(eye, n, l, 1.0, 2.0);
        assert!((v - 0.5).abs() < 1e-12);
    }

    #[test]
    fn metallic_tints_highlight() {
        let white = Vec3::ONE;
        let red = Vec3::new(1.0, 0.0, 0.0);
        assert_eq!(highlight_colour(white, red, 0.0, 1.0), white);
        // Facing the light (x = 0): F = 0.014567225/1.2544 − 0.011612903 ≈ 0, so K ≈ C.
        let k = highlight_colour(white, red, 1.0, 1.0);
        assert!((k.x - 1.0).abs() < 1e-6 && k.y < 1e-4 && k.z < 1e-4);
    }

    #[test]
    fn opacity_modes() {
        let c = Vec3::new(0.5, 0.2, 0.1);
        assert!((opacity(c, 0.6, 0.0, false) - 0.4).abs() < 1e-7);
        assert!((opacity(c, 0.6, 0.0, true) - 0.7).abs() < 1e-7);
    }
}
