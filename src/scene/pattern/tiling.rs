//! `tiling N`: the 27 tilings of the x-z plane of POV-Ray 3.7 (`tiling_pattern` in
//! pattern.cpp and its helpers, one function per tiling here).
//!
//! Each tiling gives the value 1 on the joints between tiles, falling towards the inside
//! of each tile; a tiling with several kinds of tile gives each kind its own band of
//! values (`k/n` to `(k+1)/n`), so a colour map with steps paints the tile kinds apart.
//! The arithmetic follows POV-Ray's step by step (same constants, same order of
//! operations, the same integer truncations), so the values are bit-identical.

use glam::DVec3;

/// √3/2.
pub(super) const SQRT3_2: f64 = 0.8660254037844386;
/// √3.
pub(super) const SQRT3: f64 = 1.7320508075688772;
const SQRT2: f64 = std::f64::consts::SQRT_2;
const SQRT2_2: f64 = std::f64::consts::FRAC_1_SQRT_2;

const SIN18: f64 = 0.30901699437494745;
const SIN36: f64 = 0.5877852522924731;
const SIN54: f64 = 0.8090169943749475;
const SIN72: f64 = 0.9510565162951535;
const SIN108: f64 = SIN72;
const SIN144: f64 = SIN36;
const SIN162: f64 = SIN18;
const COS18: f64 = SIN72;
const COS36: f64 = SIN54;
const COS72: f64 = SIN18;
const COS108: f64 = -COS72;
const COS144: f64 = -COS36;
const COS162: f64 = -COS18;
const TAN18: f64 = 0.32491969623290634;
const TAN36: f64 = 0.7265425280053609;
const TAN54: f64 = 1.3763819204711736;
const TAN72: f64 = 3.0776835371752536;
const TAN108: f64 = -TAN72;
const TAN126: f64 = -TAN54;
const TAN144: f64 = -TAN36;
const TAN162: f64 = -TAN18;

const PHI: f64 = 1.618033988749895;
const INVPHI: f64 = 0.6180339887498949;
const SQRPHI: f64 = 2.618033988749895;
const INVSQRPHI: f64 = 0.38196601125010515;

/// `TILING_EPSILON`: keeps the values of neighbouring tile kinds apart.
const EPS: f64 = 1e-6;
/// POV-Ray's `EPSILON`.
const EPSILON: f64 = 1e-10;

/// `max3` of POV-Ray's types.h: `max(a, max(b, c))`.
fn max3(a: f64, b: f64, c: f64) -> f64 {
    a.max(b.max(c))
}

/// The value of tiling `n` (1 to 27; others as 1, like POV-Ray's `default`) at `p`.
pub fn tiling(n: u8, p: DVec3) -> f64 {
    let (x, z) = (p.x, p.z);
    match n {
        27 => penrose(x, z, true, false),
        26 => penrose(x, z, false, false),
        25 => penrose1(x, z),
        24 => dodeca_hex(x, z, true),
        23 => dodeca_hex(x, z, false),
        22 => dodeca_tri(x, z),
        21 => square_tri(x, z),
        20 => hexa_tri(x, z, false),
        19 => hexa_tri(x, z, true),
        18 => rectangle_pair(x, z),
        17 => hexa_square_triangle(x, z, true),
        16 => hexa_square_triangle(x, z, false),
        15 => square_double(x, z),
        14 => square_internal_5(x, z),
        13 => square_internal(x, z),
        12 => rectangle_square(x, z),
        11 => square_rectangle(x, z),
        10 => square_offset(x, z),
        9 => hexa_triangle(x, z),
        8 => square_triangle(x, z),
        7 => octa_square(x, z),
        6 => rectangle(x, z),
        5 => rhombus(x, z),
        4 => lozenge(x, z),
        3 => triangle(x, z),
        2 => hexagon(x, z),
        _ => square(x, z),
    }
}

/// `2|f − 0.5|` for the fraction `f` of `|v|`: 0 at the middle of a unit cell, 1 at its
/// edges.
fn unit_fold(v: f64) -> f64 {
    let mut v = v.abs();
    v -= v.floor();
    2.0 * (v - 0.5).abs()
}

/// Tiling 1, squares (`tiling_square`).
fn square(x: f64, z: f64) -> f64 {
    unit_fold(x).max(unit_fold(z))
}

/// Tiling 2, hexagons (`tiling_hexagon`).
fn hexagon(x: f64, z: f64) -> f64 {
    let mut x = x + 0.5;
    x -= 3.0 * (x / 3.0).floor();
    let mut z = z - SQRT3 * (z / SQRT3).floor();
    // Fold the cell [0, 3) × [0, √3) onto [0, 1.5] × [0, √3/2].
    if z > SQRT3_2 {
        z = SQRT3 - z;
    }
    if x > 1.5 {
        x -= 1.5;
        z = SQRT3_2 - z;
    }
    if (SQRT3 * x + z) < SQRT3_2 {
        x = 0.5 - x;
        z = SQRT3_2 - z;
    }
    if x > 1.0 {
        x = 2.0 - x;
    }
    let d1 = 1.0 - (z / SQRT3_2);
    let d2 = 1.0 - ((SQRT3 * x + z - SQRT3_2) / SQRT3);
    d1.max(d2).clamp(0.0, 1.0)
}

/// The folding of `tiling_triangle` onto one half triangle: returns the folded point and
/// whether the triangle points down (`delta`).
fn triangle_fold(mut x: f64, mut z: f64, mut delta: i32) -> (f64, f64, i32) {
    if z > SQRT3_2 {
        z = SQRT3 - z;
        delta = 1 - delta;
    }
    if x > 0.5 {
        x = 1.0 - x;
    }
    if x != 0.0 {
        let slope = z / x;
        if slope > SQRT3 {
            z = SQRT3_2 - z;
            x = 0.5 - x;
            delta = 1 - delta;
        }
    } else {
        z = SQRT3_2 - z;
        x = 0.5;
        delta = 1 - delta;
    }
    (x, z, delta)
}

/// Tiling 3, triangles (`tiling_triangle`): two kinds, up and down.
fn triangle(x: f64, z: f64) -> f64 {
    let x = x - x.floor();
    let z = z - SQRT3 * (z / SQRT3).floor();
    let (x, z, delta) = triangle_fold(x, z, 0);
    let d1 = 1.0 - (z * 2.0 * SQRT3);
    let d2 = 1.0 - ((SQRT3 * x - z) * SQRT3);
    delta as f64 / 2.0 + 0.5 * d1.max(d2)
}

