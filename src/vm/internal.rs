//! POV-Ray's built-in functions (`function { internal(N) }`, as the standard
//! `functions.inc` declares them): their names, how many parameters each takes after
//! `x, y, z` (POV-Ray's trap table, `POVFPU_TrapTable` in fnintern.cpp) and their values.
//!
//! All 79 are evaluated. `f_noise3d` uses the default noise generator (2); `f_ridged_mf`
//! computes its octave weights from each call's parameters, where POV-Ray computes them
//! once, at a function's first call, and keeps them: the two agree whenever a function
//! passes the same `H` and lacunarity every time, as scenes do.

use std::f64::consts::{PI, TAU};

use glam::DVec3;

use crate::scene::noise::{NoiseGenerator, noise};

/// Name and number of extra parameters of each internal function, by number.
const TABLE: &[(&str, u8)] = &[
    ("f_algbr_cyl1", 5),
    ("f_algbr_cyl2", 5),
    ("f_algbr_cyl3", 5),
    ("f_algbr_cyl4", 5),
    ("f_bicorn", 2),
    ("f_bifolia", 2),
    ("f_blob", 5),
    ("f_blob2", 4),
    ("f_boy_surface", 2),
    ("f_comma", 1),
    ("f_cross_ellipsoids", 4),
    ("f_crossed_trough", 1),
    ("f_cubic_saddle", 1),
    ("f_cushion", 1),
    ("f_devils_curve", 1),
    ("f_devils_curve_2d", 6),
    ("f_dupin_cyclid", 6),
    ("f_ellipsoid", 3),
    ("f_enneper", 1),
    ("f_flange_cover", 4),
    ("f_folium_surface", 3),
    ("f_folium_surface_2d", 6),
    ("f_glob", 1),
    ("f_heart", 1),
    ("f_helical_torus", 10),
    ("f_helix1", 7),
    ("f_helix2", 7),
    ("f_hex_x", 1),
    ("f_hex_y", 1),
    ("f_hetero_mf", 6),
    ("f_hunt_surface", 1),
    ("f_hyperbolic_torus", 3),
    ("f_isect_ellipsoids", 4),
    ("f_kampyle_of_eudoxus", 3),
    ("f_kampyle_of_eudoxus_2d", 6),
    ("f_klein_bottle", 1),
    ("f_kummer_surface_v1", 1),
    ("f_kummer_surface_v2", 4),
    ("f_lemniscate_of_gerono", 1),
    ("f_lemniscate_of_gerono_2d", 6),
    ("f_mesh1", 5),
    ("f_mitre", 1),
    ("f_nodal_cubic", 1),
    ("f_odd", 1),
    ("f_ovals_of_cassini", 4),
    ("f_paraboloid", 1),
    ("f_parabolic_torus", 3),
    ("f_ph", 0),
    ("f_pillow", 1),
    ("f_piriform", 1),
    ("f_piriform_2d", 7),
    ("f_poly4", 5),
    ("f_polytubes", 6),
    ("f_quantum", 1),
    ("f_quartic_paraboloid", 1),
    ("f_quartic_saddle", 1),
    ("f_quartic_cylinder", 3),
    ("f_r", 0),
    ("f_ridge", 6),
    ("f_ridged_mf", 6),
    ("f_rounded_box", 4),
    ("f_sphere", 1),
    ("f_spikes", 5),
    ("f_spikes_2d", 4),
    ("f_spiral", 6),
    ("f_steiners_roman", 1),
    ("f_strophoid", 4),
    ("f_strophoid_2d", 7),
    ("f_superellipsoid", 2),
    ("f_th", 0),
    ("f_torus", 2),
    ("f_torus2", 3),
    ("f_torus_gumdrop", 1),
    ("f_umbrella", 1),
    ("f_witch_of_agnesi", 2),
    ("f_witch_of_agnesi_2d", 6),
    ("f_noise3d", 0),
    ("f_pattern", 0),
    ("f_noise_generator", 1),
];

/// The name of internal function `n`.
pub fn name(n: u16) -> Option<&'static str> {
    TABLE.get(n as usize).map(|e| e.0)
}

/// How many arguments internal function `n` takes (`x, y, z` and its extra ones).
pub fn arity(n: u16) -> Option<usize> {
    TABLE.get(n as usize).map(|e| 3 + e.1 as usize)
}

/// `std::min` of C++: `b` when `b < a`, else `a` (so a NaN in `b` loses, one in `a` wins).
#[inline]
fn smin(a: f64, b: f64) -> f64 {
    if b < a { b } else { a }
}

/// `std::max` of C++: `b` when `a < b`, else `a`.
#[inline]
fn smax(a: f64, b: f64) -> f64 {
    if a < b { b } else { a }
}

