//! The block patterns, which pick one colour of a list: `checker`, `hexagon`, `brick`,
//! `square`, `triangular`, `cubic`.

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

/// Square (`square_pattern`): four colours on the unit squares of the x-z plane, by the
/// parity of `⌊x⌋` and `⌊z⌋`.
pub fn square(p: DVec3) -> f64 {
    let x = p.x.floor() as i32;
    let z = p.z.floor() as i32;
    match (x & 1 != 0, z & 1 != 0) {
        (true, true) => 2.0,
        (true, false) => 3.0,
        (false, true) => 1.0,
        (false, false) => 0.0,
    }
}

/// Triangular (`triangular_pattern`): six colours on the equilateral triangles of side 1
/// in the x-z plane.
pub fn triangular(p: DVec3) -> f64 {
    const SQRT3: f64 = 1.732_050_807_568_877_2;
    const SQRT3_2: f64 = 0.866_025_403_784_438_6;
    let (x, z) = (p.x, p.z);
    let mut xs = x - 3.0 * (x / 3.0).floor();
    let mut zs = z - SQRT3 * (z / SQRT3).floor();
    let a = xs.floor() as i32;
    xs -= a as f64;
    let b = zs >= SQRT3_2;
    if b {
        zs = SQRT3 - zs;
    }
    let k = 1.0 - xs;
    let mut answer = if xs != 0.0 && k != 0.0 {
        let slop1 = zs / xs;
        let slop2 = zs / k;
        match (slop1 < SQRT3) as u8 + 2 * (slop2 < SQRT3) as u8 {
            3 => 0.0,
            2 => 1.0,
            1 => 3.0,
            // Not reached for a point of the folded cell.
            _ => 0.0,
        }
    } else {
        1.0
    };
    let mask = answer as i32;
    answer = if mask & 1 != 0 {
        (answer + 2.0 * a as f64) % 6.0
    } else {
        (6.0 + answer - 2.0 * a as f64) % 6.0
    };
    if b {
        answer = 5.0 - answer;
    }
    answer
}

/// Cubic (`cubic_pattern`): six colours on the six pyramids around the axes (+x, +y, +z,
/// −x, −y, −z).
pub fn cubic(p: DVec3) -> f64 {
    let (x, y, z) = (p.x, p.y, p.z);
    let (ax, ay, az) = (x.abs(), y.abs(), z.abs());
    if x >= 0.0 && x >= ay && x >= az {
        0.0
    } else if y >= 0.0 && y >= ax && y >= az {
        1.0
    } else if z >= 0.0 && z >= ax && z >= ay {
        2.0
    } else if x < 0.0 && x <= -ay && x <= -az {
        3.0
    } else if y < 0.0 && y <= -ax && y <= -az {
        4.0
    } else {
        5.0
    }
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