/// The lozenge cell of `tiling_lozenge`, also the end of `tiling_rhombus`, from a point of
/// [0, 1.5] × [0, √3/2].
fn lozenge_cell(mut x: f64, mut z: f64) -> f64 {
    if (2.0 * z) > SQRT3_2 {
        z = SQRT3_2 - z;
        x = 1.5 - x;
    }
    if x > 0.75 {
        x -= 1.0;
    }
    if x != 0.0 {
        let slope = z / x;
        if slope > SQRT3 {
            z = SQRT3_2 - z;
            x = 0.5 - x;
        }
    }
    let d1 = 1.0 - (z * 4.0 * SQRT3 / 3.0);
    let d2 = 1.0 - ((SQRT3 * x - z).abs() * SQRT3 * 2.0 / 3.0);
    d1.max(d2)
}

/// Tiling 4, lozenges (`tiling_lozenge`).
fn lozenge(x: f64, z: f64) -> f64 {
    let mut x = x - x.floor();
    let mut z = z - SQRT3 * (z / SQRT3).floor();
    if z > SQRT3_2 {
        z -= SQRT3_2;
        x += 0.5;
    }
    lozenge_cell(x, z)
}

/// Tiling 5, rhombuses in three orientations (`tiling_rhombus`).
fn rhombus(x: f64, z: f64) -> f64 {
    let mut delta = 0;
    let mut x = x + 0.5;
    x -= 3.0 * (x / 3.0).floor();
    let mut z = z - SQRT3 * (z / SQRT3).floor();
    if z > SQRT3_2 {
        z = SQRT3 - z;
        delta = 2 - delta;
    }
    if x > 1.5 {
        x -= 1.5;
        z = SQRT3_2 - z;
        delta = 2 - delta;
    }
    if x < 0.5 {
        x = 1.0 - x;
        delta = 2 - delta;
    }
    x -= 0.5;
    // The upright rhombus turned onto the one at its right.
    let turn = if x != 0.0 { z / x > SQRT3 } else { true };
    if turn {
        let d1 = (x / 2.0) + (z * SQRT3_2);
        let d2 = (z / 2.0) - (x * SQRT3_2);
        z = d2;
        x = d1;
        delta = 1;
    }
    let mut answer = lozenge_cell(x, z);
    answer /= 3.0;
    answer += delta as f64 / 3.0;
    answer.clamp(0.0, 1.0)
}

/// The value of a 1×2 rectangle laid along x (`delta` 0) or along z (`delta` 1) from a
/// point relative to it, as `tiling_rectangle` and `tiling_rectangle_pair` compute it.
fn rect_along(x: f64, z: f64, along_z: bool) -> (f64, f64) {
    if along_z {
        (2.0 * (x - 0.5).abs(), 2.0 * (z.abs().max(0.5) - 0.5))
    } else {
        (2.0 * (x.abs().max(0.5) - 0.5), 2.0 * (z - 0.5).abs())
    }
}

/// Tiling 6, 2×1 rectangles in a pinwheel (`tiling_rectangle`).
fn rectangle(x: f64, z: f64) -> f64 {
    let mut x = x - 4.0 * (x / 4.0).floor();
    let mut z = z - 4.0 * (z / 4.0).floor();
    let mut delta = 1.0;
    match x as i32 + z as i32 * 4 {
        0 | 4 => z -= 1.0,
        1 | 2 => {
            x -= 2.0;
            delta = 0.0;
        }
        3 => x -= 3.0,
        5 | 9 => {
            x -= 1.0;
            z -= 2.0;
        }
        6 | 7 => {
            x -= 3.0;
            z -= 1.0;
            delta = 0.0;
        }
        8 => {
            z -= 2.0;
            delta = 0.0;
        }
        10 | 14 => {
            x -= 2.0;
            z -= 3.0;
        }
        11 => {
            x -= 4.0;
            z -= 2.0;
            delta = 0.0;
        }
        12 | 13 => {
            x -= 1.0;
            z -= 3.0;
            delta = 0.0;
        }
        15 => {
            x -= 3.0;
            z -= 4.0;
        }
        _ => {}
    }
    let (x, z) = rect_along(x, z, delta == 1.0);
    (x.max(z) / 2.0 + delta / 2.0).abs()
}

/// Tiling 7, octagons and squares (`tiling_octa_square`).
fn octa_square(x: f64, z: f64) -> f64 {
    let period = SQRT2 + 1.0;
    let mut z = z - period * (z / period).floor();
    z -= SQRT2_2 + 0.5;
    z = z.abs();
    let mut x = x - period * (x / period).floor();
    x -= SQRT2_2 + 0.5;
    x = x.abs();
    if z > x {
        std::mem::swap(&mut x, &mut z);
    }
    if (x + z) < SQRT2_2 {
        return (x + z) / SQRT2;
    }
    let d1 = 1.0 - z;
    let d2 = (SQRT2 + SQRT2_2 - (x + z)) / SQRT2;
    0.500000000001_f64.max(d1.max(d2))
}

/// Tiling 8, squares and triangles (`tiling_square_triangle`).
fn square_triangle(x: f64, z: f64) -> f64 {
    let mut delta = 0;
    let mut x = x - x.floor();
    let mut z = z - (2.0 + SQRT3) * (z / (SQRT3 + 2.0)).floor();
    if z > SQRT3_2 + 1.0 {
        z -= SQRT3_2 + 1.0;
        x += if x > 0.5 { -0.5 } else { 0.5 };
    }
    if x > 0.5 {
        x = 1.0 - x;
    }
    z -= 1.0;
    if z > 0.0 {
        // A triangle.
        if x != 0.0 {
            let slope = z / x;
            if slope > SQRT3 {
                z = SQRT3_2 - z;
                x = 0.5 - x;
                delta = 1 - delta;
            }
        } else {
            z = SQRT3_2 - z;
            x = 0.5;
            delta = 1 - delta;
        }
        let d1 = 1.0 - (2.0 * z * SQRT3);
        let d2 = 1.0 - ((SQRT3 * x - z) * SQRT3);
        (delta as f64 + d1.max(d2)) / 3.0
    } else {
        // A square.
        if z < -0.5 {
            z = -1.0 - z;
        }
        if x > 0.5 {
            x = 1.0 - x;
        }
        let d1 = (2.0 + 2.0 * SQRT3 * x.abs()).min(3.0);
        let d2 = (2.0 + 2.0 * SQRT3 * z.abs()).min(3.0);
        (5.0000001 - d1.min(d2)) / 3.0
    }
}