/// The clamp most of POV-Ray's algebraic surfaces end with: `min(10, max(k·r, −10))`.
#[inline]
fn clamp10(k: f64, r: f64) -> f64 {
    smin(10.0, smax(k * r, -10.0))
}

/// Most octaves (noise fractals) or tubes (`f_polytubes`) evaluated: POV-Ray loops as many
/// times as a parameter says, which for a huge value never ends; beyond this many the
/// terms add nothing a double can hold anyway.
const MAX_LOOPS: i64 = 10_000;

/// POV-Ray's `M_PI_180` (degrees to radians), as its headers spell it.
const M_PI_180: f64 = 0.017_453_292_519_943_295;

/// The noise generator an internal function's parameter selects: `(int)v & 3`, where 2 is
/// the range-corrected noise, 3 Perlin's and 0 or 1 the original (as `Noise` in
/// texture.cpp treats any other number).
fn generator(v: f64) -> NoiseGenerator {
    match (v as i32) & 3 {
        2 => NoiseGenerator::RangeCorrected,
        3 => NoiseGenerator::Perlin,
        _ => NoiseGenerator::Original,
    }
}

/// The point of a "_2d" curve function, with `x²` and `y²` kept alongside.
struct Plane {
    x: f64,
    y: f64,
    z: f64,
    x2: f64,
    y2: f64,
}

impl Plane {
    fn new(x: f64, y: f64, z: f64) -> Self {
        Plane {
            x,
            y,
            z,
            x2: x * x,
            y2: y * y,
        }
    }

    /// POV-Ray's `ROT2D(p, d, ang)` (fnintern.cpp): when `p > 0` the curve is swept round
    /// the y axis: `x` becomes the distance from it less `d`, then the (x, y) plane is turned
    /// by `ang` degrees.
    fn rot2d(&mut self, on: f64, d: f64, ang: f64) {
        if on > 0.0 {
            let r = (self.x2 + self.z * self.z).sqrt() - d;
            let th = ang * M_PI_180;
            if th != 0.0 {
                let y = self.y;
                self.x = r * th.cos() - y * th.sin();
                self.y = r * th.sin() + y * th.cos();
            } else {
                self.x = r;
            }
            self.x2 = self.x * self.x;
            self.y2 = self.y * self.y;
        }
    }
}

/// The 2-norm-like cross section of the helix and spiral functions: `(|a|^t + |b|^t)^e`
/// with `t = 2/s`.
fn section(a: f64, b: f64, t: f64, e: f64) -> f64 {
    (a.abs().powf(t) + b.abs().powf(t)).powf(e)
}

/// `fmod(v, m)` made non-negative by adding `m` once (as `f_mesh1` does).
fn wrap(v: f64, m: f64) -> f64 {
    let r = v % m;
    if r < 0.0 { r + m } else { r }
}

