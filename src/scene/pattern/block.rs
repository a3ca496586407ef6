//! The block patterns, which pick one colour of a list: `checker`, `hexagon`, `brick`.

use glam::DVec3;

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
}