/// The hexagon of `tiling_hexa_triangle` and of the hexagon-triangle mixes, from a point
/// folded to its lower left sixth: `(5 − min(d1, d2))`, at least `floor`, over 3.
fn hexa_of_three(x: f64, z: f64, floor: f64) -> f64 {
    let d1 = 2.0 + 2.0 * (z * SQRT3);
    let d2 = 2.0 + 2.0 * (SQRT3 * x + z - SQRT3_2) * SQRT3_2;
    let answer = 5.0 - d1.min(d2);
    answer.max(floor) / 3.0
}

/// Tiling 9, hexagons and triangles (`tiling_hexa_triangle`).
fn hexa_triangle(x: f64, z: f64) -> f64 {
    let mut delta = 0;
    let mut x = x + 0.5;
    x -= 2.0 * (x / 2.0).floor();
    let mut z = z - 2.0 * SQRT3 * (z / (SQRT3 * 2.0)).floor();
    if z > SQRT3 {
        z -= SQRT3;
        x += if x < 1.0 { 1.0 } else { -1.0 };
    }
    if z > SQRT3_2 {
        z = SQRT3 - z;
        delta = 1 - delta;
    }
    if x > 1.0 {
        x = 2.0 - x;
    }
    if (SQRT3 * x + z) < SQRT3_2 {
        // A triangle.
        let d1 = 1.0 - (z * 2.0 * SQRT3);
        let d2 = 1.0 + ((SQRT3 * x + z) - SQRT3_2) * SQRT3;
        (delta as f64 + d1.max(d2)) / 3.0
    } else {
        hexa_of_three(x, z, 2.0000001)
    }
}

/// Tiling 10, squares in rows offset by half a square (`tiling_square_offset`).
fn square_offset(x: f64, z: f64) -> f64 {
    let mut z = z - 2.0 * (z / 2.0).floor();
    let mut x = x;
    if z > 1.0 {
        x += 0.5;
        z -= 1.0;
    }
    x -= x.floor();
    x = 2.0 * (x - 0.5).abs();
    z = 2.0 * (z - 0.5).abs();
    x.max(z)
}

/// The nine cells of `tiling_square_rectangle` and `tiling_rectangle_square`, from a
/// point of [0, 3) × [0, 3).
fn square_rectangle_cell(mut x: f64, mut z: f64) -> f64 {
    let mut delta = 2.0;
    match x as i32 + z as i32 * 3 {
        0 | 3 => z -= 1.0,
        1 | 2 => {
            x -= 2.0;
            delta = 1.0;
        }
        4 => {
            x -= 1.0;
            z -= 1.0;
            delta = 0.0;
        }
        5 | 8 => {
            x -= 2.0;
            z -= 2.0;
        }
        6 | 7 => {
            x -= 1.0;
            z -= 2.0;
            delta = 1.0;
        }
        _ => {}
    }
    if delta == 1.0 {
        x = x.abs();
        x = 2.0 * (x.max(0.5) - 0.5);
        z = 2.0 * (z - 0.5).abs();
    }
    if delta == 2.0 {
        x = 2.0 * (x - 0.5).abs();
        z = z.abs();
        z = 2.0 * (z.max(0.5) - 0.5);
    }
    if delta == 0.0 {
        x = 2.0 * (x - 0.5).abs();
        z = 2.0 * (z - 0.5).abs();
    }
    (x.max(z) + delta) / 3.0
}

/// Tiling 11, a square with four rectangles turning around it
/// (`tiling_square_rectangle`).
fn square_rectangle(x: f64, z: f64) -> f64 {
    let x = x - 3.0 * (x / 3.0).floor();
    let z = z - 3.0 * (z / 3.0).floor();
    square_rectangle_cell(x, z)
}

/// Tiling 12, the same turning both ways, mirrored every 3 units
/// (`tiling_rectangle_square`).
fn rectangle_square(x: f64, z: f64) -> f64 {
    let mut x = x - 6.0 * (x / 6.0).floor();
    x -= 3.0;
    let mut z = z - 6.0 * (z / 6.0).floor();
    z -= 3.0;
    square_rectangle_cell(x.abs(), z.abs())
}

/// The point of `tiling_square_internal(_5)`: scaled by √2, folded into [0, 2]², with
/// the sides it came from (`x < 0`, `z < 0` before folding).
fn internal_fold(v: f64) -> (f64, bool) {
    let mut v = v * SQRT2;
    v -= 4.0 * (v / 4.0).floor();
    v -= 2.0;
    let negative = v < 0.0;
    (v.abs(), negative)
}

/// Tiling 13, a square inside squares (`tiling_square_internal`).
fn square_internal(x: f64, z: f64) -> f64 {
    let (mut x, _) = internal_fold(x);
    let (mut z, _) = internal_fold(z);
    match x as i32 + z as i32 * 2 {
        0 => {
            x -= 0.5;
            x = x.max(0.0);
            x *= 2.0;
            z -= 0.5;
            z = z.max(0.0);
            z *= 2.0;
            x.max(z) / 3.0
        }
        1 => {
            let mut answer = (2.0 + (1.5 - x).abs() * 2.0) / 3.0;
            if z > 0.5 {
                let d2 = (3.0 - SQRT2 * (x - z).abs()) / 3.0;
                answer = answer.max(d2);
            }
            answer
        }
        2 => {
            let mut answer = (1.0 + (1.5 - z).abs() * 2.0) / 3.0;
            if x > 0.5 {
                let d2 = (2.0 - SQRT2 * (x - z).abs()) / 3.0;
                answer = answer.max(d2);
            }
            answer
        }
        3 => {
            if x > z {
                let d1 = (2.0 + (1.5 - x).abs() * 2.0) / 3.0;
                let d2 = (3.0 - SQRT2 * (z - x).abs()) / 3.0;
                d1.max(d2)
            } else {
                let d1 = (1.0 + (1.5 - z).abs() * 2.0) / 3.0;
                let d2 = (2.0 - SQRT2 * (x - z).abs()) / 3.0;
                d1.max(d2)
            }
        }
        _ => 0.0,
    }
}

