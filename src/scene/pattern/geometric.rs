//! Patterns that are simple functions of the point: `gradient`, `onion`, `leopard`,
//! `radial`, `quilted`, and the density-style `planar`, `spherical`, `cylindrical`,
//! `boxed`.

use std::f64::consts::PI;

use glam::DVec3;

/// Gradient: `P·v̂` (v normalised), wrapped with `fmod(v, 1)` when above 1.
pub fn gradient(p: DVec3, g: DVec3) -> f64 {
    // Values above 1 wrap with period 1 before frequency and phase (measured:
    // just above x = 1 POV-Ray gives x − 1, not x − 1.00001); negative values
    // are left to the frequency step.
    let v = p.x * g.x + p.y * g.y + p.z * g.z;
    if v > 1.0 { v % 1.0 } else { v }
}

/// Onion (`onion_pattern`): `fmod(|P|, 1)`.
pub fn onion(p: DVec3) -> f64 {
    (p.x * p.x + p.y * p.y + p.z * p.z).sqrt() % 1.0
}

/// Leopard (`leopard_pattern`): `((sin x + sin y + sin z)/3)²`.
pub fn leopard(p: DVec3) -> f64 {
    let v = (p.x.sin() + p.y.sin() + p.z.sin()) / 3.0;
    v * v
}

/// Radial (`radial_pattern`): `0.25 + (atan2(x, z) + π)/2π`, 0.25 near the y axis.
pub fn radial(p: DVec3) -> f64 {
    if p.x.abs() < 0.001 && p.z.abs() < 0.001 {
        0.25
    } else {
        0.25 + (p.x.atan2(p.z) + PI) / (2.0 * PI)
    }
}

/// POV-Ray's `CLIP_DENSITY`: `1 − r` in [0, 1], 1 below 0 and 0 above 1.
fn clip_density(r: f64) -> f64 {
    if r < 0.0 {
        1.0
    } else if r > 1.0 {
        0.0
    } else {
        1.0 - r
    }
}

/// Planar: `clip(|y|)`.
pub fn planar(p: DVec3) -> f64 {
    clip_density(p.y.abs())
}

/// Spherical: `clip(|P|)`.
pub fn spherical(p: DVec3) -> f64 {
    clip_density((p.x * p.x + p.y * p.y + p.z * p.z).sqrt())
}

/// Cylindrical: `clip(√(x² + z²))`.
pub fn cylindrical(p: DVec3) -> f64 {
    clip_density((p.x * p.x + p.z * p.z).sqrt())
}

/// Boxed: `clip(max(|x|, |y|, |z|))`.
pub fn boxed(p: DVec3) -> f64 {
    clip_density(p.x.abs().max(p.y.abs().max(p.z.abs())))
}

/// POV-Ray's `FLOOR` macro: `floor(x)` for `x ≥ 0`, else `−floor(−x) − 1` (one less than
/// `floor` at negative integers).
fn pov_floor(x: f64) -> f64 {
    if x >= 0.0 {
        x.floor()
    } else {
        0.0 - (0.0 - x).floor() - 1.0
    }
}

/// `quilt_cubic`: the Bézier `t³ + 3t(1−t)²·c0 + 3t²(1−t)·c1`, times `1.154700538`.
fn quilt_cubic(t: f64, c0: f64, c1: f64) -> f64 {
    let it = 1.0 - t;
    let itsqrd = it * it;
    let tsqrd = t * t;
    let tcubed = t * tsqrd;
    (tcubed + 3.0 * t * itsqrd * c0 + 3.0 * tsqrd * it * c1) * 1.154700538
}

/// The quilted displacement of a point: its offset from the centre of its unit cube,
/// scaled by `quilt_cubic` of its length (shared by the pattern and the normal).
pub fn quilted_vector(p: DVec3, c0: f64, c1: f64) -> DVec3 {
    let v = DVec3::new(
        p.x - pov_floor(p.x) - 0.5,
        p.y - pov_floor(p.y) - 0.5,
        p.z - pov_floor(p.z) - 0.5,
    );
    let t = (v.x * v.x + v.y * v.y + v.z * v.z).sqrt();
    let t = quilt_cubic(t, c0, c1);
    DVec3::new(v.x * t, v.y * t, v.z * t)
}

/// Quilted (`quilted_pattern`): the mean absolute component of [`quilted_vector`].
pub fn quilted(p: DVec3, c0: f64, c1: f64) -> f64 {
    let v = quilted_vector(p, c0, c1);
    (v.x.abs() + v.y.abs() + v.z.abs()) / 3.0
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn simple_patterns() {
        assert!((onion(DVec3::new(3.0, 4.0, 0.0)) - 0.0).abs() < 1e-12);
        assert!((onion(DVec3::new(0.0, 2.5, 0.0)) - 0.5).abs() < 1e-12);
        assert_eq!(radial(DVec3::ZERO), 0.25);
        assert!((radial(DVec3::new(0.0, 0.0, 1.0)) - 0.75).abs() < 1e-12);
        assert_eq!(planar(DVec3::new(0.0, 0.25, 0.0)), 0.75);
        assert_eq!(boxed(DVec3::new(2.0, 0.0, 0.0)), 0.0);
        assert_eq!(pov_floor(-1.0), -2.0);
        assert_eq!(pov_floor(-0.5), -1.0);
    }
}