/// Evaluates internal function `n`; `args` holds `x, y, z` then the extra parameters.
/// The formulas are POV-Ray's (`fnintern.cpp`, one function per number), operation for
/// operation, so that the values agree to the last bit where the maths library does.
pub fn eval(n: u16, args: &[f64]) -> Result<f64, String> {
    let a = |i: usize| args.get(i).copied().unwrap_or(0.0);
    let q = |i: usize| a(i + 3);
    let (x, y, z) = (a(0), a(1), a(2));
    let (x2, y2, z2) = (x * x, y * y, z * z);
    Ok(match n {
        // f_algbr_cyl1 .. f_algbr_cyl4
        0..=3 => {
            let mut p = Plane::new(x, y, z);
            p.rot2d(q(2), q(3), q(4));
            let (px, py, x2, y2) = (p.x, p.y, p.x2, p.y2);
            match n {
                0 => {
                    let px = px.abs();
                    let r = -(x2 * px - x2 + y2);
                    return Ok(-smin(q(1), smax(q(0) * r, -q(1))));
                }
                1 => {
                    let r = -(2.0 * x2 * x2 - 3.0 * x2 * py + y2 - 2.0 * y2 * py + y2 * y2);
                    smin(q(1), smax(q(0) * r, -q(1)))
                }
                2 => {
                    let r = -(x2 * x2 + x2 * y2 - 2.0 * x2 * py - px * y2 + y2);
                    smin(q(1), smax(q(0) * r, -q(1)))
                }
                _ => {
                    let r = -(x2 * x2 + y2 * y2 + 2.0 * x2 * y2 + 3.0 * x2 * py - y2 * py);
                    smin(q(1), smax(q(0) * r, -q(1)))
                }
            }
        }
        // f_bicorn
        4 => {
            let r = q(1) * q(1);
            let r2 = x2 + z2 + 2.0 * q(1) * y - r;
            let r = y2 * (r - (x2 + z2)) - r2 * r2;
            clamp10(q(0), r)
        }
        // f_bifolia
        5 => {
            let r = x2 + y * y + z2;
            let r = -(r * r - q(1) * (x2 + z2) * y);
            clamp10(q(0), r)
        }
        // f_blob
        6 => {
            let r2 = q(0) * 0.5;
            let r = ((x + r2) * (x + r2) + y2 + z2) * q(2) * q(2);
            let r = if r > 1.0 { 1.0 } else { r };
            let t = ((x - r2) * (x - r2) + y2 + z2) * q(4) * q(4);
            let t = if t > 1.0 { 1.0 } else { t };
            -(q(1) * (1.0 - r) * (1.0 - r) + q(3) * (1.0 - t) * (1.0 - t))
        }
        // f_blob2
        7 => {
            let r = (-(x2 + y2 + z2) * q(1)).exp()
                + (-((x - q(0)) * (x - q(0)) + y2 + z2) * q(1)).exp();
            q(3) - r * q(2)
        }
        // f_boy_surface
        8 => {
            let s2 = 2.0f64.sqrt();
            let r2 = 1.0 - z;
            let ph = x2 + y2;
            let r = q(1)
                * (64.0 * r2 * r2 * r2 * z2 * z
                    - 48.0 * r2 * r2 * z2 * (3.0 * x2 + 3.0 * y2 + 2.0 * z2)
                    + 12.0
                        * r2
                        * z
                        * (27.0 * ph * ph - 24.0 * z2 * ph
                            + 36.0 * s2 * y * z * (y2 - 3.0 * x2)
                            + 4.0 * z2 * z2)
                    + (9.0 * x2 + 9.0 * y2 - 2.0 * z2)
                        * (-81.0 * ph * ph - 72.0 * z2 * ph
                            + 108.0 * s2 * x * z * (x2 - 3.0 * y2)
                            + 4.0 * z2 * z2));
            clamp10(q(0), r)
        }
        // f_comma
        9 => {
            let x = if x == 0.0 && z == 0.0 { 0.0001 } else { x };
            let th = z.atan2(x);
            let r = ((x + q(0) * 0.25) * (x + q(0) * 0.25) + z * z).sqrt();
            let t = (th * 0.5).cos() * q(0) * 0.5
                - ((r - q(0) * 0.75) * (r - q(0) * 0.75) + y * y).sqrt();
            let t = smin(z, t);
            let r = q(0) * 0.5 - ((x - q(0) * 0.5) * (x - q(0) * 0.5) + z * z + y * y).sqrt();
            -smax(t, r)
        }
        // f_cross_ellipsoids, f_isect_ellipsoids, f_flange_cover
        10 | 19 | 32 => {
            let e1 = (-(x2 * q(0) + y2 * q(0) + z2) * q(1)).exp();
            let e2 = (-(x2 * q(0) + y2 + z2 * q(0)) * q(1)).exp();
            let e3 = (-(x2 + y2 * q(0) + z2 * q(0)) * q(1)).exp();
            let r = match n {
                10 => smax(smax(e1, e2), e3),
                32 => smin(smin(e1, e2), e3),
                _ => e1 + e2 + e3,
            };
            q(3) - r * q(2)
        }
        // f_crossed_trough
        11 => clamp10(q(0), x * x * z * z - y),
        // f_cubic_saddle
        12 => clamp10(q(0), -(x * x * x - y * y * y - z)),
        // f_cushion, f_odd (the same polynomial)
        13 | 43 => {
            let r = z2 * x2 - z2 * z2 - 2.0 * z * x2 + 2.0 * z2 * z + x2
                - z2
                - (x2 - z) * (x2 - z)
                - y2 * y2
                - 2.0 * x2 * y2
                - y2 * z2
                + 2.0 * y2 * z
                + y2;
            clamp10(q(0), r)
        }
        // f_devils_curve
        14 => clamp10(
            q(0),
            -(x2 * x2 + 2.0 * x2 * z2 - 0.36 * x2 - y2 * y2 + 0.25 * y2 + z2 * z2),
        ),
        // f_devils_curve_2d
        15 => {
            let mut p = Plane::new(x, y, z);
            p.rot2d(q(3), q(4), q(5));
            let r = -(p.x2 * (p.x2 - q(1) * q(1)) - p.y2 * (p.y2 - q(2) * q(2)));
            clamp10(q(0), r)
        }
        // f_dupin_cyclid
        16 => {
            let r2 = q(5) * q(5);
            let ph = q(2) * q(2);
            let th = q(4) * q(4);
            let p1 = ph - th - (q(3) + q(1)) * (q(3) + q(1));
            let p2 = ph - th - (q(3) - q(1)) * (q(3) - q(1));
            let p3 = q(3) * q(3);
            let p4 = q(1) * q(1);
            let r = -(p1 * p2 * (x2 * x2 + y2 * y2 + z2 * z2)
                + 2.0 * (p1 * p2 * (x2 * y2 + x2 * z2 + y2 * z2))
                + 2.0
                    * r2
                    * ((-th - p3 + ph + p4) * (2.0 * x * q(3) + 2.0 * y * q(4) - r2)
                        - 4.0 * q(4) * ph * y)
                    * (x2 + y2 + z2)
                + 4.0 * r2 * r2 * (q(3) * x + q(4) * y) * (-r2 + q(4) * y + q(3) * x)
                + 4.0 * r2 * r2 * p4 * y2
                + r2 * r2 * r2 * r2);
            clamp10(q(0), r)
        }
        // f_ellipsoid
        17 => (x * x * q(0) * q(0) + y * y * q(1) * q(1) + z * z * q(2) * q(2)).sqrt(),
        // f_enneper: POV-Ray writes 2/3, 1/4, 8/9 and 2/9 in integer arithmetic, all 0.
        18 => {
            let z = if z.abs() < 0.2 { 0.2 } else { z };
            let r = (y2 - x2) / (2.0 * z) + 2.0 * z2 / 9.0;
            let r2 = (y2 - x2) / (4.0 * z) - 0.0 * (x2 + y2);
            let r = -(r * r * r - 6.0 * r2 * r2);
            clamp10(q(0), r)
        }
        // f_folium_surface
        20 => clamp10(
            q(0),
            (y2 + z2) * (1.0 + (q(2) - 4.0 * q(1)) * x) + x2 * (1.0 + q(2)),
        ),
        // f_folium_surface_2d
        21 => {
            let mut p = Plane::new(x, y, z);
            p.rot2d(q(3), q(4), q(5));
            let r = -(p.y2 * (1.0 + (q(2) - 4.0 * q(1)) * p.x) + p.x2 * (1.0 + q(2)));
            clamp10(q(0), r)
        }
        // f_glob
        22 => clamp10(q(0), 0.5 * x2 * x2 * x + 0.5 * x2 * x2 - (y * y + z * z)),
        // f_heart
        23 => {
            let s = 2.0 * x2 + y2 + z2 - 1.0;
            clamp10(q(0), -(s * s * s - 0.1 * x2 * z2 * z - y2 * z2 * z))
        }
        // f_helical_torus
        24 => {
            let r2 = (x * x + z * z).sqrt();
            let x = if x == 0.0 && z == 0.0 { 0.000001 } else { x };
            let ph = x.atan2(z);
            let t = (r2 - q(0)).atan2(y);
            let r = ((r2 - q(0)) * (r2 - q(0)) + y * y).sqrt();
            let mut th = (ph * q(1) + t * q(2)) % TAU;
            if th < 0.0 {
                th += TAU;
            }
            let t = ((th - PI) * q(8)).atan2(r - q(5));
            let t = (t * q(7) + ph * q(9)).cos() * q(3) + q(4);
            let r2 = q(4) + q(5) - q(0) - r2;
            let th = th - PI;
            let t = t - smin(((r - q(5)) * (r - q(5)) + th * th * q(6)).sqrt(), r + q(5));
            -smax(r2, t)
        }
        // f_helix1
        25 => {
            let r = (x * x + z * z).sqrt();
            let x = if x == 0.0 && z == 0.0 { 0.000001 } else { x };
            let th = z.atan2(x);
            let mut th = (th * q(0) + y * q(1) * q(0)) % TAU;
            if th < 0.0 {
                th += TAU;
            }
            let mut pz = (th - PI) / q(4) / (q(1) * q(0));
            let mut px = r - q(3);
            let r2 = if q(5) == 1.0 {
                (px * px + pz * pz).sqrt()
            } else {
                if q(6) != 0.0 {
                    let c = (q(6) * M_PI_180).cos();
                    let s = (q(6) * M_PI_180).sin();
                    let nx = px * c - pz * s;
                    pz = px * s + pz * c;
                    px = nx;
                }
                if q(5) != 0.0 {
                    section(px, pz, 2.0 / q(5), q(5) * 0.5)
                } else {
                    smax(px.abs(), pz.abs())
                }
            };
            -q(2) + smin(q(3) + r, r2)
        }
        // f_helix2
        26 => {
            let th = y * q(1);
            let ph = th.cos();
            let th = th.sin();
            let x2 = x - q(3) * ph;
            let z2 = z - q(3) * th;
            let px = x2 * ph + z2 * th;
            let pz = -x2 * th + z2 * ph;
            if q(5) == 1.0 {
                return Ok((px * px + pz * pz).sqrt() - q(2));
            }
            let r2 = if q(5) != 0.0 {
                section(px, pz, 2.0 / q(5), q(5) * 0.5)
            } else {
                smax(px.abs(), pz.abs())
            };
            r2 - q(2)
        }
        // f_hex_x, f_hex_y
        27 | 28 => {
            let s3 = 3.0f64.sqrt();
            let mut x1 = ((x.abs() % s3) - s3 / 2.0).abs();
            let mut y1 = ((y.abs() % 3.0) - 1.5).abs();
            let x2 = s3 / 2.0 - x1;
            let y2 = 1.5 - y1;
            if (x1 * x1 + y1 * y1) > (x2 * x2 + y2 * y2) {
                x1 = x2;
                y1 = y2;
            }
            let th = y1.atan2(x1);
            match (n, th < PI / 6.0) {
                (27, true) => x1,
                (27, false) => (PI / 3.0).cos() * x1 + (PI / 3.0).sin() * y1,
                (_, true) => y1,
                (_, false) => (-(PI / 3.0).sin() * x1 + (PI / 3.0).cos() * y1).abs(),
            }
        }
        // f_hetero_mf
        29 => {
            let g = generator(q(5));
            let mut v = DVec3::new(x, y, z);
            let mut signal = (noise(v, g) * 2.0 - 1.0) + q(3);
            v *= q(1);
            let step = q(1).powf(-q(0));
            let mut ea = step;
            let mut i: i64 = 1;
            while (i as f64) < q(2) && i < MAX_LOOPS {
                let mut inc = ((noise(v, g) * 2.0 - 1.0) + q(3)) * ea;
                for _ in 0..(q(4) as i64).clamp(0, MAX_LOOPS) {
                    inc *= signal;
                }
                signal += inc;
                v *= q(1);
                ea *= step;
                i += 1;
            }
            let rem = q(2) - (q(2) as i32) as f64;
            if rem != 0.0 {
                let inc = ((noise(v, g) * 2.0 - 1.0) + q(3)) * ea;
                signal += rem * inc * signal;
            }
            signal
        }
        // f_hunt_surface
        30 => {
            let s = x2 + y2 + z2 - 13.0;
            let t = 3.0 * x2 + y2 - 4.0 * z2 - 12.0;
            clamp10(q(0), -(4.0 * s * s * s + 27.0 * t * t))
        }
        // f_hyperbolic_torus
        31 => {
            let ph = q(1) * q(1);
            let th = q(2) * q(2);
            let r = -(x2 * x2 + 2.0 * x2 * y2 - 2.0 * x2 * z2 - 2.0 * (ph + th) * x2 + y2 * y2
                - 2.0 * y2 * z2
                + 2.0 * (ph - th) * y2
                + z2 * z2
                + 2.0 * (ph + th) * z2
                + (ph - th) * (ph - th));
            clamp10(q(0), r)
        }
        // f_kampyle_of_eudoxus
        33 => clamp10(
            q(0),
            -((y * y + z * z) - q(2) * q(2) * x2 * x2 + q(2) * q(2) * q(1) * q(1) * x2),
        ),
        // f_kampyle_of_eudoxus_2d (POV-Ray multiplies by P1·P2 here, not P1²)
        34 => {
            let mut p = Plane::new(x, y, z);
            p.rot2d(q(3), q(4), q(5));
            let r = -(p.y2 - q(2) * q(2) * p.x2 * p.x2 + q(2) * q(2) * q(1) * q(2) * p.x2);
            clamp10(q(0), r)
        }
        // f_klein_bottle
        35 => {
            let s = x2 + y2 + z2 - 2.0 * y - 1.0;
            let r = -((x2 + y2 + z2 + 2.0 * y - 1.0) * (s * s - 8.0 * z2) + 16.0 * x * z * s);
            clamp10(q(0), r)
        }
        // f_kummer_surface_v1
        36 => clamp10(
            q(0),
            -(x2 * x2 + y2 * y2 + z2 * z2 - x2 - y2 - z2 - x2 * y2 - x2 * z2 - y2 * z2 + 1.0),
        ),
        // f_kummer_surface_v2
        37 => clamp10(
            q(0),
            -(x2 * x2
                + y2 * y2
                + z2 * z2
                + q(1) * (x2 + y2 + z2)
                + q(2) * (x2 * y2 + x2 * z2 + y2 * z2)
                + q(3) * x * y * z
                - 1.0),
        ),
        // f_lemniscate_of_gerono
        38 => clamp10(q(0), -(x2 * x2 - x2 + y2 + z2)),
        // f_lemniscate_of_gerono_2d
        39 => {
            let mut p = Plane::new(x, y, z);
            p.rot2d(q(3), q(4), q(5));
            let r = -(p.y2 - q(2) * q(2) * q(1) * q(1) * p.x2 + q(2) * q(2) * p.x2 * p.x2);
            clamp10(q(0), r)
        }
        // f_mesh1
        40 => {
            let th = PI / q(0);
            let ph = PI / q(1);
            let strand = |r: f64, r2: f64| -(r2 * r2 + r * r).sqrt();
            let r = (wrap(x, q(0) * 2.0) - q(0)).abs() * q(2);
            let r2 = (y - (z * ph).cos() * q(3)) * q(4);
            let t = strand(r, r2);
            let r = (wrap(x - q(0), q(0) * 2.0) - q(0)).abs() * q(2);
            let r2 = (y + (z * ph).cos() * q(3)) * q(4);
            let t = smax(strand(r, r2), t);
            let r = (wrap(z, q(1) * 2.0) - q(1)).abs() * q(2);
            let r2 = (y + (x * th).cos() * q(3)) * q(4);
            let t = smax(strand(r, r2), t);
            let r = (wrap(z - q(1), q(1) * 2.0) - q(1)).abs() * q(2);
            let r2 = (y - (x * th).cos() * q(3)) * q(4);
            -smax(strand(r, r2), t)
        }
        // f_mitre
        41 => clamp10(q(0), -(4.0 * x2 * (x2 + y2 + z2) - y2 * (1.0 - y2 - z2))),
        // f_nodal_cubic
        42 => clamp10(q(0), -(y * y * y + z * z * z - 6.0 * y * z)),
        // f_ovals_of_cassini
        44 => {
            let r2 = x2 + y2 + z2 + q(1) * q(1);
            let r = -(r2 * r2 - q(3) * q(1) * q(1) * (x2 + z2) - q(2) * q(2));
            clamp10(q(0), r)
        }
        // f_paraboloid
        45 => clamp10(q(0), -(x * x - y + z * z)),
        // f_parabolic_torus
        46 => {
            let ph = q(1) * q(1);
            let th = q(2) * q(2);
            let r = -(x2 * x2 + 2.0 * x2 * y2 - 2.0 * x2 * z - (ph + th) * x2 + y2 * y2
                - 2.0 * y2 * z
                + (ph - th) * y2
                + z2
                + (ph + th) * z
                + (ph - th) * (ph - th));
            clamp10(q(0), r)
        }
        // f_ph
        47 => (x * x + z * z).sqrt().atan2(y),
        // f_pillow
        48 => clamp10(q(0), x2 * x2 + y2 * y2 + z2 * z2 - (x2 + y2 + z2)),
        // f_piriform
        49 => -clamp10(q(0), -((x2 * x2 - x2 * x) + y * y + z * z)),
        // f_piriform_2d
        50 => {
            let mut p = Plane::new(x, y, z);
            p.rot2d(q(4), q(5), q(6));
            let r =
                -(p.y * p.y - q(1) * q(3) * q(3) * p.x2 * p.x - q(2) * q(3) * q(3) * p.x2 * p.x2);
            clamp10(q(0), r)
        }
        // f_poly4
        51 => {
            let t = q(0) + q(1) * y + q(2) * y2 + q(3) * y2 * y + q(4) * y2 * y2;
            let t = if t < -5.0 { -5.0 } else { t };
            -t + (x * x + z * z).sqrt()
        }
        // f_polytubes
        52 => {
            let r2 = q(1) + q(2) * y + q(3) * y2 + q(4) * y2 * y + q(5) * y2 * y2;
            let mut r = -10000.0;
            for i in 0..(q(0) as i64).clamp(0, MAX_LOOPS) {
                let an = 2.0 * PI / q(0) * i as f64;
                let dx = x - r2 * an.sin();
                let dz = z - r2 * an.cos();
                r = smax(r, -(dx * dx + dz * dz).sqrt());
            }
            -r
        }
        // f_quantum
        53 => {
            let x = if x == 0.0 && z == 0.0 { 1e-6 } else { x };
            let r = (x * x + z * z).sqrt();
            let th = r.atan2(y).cos();
            let r = (r * r + y * y).sqrt() * 2.0;
            let t = r * r * (-r * 0.33333333).exp() * (3.0 * th * th - 1.0);
            (t * t - 12.0) * (-0.1)
        }
        // f_quartic_paraboloid
        54 => clamp10(q(0), -(x2 * x2 + z2 * z2 - y)),
        // f_quartic_saddle
        55 => clamp10(q(0), -(x2 * x2 - z2 * z2 - y)),
        // f_quartic_cylinder
        56 => clamp10(
            q(0),
            -((x2 + z2) * y * y + q(2) * q(2) * (x2 + z2) - q(2) * q(2) * q(1) * q(1)),
        ),
        // f_r
        57 => (x * x + y * y + z * z).sqrt(),
        // f_ridge
        58 => {
            let e = DVec3::new(x, y, z);
            let g = generator(q(5));
            let (lambda, omega) = (q(0), q(2));
            let (mut l, mut o) = (lambda, omega);
            let octaves = q(1) as i32;
            let loops = (octaves as i64).min(MAX_LOOPS) as i32;
            let (off, ridge) = (q(3), q(4));
            let rscale = 1.0 / smax(ridge, 1.0 - ridge);
            let scale = 1.0 / smax(off, 1.0 - off);
            let resid = q(1) - octaves as f64;
            let v = (noise(e, g) - ridge).abs() * rscale;
            let mut value = v - off;
            let mut tot = 1.0;
            for _ in 2..=loops {
                let v = (noise(e * l, g) - ridge).abs() * rscale;
                value += o * (v - off);
                tot += o;
                l *= lambda;
                o *= omega;
            }
            if resid != 0.0 {
                let v = (noise(e * l, g) - ridge).abs() * rscale;
                value += o * (v - off) * resid;
                tot += o * resid;
            }
            value * scale / tot
        }
        // f_ridged_mf: octave i is weighted by `(L^i)^−H`, L^i built by repeated products
        // (POV-Ray fills that table once, from the first call's parameters).
        59 => {
            let g = generator(q(5));
            let mut v = DVec3::new(x, y, z);
            let ridge = |v: DVec3| {
                let s = (noise(v, g) * 2.0 - 1.0).abs();
                let s = q(3) - s;
                s * s
            };
            let mut signal = ridge(v);
            let mut result = signal;
            let mut freq = 1.0;
            let mut i: i64 = 1;
            while (i as f64) < q(2) && i < MAX_LOOPS {
                freq *= q(1);
                v *= q(1);
                let weight = (signal * q(4)).clamp(0.0, 1.0);
                signal = ridge(v) * weight;
                result += signal * freq.powf(-q(0));
                i += 1;
            }
            result
        }
        // f_rounded_box
        60 => {
            let (r, bx, by, bz) = (q(0), q(1), q(2), q(3));
            let (ex, ey, ez) = (bx - r, by - r, bz - r);
            let x3 = if x < ex { 0.0 } else { x - ex };
            let y3 = if y < ey { 0.0 } else { y - ey };
            let z3 = if z < ez { 0.0 } else { z - ez };
            let (ex, ey, ez) = (r - bx, r - by, r - bz);
            let px = smax(if x > ex { 0.0 } else { ex - x }, x3);
            let py = smax(if y > ey { 0.0 } else { ey - y }, y3);
            let pz = smax(if z > ez { 0.0 } else { ez - z }, z3);
            -r + (px * px + py * py + pz * pz).sqrt() - 1e-6
        }
        // f_sphere
        61 => -q(0) + (x * x + y * y + z * z).sqrt(),
        // f_spikes
        62 => {
            let r = (-(x2 + y2 + z2) * q(3)).exp() * q(4)
                - (-(x2 * q(0) + y2 * q(0) + z2) * q(1)).exp()
                - (-(x2 * q(0) + y2 + z2 * q(0)) * q(1)).exp()
                - (-(x2 + y2 * q(0) + z2 * q(0)) * q(1)).exp();
            -r * q(2)
        }
        // f_spikes_2d
        63 => -(q(0) * (q(1) * x).cos() * (q(2) * z).cos() * (-q(3) * (x * x + z * z)).exp() - y),
        // f_spiral
        64 => {
            let r = (x * x + z * z).sqrt();
            let x = if x == 0.0 && z == 0.0 { 0.000001 } else { x };
            let th = z.atan2(x);
            let r = r + q(0) * th / TAU;
            let r2 = r % q(0) - q(0) * 0.5;
            let r2 = if q(5) == 1.0 {
                (r2 * r2 + y * y).sqrt()
            } else if q(5) != 0.0 {
                let t = 2.0 / q(5);
                section(r2, y, t, 1.0 / t)
            } else {
                smax(r2.abs(), y.abs())
            };
            let r = (x * x + y * y + z * z).sqrt();
            -smin(q(2) - r, q(1) - smin(r2, r))
        }
        // f_steiners_roman
        65 => clamp10(q(0), -(x2 * y2 + x2 * z2 + y2 * z2 + x * y * z)),
        // f_strophoid
        66 => {
            let r2 = q(3) * q(3);
            let r = -((q(2) - x) * (y * y + z * z) - r2 * q(1) * x2 - r2 * x2 * x);
            clamp10(q(0), r)
        }
        // f_strophoid_2d
        67 => {
            let mut p = Plane::new(x, y, z);
            p.rot2d(q(4), q(5), q(6));
            let r2 = q(3) * q(3);
            let r = -((q(2) - p.x) * p.y2 - r2 * q(1) * p.x2 - r2 * p.x2 * p.x);
            clamp10(q(0), r)
        }
        // f_superellipsoid
        68 => {
            let (e, n) = (q(0), q(1));
            let pe = 2.0 / e;
            let inv_n = 1.0 / n;
            1.0 - ((x.abs().powf(pe) + y.abs().powf(pe)).powf(e * inv_n)
                + z.abs().powf(2.0 * inv_n))
            .powf(n * 0.5)
        }
        // f_th
        69 => x.atan2(z),
        // f_torus
        70 => {
            let xr = (x * x + z * z).sqrt() - q(0);
            -q(1) + (xr * xr + y * y).sqrt()
        }
        // f_torus2
        71 => {
            let ph = q(1) * q(1);
            let th = q(2) * q(2);
            let r = -(x2 * x2 + y2 * y2 + z2 * z2 + 2.0 * x2 * y2 + 2.0 * x2 * z2 + 2.0 * y2 * z2
                - 2.0 * (ph + th) * x2
                + 2.0 * (ph - th) * y2
                - 2.0 * (ph + th) * z2
                + (ph - th) * (ph - th));
            clamp10(q(0), r)
        }
        // f_torus_gumdrop
        72 => clamp10(
            q(0),
            -(4.0 * (x2 * x2 + (y2 + z2) * (y2 + z2)) + 17.0 * x2 * (y2 + z2)
                - 20.0 * (x2 + y2 + z2)
                + 17.0),
        ),
        // f_umbrella
        73 => clamp10(q(0), -(x * x - y * z * z)),
        // f_witch_of_agnesi
        74 => clamp10(q(0), -(q(1) * (y - 1.0) + (x * x + z * z) * y)),
        // f_witch_of_agnesi_2d
        75 => {
            let mut p = Plane::new(x, y, z);
            p.rot2d(q(3), q(4), q(5));
            let r = -(q(1) * q(1) * p.y + p.x2 * p.y - q(2));
            clamp10(q(0), r)
        }
        // f_noise3d (the scene's default generator)
        76 => noise(DVec3::new(x, y, z), NoiseGenerator::default()),
        // f_pattern called directly: it has no pattern, and gives 0 as POV-Ray's does.
        77 => 0.0,
        // f_noise_generator
        78 => noise(DVec3::new(x, y, z), generator(q(0))),
        _ => return Err(format!("there is no internal function {n}")),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn table_matches_functions_inc_numbering() {
        assert_eq!(name(0), Some("f_algbr_cyl1"));
        assert_eq!(name(61), Some("f_sphere"));
        assert_eq!(name(76), Some("f_noise3d"));
        assert_eq!(arity(70), Some(5));
    }

    #[test]
    fn huge_loop_counts_end() {
        // Octaves and tube counts far beyond any scene's: evaluated in bounded time.
        for n in [29u16, 59] {
            eval(n, &[0.3, 0.2, 0.1, 0.5, 2.0, 1e300, 0.3, 1e12, 2.0]).unwrap();
        }
        eval(58, &[0.3, 0.2, 0.1, 2.0, 1e300, 0.5, 0.6, 0.3, 1.0]).unwrap();
        eval(52, &[0.3, 0.2, 0.1, 1e300, 0.5, 0.0, 0.0, 0.0, 0.0]).unwrap();
    }

    #[test]
    fn simple_shapes() {
        assert_eq!(eval(61, &[3.0, 4.0, 0.0, 1.0]).unwrap(), 4.0);
        assert_eq!(eval(57, &[3.0, 4.0, 0.0]).unwrap(), 5.0);
        // A torus of radii 2 and 0.5: the tube's surface at x = 2.5.
        assert!(eval(70, &[2.5, 0.0, 0.0, 2.0, 0.5]).unwrap().abs() < 1e-12);
        assert_eq!(eval(77, &[1.0, 2.0, 3.0]).unwrap(), 0.0);
        assert!(eval(79, &[0.0; 3]).is_err());
        assert_eq!(name(79), None);
    }

    /// Every internal function against the values POV-Ray 3.7.0.10 prints for the same
    /// arguments (860 cases: five points and two or three parameter sets each, including the
    /// swept and turned variants of the `_2d` curves and all four noise generators).
    #[test]
    fn agrees_with_povray() {
        let data = include_str!("testdata/internal-values.txt");
        let mut seen = std::collections::BTreeSet::new();
        let mut cases = 0;
        for line in data.lines().filter(|l| !l.starts_with('#')) {
            let w: Vec<&str> = line.split_whitespace().collect();
            let want: f64 = w[0].parse().unwrap();
            let n: u16 = w[1].parse().unwrap();
            assert_eq!(name(n), Some(w[2]), "{line}");
            let args: Vec<f64> = w[3..].iter().map(|v| v.parse().unwrap()).collect();
            assert_eq!(arity(n), Some(args.len()), "{line}");
            let got = eval(n, &args).unwrap();
            // POV-Ray prints 16 decimals; the rest is the last bit of pow/exp.
            let tol = 1e-13 * want.abs().max(1.0);
            assert!((got - want).abs() <= tol, "{line}: got {got:.16}");
            seen.insert(n);
            cases += 1;
        }
        assert_eq!(cases, 860);
        // All of them but f_pattern (77), which needs a pattern.
        assert_eq!(seen.len(), TABLE.len() - 1);
    }
}