/// Tiling 14, the same with the four outer pieces told apart
/// (`tiling_square_internal_5`).
fn square_internal_5(x: f64, z: f64) -> f64 {
    let (mut x, neg_x) = internal_fold(x);
    let (mut z, neg_z) = internal_fold(z);
    let mir_x = if neg_x { 1.0 } else { 0.0 };
    let mir_z = if neg_z { 2.0 } else { 3.0 };
    match x as i32 + z as i32 * 2 {
        0 => {
            x -= 0.5;
            x = x.max(0.0);
            x *= 2.0;
            z -= 0.5;
            z = z.max(0.0);
            z *= 2.0;
            (4.000001 + x.max(z)) / 5.0
        }
        1 => {
            let mut answer = (1.5 - x).abs() * 2.0;
            if z > 0.5 {
                let d2 = 1.0 - SQRT2 * (x - z).abs();
                answer = answer.max(d2);
            }
            answer += mir_x;
            answer / 5.0
        }
        2 => {
            let mut answer = (1.5 - z).abs() * 2.0;
            if x > 0.5 {
                let d2 = 1.0 - SQRT2 * (x - z).abs();
                answer = answer.max(d2);
            }
            answer += mir_z;
            answer / 5.0
        }
        3 => {
            let answer = if x > z {
                let d1 = (1.5 - x).abs() * 2.0;
                let d2 = 1.0 - SQRT2 * (z - x).abs();
                d1.max(d2) + mir_x
            } else {
                let d1 = (1.5 - z).abs() * 2.0;
                let d2 = 1.0 - SQRT2 * (x - z).abs();
                d1.max(d2) + mir_z
            };
            answer / 5.0
        }
        _ => 0.0,
    }
}

/// Tiling 15, squares of side 1 and 2 (`tiling_square_double`).
fn square_double(x: f64, z: f64) -> f64 {
    let mut x = x - 5.0 * (x / 5.0).floor();
    let mut z = z - 5.0 * (z / 5.0).floor();
    let mut delta = 0.50000001;
    match x as i32 + z as i32 * 5 {
        0 => delta = 0.0,
        1 | 2 => x -= 2.0,
        3 | 4 | 8 | 9 => {
            x -= 4.0;
            z -= 1.0;
        }
        5 | 6 | 10 | 11 => {
            z -= 2.0;
            x -= 1.0;
        }
        7 => {
            delta = 0.0;
            x -= 2.0;
            z -= 1.0;
        }
        12 | 13 | 17 | 18 => {
            x -= 3.0;
            z -= 3.0;
        }
        14 => {
            x -= 4.0;
            z -= 2.0;
            delta = 0.0;
        }
        15 | 20 => z -= 4.0,
        16 => {
            x -= 1.0;
            z -= 3.0;
            delta = 0.0;
        }
        21 | 22 => {
            x -= 2.0;
            z -= 5.0;
        }
        23 => {
            x -= 3.0;
            z -= 4.0;
            delta = 0.0;
        }
        24 | 19 => {
            x -= 5.0;
            z -= 4.0;
        }
        _ => {}
    }
    if delta != 0.0 {
        x = x.abs();
        x = 2.0 * (x.max(0.5) - 0.5);
        z = z.abs();
        z = 2.0 * (z.max(0.5) - 0.5);
    } else {
        x = 2.0 * (x - 0.5).abs();
        z = 2.0 * (z - 0.5).abs();
    }
    (x.max(z) / 2.0 + delta).abs()
}

/// Tilings 16 and 17, hexagons, squares and triangles (`tiling_hexa_square_triangle`,
/// and `tiling_hexa_square_triangle_6` with every orientation its own kind when `six`).
fn hexa_square_triangle(x: f64, z: f64, six: bool) -> f64 {
    let mut mir_x = 0;
    let mut mir_z = 0;
    let mut rota = 0;
    let mut x = x + 0.5;
    x -= (3.0 + SQRT3) * (x / (3.0 + SQRT3)).floor();
    let mut z = z - 2.0 * (1.0 + SQRT3) * (z / ((SQRT3 + 1.0) * 2.0)).floor();
    if x > (SQRT3_2 + 1.5) {
        x -= SQRT3_2 + 1.5;
        z += if z < SQRT3 + 1.0 {
            SQRT3_2 + 0.5
        } else {
            -(SQRT3_2 + 0.5)
        };
    }
    if z > (SQRT3 + 1.0) {
        z -= SQRT3 + 1.0;
    }
    if z > (0.5 + SQRT3_2) {
        z = SQRT3 + 1.0 - z;
        mir_z = 1 - mir_z;
    }
    if x > (1.0 + SQRT3_2) {
        x = SQRT3 + 2.0 - x;
        mir_x = 1 - mir_x;
    }
    if ((SQRT3 * x + z) < (SQRT3_2 + 2.0)) && (x < 0.5 + SQRT3_2) {
        // A triangle or a square: turned into the lower part.
        z -= 0.5 + SQRT3_2;
        x -= 1.0 + SQRT3_2;
        let d1 = (x / 2.0) - (z * SQRT3_2);
        let d2 = (z / 2.0) + (x * SQRT3_2);
        z = d2;
        x = d1;
        z += 0.5 + SQRT3_2;
        x += 1.0 + SQRT3_2;
        rota = 1 - rota;
        if z < 0.0 {
            z *= -1.0;
        }
        if x > (1.0 + SQRT3_2) {
            x = SQRT3 + 2.0 - x;
            mir_x = 1 - mir_x;
            mir_z = 1 - mir_z;
        }
    }
    if (SQRT3 * x + z) >= (SQRT3_2 + 2.0) && z >= 0.5 {
        // The hexagon.
        z -= 0.5;
        x -= SQRT3_2;
        z = z.abs();
        x = x.abs();
        let d1 = 2.0 * z * SQRT3;
        let d2 = (SQRT3 * x + z) * SQRT3 - 1.5;
        return if six {
            (6.0 - d1.min(d2)).max(5.000001) / 6.0
        } else {
            (3.0 - d1.min(d2)).max(2.0000001) / 3.0
        };
    }
    if z < 0.5 {
        if x > SQRT3_2 + 0.5 {
            // A square.
            x -= SQRT3_2 + 0.5;
            z -= 0.5;
            let d1 = (1.0 + z * 2.0 * SQRT3).max(0.0);
            let d2 = (1.0 - x * 2.0 * SQRT3).max(0.0);
            if six {
                let kind = rota as f64 * (1.000001 + ((mir_x + mir_z) % 2) as f64);
                return (d1.max(d2) + kind) / 6.0;
            }
            return d1.max(d2) / 3.0;
        }
        // A triangle.
        x -= SQRT3_2 + 0.5;
        x = x.abs();
        let d2 = (SQRT3 * z + x) * SQRT3 + 0.5;
        let d1 = 2.0 - (x * 2.0 * SQRT3);
        if six {
            let answer = d1.max(d2);
            let answer = if (rota + mir_x) % 2 != 0 {
                2.0 + answer
            } else {
                3.0 + answer
            };
            return answer / 6.0;
        }
        return d1.max(d2) / 3.0;
    }
    0.0
}

/// Tiling 18, pairs of 2×1 rectangles (`tiling_rectangle_pair`).
fn rectangle_pair(x: f64, z: f64) -> f64 {
    let mut x = x - 4.0 * (x / 4.0).floor();
    let mut z = z - 4.0 * (z / 4.0).floor();
    let mut delta = 1.0;
    match x as i32 + z as i32 * 4 {
        0 | 4 => z -= 1.0,
        1 | 5 => {
            x -= 1.0;
            z -= 1.0;
        }
        2 | 3 => {
            x -= 3.0;
            delta = 0.0;
        }
        6 | 7 => {
            x -= 3.0;
            z -= 1.0;
            delta = 0.0;
        }
        8 | 9 => {
            x -= 1.0;
            z -= 2.0;
            delta = 0.0;
        }
        12 | 13 => {
            x -= 1.0;
            z -= 3.0;
            delta = 0.0;
        }
        10 | 14 => {
            x -= 2.0;
            z -= 3.0;
        }
        11 | 15 => {
            x -= 3.0;
            z -= 3.0;
        }
        _ => {}
    }
    let (x, z) = rect_along(x, z, delta == 1.0);
    ((x.max(z) + delta) / 2.0).abs()
}

/// Tilings 19 and 20, hexagons among triangles turning right or left
/// (`tiling_hexa_tri_right`, `tiling_hexa_tri_left`).
fn hexa_tri(x: f64, z: f64, right: bool) -> f64 {
    // Shear every three rows of triangles by half a unit.
    let mut row = (z / SQRT3_2) as i32;
    row /= 3;
    if z < 0.0 {
        row -= 1;
    }
    let mut x = if right {
        x + row as f64 / 2.0
    } else {
        x - row as f64 / 2.0
    };
    let mut z = z - 3.0 * SQRT3_2 * (z / (3.0 * SQRT3_2)).floor();
    x += 7.0;
    x -= 7.0 * (x / 7.0).floor();
    if right {
        if (x > 4.5) && (z > SQRT3) {
            x -= 4.5;
            z -= SQRT3_2;
        }
        if (x > 5.0) && (z < SQRT3_2) {
            x -= 5.0;
            z += SQRT3;
        }
        if (x > 2.5) && (z < SQRT3) {
            x -= 2.5;
            z += SQRT3_2;
        }
    } else {
        if (x > 2.0) && (z < SQRT3_2) {
            x -= 2.0;
            z += SQRT3;
        }
        if (x > 4.5) && (z < SQRT3) {
            x -= 4.5;
            z += SQRT3_2;
        }
        if (x > 2.5) && (z > SQRT3) {
            x -= 2.5;
            z -= SQRT3_2;
        }
    }
    let mut delta = 0;
    let mut row = (z / SQRT3_2) as i32;
    if row == 2 {
        row = 1;
        z = 2.0 * SQRT3 - z;
        delta = 1 - delta;
    }
    if row == 0 || (x > 2.0) || ((z + SQRT3 * x < SQRT3) || (SQRT3 * x - z > SQRT3)) {
        // A triangle.
        x -= x.floor();
        z -= SQRT3 * (z / SQRT3).floor();
        let (x, z, delta) = triangle_fold(x, z, delta);
        let d1 = 1.0 - (z * 2.0 * SQRT3);
        let d2 = 1.0 - ((SQRT3 * x - z) * SQRT3);
        (delta as f64 + d1.max(d2)) / 3.0
    } else {
        // The hexagon.
        z -= SQRT3_2;
        if x > 1.0 {
            x = 2.0 - x;
        }
        hexa_of_three(x, z, 2.000001)
    }
}

/// Tiling 21, squares and triangles in both orientations (`tiling_square_tri`).
fn square_tri(x: f64, z: f64) -> f64 {
    let mut delta = 0;
    let mut beta = 0;
    let period = 1.0 + SQRT3;
    let mut x = x - period * (x / period).floor();
    let mut z = z - period * (z / period).floor();
    if z > 0.5 + SQRT3_2 {
        z = 1.0 + SQRT3 - z;
        delta = 1 - delta;
    }
    if x > 0.5 + SQRT3_2 {
        x = 1.0 + SQRT3 - x;
        delta = 1 - delta;
        beta = 1;
    }
    let x_flop = (2.0 * x + (SQRT3 - 1.0) * 2.0 * z / (SQRT3 + 1.0)) > SQRT3;
    let z_flop = (2.0 * z * SQRT3 + (SQRT3 - 3.0) * 2.0 * x / (SQRT3 + 1.0)) > SQRT3;
    let gamma = match (x_flop, z_flop) {
        (false, false) => 2 * beta,
        (true, false) => {
            // Turned clockwise.
            let t = x;
            x = z;
            z = SQRT3_2 + 0.5 - t;
            if beta != 0 {
                1 + 2 * delta
            } else {
                3 - 2 * delta
            }
        }
        (false, true) => {
            let t = z;
            z = x;
            x = SQRT3_2 + 0.5 - t;
            if beta != 0 {
                3 - 2 * delta
            } else {
                1 + 2 * delta
            }
        }
        (true, true) => {
            x = SQRT3_2 + 0.5 - x;
            z = SQRT3_2 + 0.5 - z;
            if beta != 0 { 0 } else { 2 }
        }
    };
    if x == 0.0 {
        z = 0.0;
        x = 0.0;
    }
    let mut s = (z * 2.0 * SQRT3) - SQRT3 + x * 2.0;
    if s < 0.0 {
        // A triangle.
        let d1 = -1.5 / SQRT3 * s;
        let d2 = 2.0 * x * SQRT3;
        let s = d1.min(d2);
        return (gamma as f64 + 1.0 - s) / 6.0;
    }
    // A square.
    s *= 1.5 / SQRT3;
    s = s.min(1.0);
    if delta != 0 {
        s *= -1.0;
        s += 6.0;
        s /= 6.0;
        s = s.max(5.000001 / 6.0);
        s.min(1.0)
    } else {
        s *= -1.0;
        s += 5.0;
        s /= 6.0;
        s = s.min(5.0 / 6.0);
        s.max(4.000001 / 6.0)
    }
}

/// Tiling 22, dodecagons and triangles (`tiling_dodeca_tri`).
fn dodeca_tri(x: f64, z: f64) -> f64 {
    let mut toggle = 0;
    let mut x = x - (2.0 + SQRT3) * (x / (2.0 + SQRT3)).floor();
    let mut z = z - (3.0 + 2.0 * SQRT3) * (z / (3.0 + 2.0 * SQRT3)).floor();
    if z > SQRT3 + 1.5 {
        z -= SQRT3 + 1.5;
        x += (if x < (1.0 + SQRT3_2) { 1.0 } else { -1.0 }) * (1.0 + SQRT3_2);
    }
    if x > 1.0 + SQRT3_2 {
        x = 2.0 + SQRT3 - x;
    }
    if z > 1.0 + SQRT3_2 {
        z = 2.0 + SQRT3 - z;
        toggle = 1 - toggle;
    }
    let mut d2 = x - SQRT3_2 - 0.5 + z * SQRT3;
    if d2 < 0.0 {
        let (tx, tz) = (x, z);
        x = (1.0 + SQRT3) / 4.0 + 0.5 * tx - SQRT3_2 * tz;
        z = (3.0 + SQRT3) / 4.0 - SQRT3_2 * tx - 0.5 * tz;
        d2 *= -1.0;
    }
    let d1 = z * 3.0;
    let mut d3 = z - SQRT3_2 - 0.5 + x * SQRT3;
    d3 *= SQRT3;
    d2 *= SQRT3;
    let d4 = x * 3.0;
    let v = if d3 < 0.0 {
        d3.max(-1.0) + 1.0 + toggle as f64
    } else {
        // The dodecagon.
        let v = d1.min(d2).min(d3).min(d4).min(1.0);
        3.0000001 - v
    };
    v / 3.0
}

/// Tilings 23 and 24, dodecagons, hexagons and squares (`tiling_dodeca_hex`; with the
/// squares of the two orientations told apart in five kinds, `tiling_dodeca_hex_5`).
fn dodeca_hex(x: f64, z: f64, five: bool) -> f64 {
    let mut mir_x = 0;
    let mut mir_z = 0;
    let mut x = x - (3.0 + SQRT3) * (x / (3.0 + SQRT3)).floor();
    let mut z = z - (3.0 + 3.0 * SQRT3) * (z / (3.0 + 3.0 * SQRT3)).floor();
    if z > 1.5 * SQRT3 + 1.5 {
        z -= 1.5 * SQRT3 + 1.5;
        x += (if x < (1.5 + SQRT3_2) { 1.0 } else { -1.0 }) * (1.5 + SQRT3_2);
    }
    if x > 1.5 + SQRT3_2 {
        x = 3.0 + SQRT3 - x;
        mir_x = 1 - mir_x;
    }
    if z > 1.0 + SQRT3 {
        z = 2.0 + 2.0 * SQRT3 - z;
        mir_z = 1 - mir_z;
    }
    let d2 = x - SQRT3_2 - 1.5 + z * SQRT3;
    if d2 < 0.0 {
        let (tx, tz) = (x, z);
        x = (3.0 + SQRT3) / 4.0 + 0.5 * tx - SQRT3_2 * tz;
        z = (3.0 + 3.0 * SQRT3) / 4.0 - SQRT3_2 * tx - 0.5 * tz;
    }
    let mut d2 = x - SQRT3_2 - 2.5 + z * SQRT3;
    let mut d1 = (z * 2.0) - SQRT3;
    let mut d3 = z - 1.5 * SQRT3 - 0.5 + x * SQRT3;
    let mut d4 = (x - 0.5) * 2.0;
    let v = if (d2 >= 0.0) && (d1 >= 0.0) && (d3 >= 0.0) && (d4 >= 0.0) {
        // The dodecagon.
        let v = d1.min(d2).min(d3).min(d4).min(1.0);
        if five { 5.000001 - v } else { 3.000001 - v }
    } else {
        let mut d5 = 2.0 * z - 2.0 * SQRT3 - 1.0;
        if d5 >= 0.0 {
            d4 *= -1.0;
            2.0 - d5.min(d4)
        } else {
            let mut d6 = SQRT3 * x - z - SQRT3_2 + 0.5;
            let mut d7 = d6 - 2.0;
            match (if d6 >= 0.0 { 0 } else { 1 }) + (if d7 >= 0.0 { 2 } else { 0 }) {
                1 => {
                    // The hexagon on the left.
                    d5 *= -1.0;
                    d6 *= -1.0;
                    d3 *= -1.0;
                    1.0 - d6.min(d3).min(d5).min(1.0)
                }
                2 => {
                    // The hexagon below.
                    d1 *= -1.0;
                    1.0 - d7.min(d1).min(1.0)
                }
                _ => {
                    // A slanted square.
                    d2 *= -1.0;
                    d7 *= -1.0;
                    let v = d6.min(d2).min(d7);
                    if five {
                        ((mir_z + mir_x) % 2) as f64 + 3.0 - v
                    } else {
                        2.0 - v
                    }
                }
            }
        }
    };
    if five { v / 5.0 } else { v / 3.0 }
}

/// Half a kite of the P2 and P3 Penrose tilings (`tiling_penrose_halfkite`).
fn penrose_halfkite(x: f64, z: f64, depth: i32, rhombs: bool) -> f64 {
    let mut x = x;
    let mut z = z.abs();
    if depth > 0 {
        if z < (x - INVPHI) * TAN144 {
            return penrose_halfdart(x * PHI, z * PHI, depth - 1, rhombs);
        }
        x -= COS36;
        z -= SIN36;
        let rx = x * COS108 - z * SIN108;
        let rz = z * COS108 + x * SIN108;
        return penrose_halfkite(rx * PHI, rz * PHI, depth - 1, rhombs);
    }
    if rhombs {
        if z < (x - INVPHI) * TAN72 {
            let d1 = (SIN72 * (x - INVPHI) - COS72 * z).abs() * 5.55;
            let d2 = (SIN108 * (x - 1.0) - COS108 * z).abs() * 5.55;
            max3(1.0 - d1 / 2.0, 1.0 - d2 / 2.0, 0.5 + EPS)
        } else {
            let d1 = z.abs() * 5.55;
            let d2 = (SIN72 * (x - INVPHI) - COS72 * z).abs() * 5.55;
            max3(0.5 - d1 / 2.0, 0.5 - d2 / 2.0, 0.0).min(0.5 - EPS)
        }
    } else {
        let d1 = (SIN36 * x - COS36 * z).abs() * 4.46;
        let d2 = (SIN108 * (x - 1.0) - COS108 * z).abs() * 4.46;
        max3(0.5 - d1 / 2.0, 0.5 - d2 / 2.0, 0.0).min(0.5 - EPS)
    }
}

/// Half a dart of the P2 and P3 Penrose tilings (`tiling_penrose_halfdart`).
fn penrose_halfdart(x: f64, z: f64, depth: i32, rhombs: bool) -> f64 {
    let mut x = x;
    let z = z.abs();
    if depth > 0 {
        if z < (x - INVPHI) * TAN108 {
            let rx = x * COS36 + z * SIN36;
            let rz = z * COS36 - x * SIN36;
            return penrose_halfkite(rx * PHI, rz * PHI, depth - 1, rhombs);
        }
        x -= 1.0;
        let rx = x * COS144 + z * SIN144;
        let rz = z * COS144 - x * SIN144;
        return penrose_halfdart(rx * PHI, rz * PHI, depth - 1, rhombs);
    }
    if rhombs {
        let d1 = (SIN36 * x - COS36 * z).abs() * 5.55;
        let d2 = (SIN144 * (x - 1.0) - COS144 * z).abs() * 5.55;
        max3(0.5 - d1 / 2.0, 0.5 - d2 / 2.0, 0.0).min(0.5 - EPS)
    } else {
        let d1 = z.abs() * 4.46;
        let d2 = (SIN144 * (x - 1.0) - COS144 * z).abs() * 4.46;
        max3(1.0 - d1 / 2.0, 1.0 - d2 / 2.0, 0.5 + EPS)
    }
}

/// The five-fold symmetry of the Penrose tilings: mirrored to `z ≥ 0` and turned into
/// the sector within 36° of +x (`r` the distance from the origin).
fn pentagon_symmetry(x: &mut f64, z: &mut f64, r: f64) {
    *z = z.abs();
    if *x < r * COS36 {
        let (s, c) = if *x < r * COS108 {
            (SIN144, COS144)
        } else {
            (SIN72, COS72)
        };
        let rx = *x * c + *z * s;
        let rz = *z * c - *x * s;
        *x = rx;
        *z = rz.abs();
    }
}

/// Tilings 26 (kites and darts, `rhombs` false) and 27 (rhombs), `tiling_penrose`
/// without its centre flag.
fn penrose(x: f64, z: f64, rhombs: bool, centre: bool) -> f64 {
    let (mut x, mut z) = (x, z);
    let r = (x * x + z * z).sqrt();
    if r <= EPSILON {
        return 1.0;
    }
    pentagon_symmetry(&mut x, &mut z, r);
    if rhombs {
        x *= INVPHI;
        z *= INVPHI;
    }
    let dist = (SIN108 * x - COS108 * z).abs() / COS18;
    let mut depth = 0.max((dist.ln() / SQRPHI.ln()).ceil() as i32);
    x *= INVSQRPHI.powf(depth as f64);
    z *= INVSQRPHI.powf(depth as f64);
    if depth % 2 != 0 {
        let rx = x * COS36 + z * SIN36;
        let rz = z * COS36 - x * SIN36;
        x = rx;
        z = rz.abs();
    }
    depth *= 2;
    if centre {
        depth += 1;
        x *= INVPHI;
        z *= INVPHI;
    }
    penrose_halfkite(x, z, depth, rhombs)
}

/// Distance term of the P1 pentagons (`tiling_penrose1_pentagon_dist`).
fn p1_pentagon_dist(x: f64) -> f64 {
    (x - 0.5 / TAN36).abs() * 5.55 * INVPHI
}

/// The first pentagon of the P1 tiling (`tiling_penrose1_pentagon1`).
fn p1_pentagon1(x: f64, z: f64, depth: i32) -> f64 {
    let mut x = x;
    let mut z = z.abs();
    let r = (x * x + z * z).sqrt();
    pentagon_symmetry(&mut x, &mut z, r);
    if depth > 0 {
        if z < (x - 0.5 / TAN36) * TAN54 + 0.5 {
            let rx = x - 0.5 / TAN36 - INVPHI * 0.5 * COS72 / SIN36;
            return p1_pentagon2(rx * PHI, z * PHI, depth - 1, false);
        }
        let rx = x * COS36 + z * SIN36;
        let rz = z * COS36 - x * SIN36;
        return p1_star(rx * PHI, rz * PHI, depth - 1);
    }
    let dist = p1_pentagon_dist(x);
    (1.0 / 6.0 - dist / 6.0).clamp(0.0, 1.0 / 6.0 - EPS)
}

/// The second pentagon of the P1 tiling (`tiling_penrose1_pentagon2`).
fn p1_pentagon2(x: f64, z: f64, depth: i32, inside_quad: bool) -> f64 {
    let mut x = x;
    let mut z = z.abs();
    if depth > 0 {
        if inside_quad {
            if z < (x - INVSQRPHI * 0.5 / SIN36) * TAN54 {
                let rx = x - 0.5 / SIN36;
                return p1_pentagon1(rx * PHI, z * PHI, depth - 1);
            } else if z < (x - INVSQRPHI * 0.5 / SIN36) * TAN162 {
                return p1_diamond(-x * PHI, z * PHI, depth - 1, true);
            }
            let rx = x * COS108 - z * SIN108 + INVPHI * 0.5 / SIN36;
            let rz = z * COS108 + x * SIN108;
            return p1_pentagon2(rx * PHI, rz * PHI, depth - 1, true);
        } else if z < (x + 0.5 / SIN36) * TAN18 {
            let rx = x + 0.5 / SIN36 - INVSQRPHI * 0.5 / SIN36;
            return p1_diamond(rx * PHI, z * PHI, depth - 1, false);
        }
        let rx = -(x * COS36 + z * SIN36) - COS72 * 0.5 / SIN36;
        let rz = (z * COS36 - x * SIN36) - SIN72 * 0.5 / SIN36;
        return p1_pentagon3(rx * PHI, rz * PHI, depth - 1, false);
    }
    let r = (x * x + z * z).sqrt();
    pentagon_symmetry(&mut x, &mut z, r);
    let dist = p1_pentagon_dist(x);
    (2.0 / 6.0 - dist / 6.0).clamp(1.0 / 6.0 + EPS, 2.0 / 6.0 - EPS)
}

/// The third pentagon of the P1 tiling (`tiling_penrose1_pentagon3`).
fn p1_pentagon3(x: f64, z: f64, depth: i32, inside_wedge: bool) -> f64 {
    let mut x = x;
    let mut z = z.abs();
    if depth > 0 {
        if inside_wedge && (x > INVSQRPHI * 0.5 * COS72 / SIN36) {
            let rx = -(x - INVSQRPHI * 0.5 * COS72 / SIN36 - INVPHI * 0.5 / TAN36);
            return p1_pentagon2(rx * PHI, z * PHI, depth - 1, true);
        } else if !inside_wedge && (x < 0.5 * COS108 / SIN36) {
            let rx = x * COS144 + z * SIN144 - 0.5 / SIN36;
            let rz = z * COS144 - x * SIN144;
            return p1_pentagon2(rx * PHI, rz * PHI, depth - 1, false);
        } else if !inside_wedge && (z > (x - INVSQRPHI * 0.5 / SIN36) * TAN126) {
            let rx = -(x * COS36 - z * SIN36) - COS72 * 0.5 / SIN36;
            let rz = (z * COS36 + x * SIN36) - SIN72 * 0.5 / SIN36;
            return p1_pentagon3(rx * PHI, rz * PHI, depth - 1, false);
        }
        return p1_boat(x * PHI, z * PHI, depth - 1, inside_wedge);
    }
    let r = (x * x + z * z).sqrt();
    pentagon_symmetry(&mut x, &mut z, r);
    let dist = p1_pentagon_dist(x);
    (3.0 / 6.0 - dist / 6.0).clamp(2.0 / 6.0 + EPS, 3.0 / 6.0 - EPS)
}

/// The pentagram of the P1 tiling (`tiling_penrose1_star`).
fn p1_star(x: f64, z: f64, depth: i32) -> f64 {
    let z = z.abs();
    if depth > 0 {
        if x < INVPHI * 0.5 / TAN36 {
            return p1_pentagon1(x * PHI, z * PHI, depth - 1);
        }
        let rx = -(x - INVPHI / TAN36);
        return p1_pentagon3(rx * PHI, z * PHI, depth - 1, true);
    }
    let dist = (SIN162 * (x - PHI * 0.5 / SIN36) - COS162 * z).abs() * 5.55 * INVPHI;
    (4.0 / 6.0 - dist / 6.0).clamp(3.0 / 6.0 + EPS, 4.0 / 6.0 - EPS)
}

/// The boat of the P1 tiling (`tiling_penrose1_boat`).
fn p1_boat(x: f64, z: f64, depth: i32, inside_wedge: bool) -> f64 {
    let mut x = x;
    let mut z = z.abs();
    if depth > 0 {
        if inside_wedge && (x > PHI * 0.5 * COS108 / SIN36) {
            return p1_pentagon1(-x * PHI, z * PHI, depth - 1);
        }
        let (mut rx, rz) = if inside_wedge {
            (x, z)
        } else {
            (x * COS72 - z * SIN72, z * COS72 + x * SIN72)
        };
        rx += 0.5 / SIN36;
        return p1_pentagon3(rx * PHI, rz * PHI, depth - 1, true);
    }
    let d1 = (x - INVPHI * 0.5 * COS72 / SIN36).abs() * 5.55 * INVPHI;
    x = -x;
    let r = (x * x + z * z).sqrt();
    pentagon_symmetry(&mut x, &mut z, r);
    let d2 = (SIN162 * (x - PHI * 0.5 / SIN36) - COS162 * z).abs() * 5.55 * INVPHI;
    max3(5.0 / 6.0 - d1 / 6.0, 5.0 / 6.0 - d2 / 6.0, 4.0 / 6.0 + EPS).min(5.0 / 6.0 - EPS)
}

/// The diamond of the P1 tiling (`tiling_penrose1_diamond`).
fn p1_diamond(x: f64, z: f64, depth: i32, side_a: bool) -> f64 {
    let z = z.abs();
    if depth > 0 {
        return if side_a {
            p1_pentagon1(x * PHI, z * PHI, depth - 1)
        } else {
            p1_pentagon3(x * PHI, z * PHI, depth - 1, true)
        };
    }
    let dist = (SIN18 * (x + INVPHI * 0.5 / SIN36) - COS18 * z).abs() * 5.55 * INVPHI;
    (1.0 - dist / 6.0).clamp(5.0 / 6.0 + EPS, 1.0 - EPS)
}

/// Tiling 25, the P1 Penrose tiling of pentagons, stars, boats and diamonds
/// (`tiling_penrose1`, a pentagon at the centre).
fn penrose1(x: f64, z: f64) -> f64 {
    let (mut x, mut z) = (x, z);
    let r = (x * x + z * z).sqrt();
    if r <= EPSILON {
        return 1.0;
    }
    pentagon_symmetry(&mut x, &mut z, r);
    let dist = x * 2.0 * TAN36;
    let mut depth = 0.max((dist.ln() / (SQRPHI * SQRPHI).ln()).ceil() as i32);
    x *= (INVSQRPHI * INVSQRPHI).powf(depth as f64);
    z *= (INVSQRPHI * INVSQRPHI).powf(depth as f64);
    depth *= 4;
    p1_pentagon1(x, z, depth)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn values_stay_in_range() {
        for n in 1..=27u8 {
            for i in 0..400 {
                // Off the lattice points, where some tilings fall outside their cells as
                // POV-Ray's do.
                let p = DVec3::new(
                    (i as f64 * 0.37).sin() * 7.3 + 0.0123,
                    0.0,
                    (i as f64 * 0.53).cos() * 6.1 + 0.0271,
                );
                let v = tiling(n, p);
                assert!((0.0..=1.0 + 1e-9).contains(&v), "tiling {n} at {p}: {v}");
            }
        }
    }

    #[test]
    fn square_joints() {
        // 1 on the joints, 0 at the middle of a square.
        assert_eq!(tiling(1, DVec3::new(0.5, 0.0, 0.5)), 0.0);
        assert_eq!(tiling(1, DVec3::new(1.0, 0.0, 0.5)), 1.0);
        assert_eq!(tiling(1, DVec3::new(-0.25, 0.0, 0.5)), 0.5);
    }
}
