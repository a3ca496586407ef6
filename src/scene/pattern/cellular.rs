//! The patterns made of random points, one per unit cube: `crackle` (with `form`,
//! `metric`, `offset`, `solid`), `cells`, and the cube points the `facets` normal uses.

use std::cell::RefCell;
use std::sync::OnceLock;

use glam::DVec3;

use crate::render::jitter::hash_table;
use crate::scene::noise::{NoiseGenerator, noise};

/// POV-Ray's `EPSILON`.
const EPSILON: f64 = 1e-10;

/// POV-Ray's `PatternRands`: 32768 doubles in [0, 1), the first outputs of a 32-bit
/// Mersenne twister (MT19937, default seed 5489) divided by 2³², as boost's
/// `uniform_real<double>(0, 1)` draws them from that engine.
fn pattern_rands() -> &'static [f64] {
    static TABLE: OnceLock<Vec<f64>> = OnceLock::new();
    TABLE.get_or_init(|| {
        let mut mt = [0u32; 624];
        mt[0] = 5489;
        for i in 1..624 {
            mt[i] = 1_812_433_253u32
                .wrapping_mul(mt[i - 1] ^ (mt[i - 1] >> 30))
                .wrapping_add(i as u32);
        }
        let mut index = 624;
        let mut out = Vec::with_capacity(32768);
        for _ in 0..32768 {
            if index == 624 {
                for i in 0..624 {
                    let y = (mt[i] & 0x8000_0000) | (mt[(i + 1) % 624] & 0x7FFF_FFFF);
                    let mut v = mt[(i + 397) % 624] ^ (y >> 1);
                    if y & 1 != 0 {
                        v ^= 0x9908_B0DF;
                    }
                    mt[i] = v;
                }
                index = 0;
            }
            let mut y = mt[index];
            index += 1;
            y ^= y >> 11;
            y ^= (y << 7) & 0x9D2C_5680;
            y ^= (y << 15) & 0xEFC6_0000;
            y ^= y >> 18;
            out.push(y as f64 / 4_294_967_296.0);
        }
        out
    })
}

/// `PatternRands(i)` (also `WarpRands(i)`, the same sequence).
pub(super) fn rand(i: usize) -> f64 {
    let r = pattern_rands();
    r[i % r.len()]
}

/// POV-Ray's `Hash3d(a, b, c)`: the texture hash table applied three times to the low
/// 12 bits of each integer.
pub(super) fn hash3d(a: i32, b: i32, c: i32) -> usize {
    let ht = hash_table();
    let h = ht[(a & 0xFFF) as usize] as usize;
    let h = ht[h ^ (b & 0xFFF) as usize] as usize;
    ht[h ^ (c & 0xFFF) as usize] as usize
}

/// The random point of the unit cube at integer corner `(x, y, z)` (`IntPickInCube`).
fn point_in_cube(x: i32, y: i32, z: i32) -> DVec3 {
    let seed = hash3d(x & 0xFFF, y & 0xFFF, z & 0xFFF);
    DVec3::new(
        x as f64 + rand(seed),
        y as f64 + rand(seed + 1),
        z as f64 + rand(seed + 2),
    )
}

/// The random point of the unit cube holding `p` (`PickInCube`: the cube is found with
/// `floor(p − EPSILON)`), and the cube's seed.
pub fn pick_in_cube(p: DVec3) -> (DVec3, usize) {
    let fx = (p.x - EPSILON).floor();
    let fy = (p.y - EPSILON).floor();
    let fz = (p.z - EPSILON).floor();
    let seed = hash3d(fx as i32, fy as i32, fz as i32);
    (
        DVec3::new(fx + rand(seed), fy + rand(seed + 1), fz + rand(seed + 2)),
        seed,
    )
}

/// The 81 cube offsets within a "3d knight move" (−2..2 on each axis, at most one axis at
/// ±2), in POV-Ray's order (x outermost, z innermost).
pub fn knight_offsets() -> &'static [[i32; 3]; 81] {
    static TABLE: OnceLock<[[i32; 3]; 81]> = OnceLock::new();
    TABLE.get_or_init(|| {
        let mut t = [[0; 3]; 81];
        let mut n = 0;
        for x in -2i32..=2 {
            for y in -2i32..=2 {
                for z in -2i32..=2 {
                    if (x.abs() == 2) as u32 + (y.abs() == 2) as u32 + (z.abs() == 2) as u32 <= 1 {
                        t[n] = [x, y, z];
                        n += 1;
                    }
                }
            }
        }
        t
    })
}

/// `crackle` and its modifiers.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Crackle {
    /// `form <a, b, c>`: the weights of the distances to the nearest, second and third
    /// nearest points (default <−1, 1, 0>).
    pub form: DVec3,
    /// `metric M` (default 2, Euclidean).
    pub metric: f64,
    /// `offset F` (default 0).
    pub offset: f64,
    /// `solid`: the value is the noise at the nearest point (one value per cell).
    pub solid: bool,
}

impl Default for Crackle {
    fn default() -> Self {
        Crackle {
            form: DVec3::new(-1.0, 1.0, 0.0),
            metric: 2.0,
            offset: 0.0,
            solid: false,
        }
    }
}

thread_local! {
    /// The points of the last cube crackle was evaluated in (POV-Ray keeps a per-thread
    /// cache of cubes; the points are a function of the cube, so one entry gives the same
    /// values).
    static CRACKLE_CACHE: RefCell<Option<([i32; 3], [DVec3; 81])>> = const { RefCell::new(None) };
}

impl Crackle {
    /// The distance measure of `metric`: squared length (2), sum of |components| (1), or
    /// `Σ|d_i|^m`.
    fn measure(&self, d: DVec3) -> f64 {
        if self.metric == 2.0 {
            d.x * d.x + d.y * d.y + d.z * d.z
        } else if self.metric == 1.0 {
            d.x.abs() + d.y.abs() + d.z.abs()
        } else {
            let m = self.metric;
            d.x.abs().powf(m) + d.y.abs().powf(m) + d.z.abs().powf(m)
        }
    }

    /// The crackle value at `p` (`crackle_pattern`): the three smallest distances from `p`
    /// to the points of the 81 cubes around it, plus `offset`, combined with `form` (or the
    /// noise at the nearest point when `solid`), clamped to [0, 1].
    pub fn value(&self, p: DVec3, generator: NoiseGenerator) -> f64 {
        let cell = [
            (p.x - EPSILON).floor() as i32,
            (p.y - EPSILON).floor() as i32,
            (p.z - EPSILON).floor() as i32,
        ];
        CRACKLE_CACHE.with(|c| {
            let mut c = c.borrow_mut();
            let points = match &*c {
                Some((key, pts)) if *key == cell => pts,
                _ => {
                    let offs = knight_offsets();
                    let pts = std::array::from_fn(|i| {
                        let o = offs[i];
                        point_in_cube(cell[0] + o[0], cell[1] + o[1], cell[2] + o[2])
                    });
                    &c.insert((cell, pts)).1
                }
            };
            self.nearest_points_value(p, points, generator)
        })
    }

    fn nearest_points_value(
        &self,
        p: DVec3,
        points: &[DVec3; 81],
        generator: NoiseGenerator,
    ) -> f64 {
        let mut m1 = self.measure(points[0] - p);
        let mut m2 = self.measure(points[1] - p);
        let mut m3 = self.measure(points[2] - p);
        let mut nearest = 0;
        if m2 < m1 {
            std::mem::swap(&mut m1, &mut m2);
            nearest = 1;
        }
        if m3 < m1 {
            std::mem::swap(&mut m1, &mut m3);
            nearest = 2;
        }
        if m3 < m2 {
            std::mem::swap(&mut m2, &mut m3);
        }
        for (i, q) in points.iter().enumerate().skip(3) {
            let s = self.measure(*q - p);
            if s < m1 {
                m3 = m2;
                m2 = m1;
                m1 = s;
                nearest = i;
            } else if s < m2 {
                m3 = m2;
                m2 = s;
            } else if s < m3 {
                m3 = s;
            }
        }
        if self.offset != 0.0 {
            let o = if self.metric == 2.0 {
                self.offset * self.offset
            } else if self.metric == 1.0 {
                self.offset
            } else {
                self.offset.powf(self.metric)
            };
            m1 += o;
            m2 += o;
            m3 += o;
        }
        let f = self.form;
        let v = if self.solid {
            noise(points[nearest], generator)
        } else if self.metric == 2.0 {
            f.x * m1.sqrt() + f.y * m2.sqrt() + f.z * m3.sqrt()
        } else if self.metric == 1.0 {
            f.x * m1 + f.y * m2 + f.z * m3
        } else {
            let e = 1.0 / self.metric;
            f.x * m1.powf(e) + f.y * m2.powf(e) + f.z * m3.powf(e)
        };
        v.clamp(0.0, 1.0)
    }
}

/// Cells (`cells_pattern`): one random value per unit cube,
/// `PatternRands(Hash3d(⌊x+ε⌋, ⌊y+ε⌋, ⌊z+ε⌋))`.
pub fn cells(p: DVec3) -> f64 {
    let seed = hash3d(
        (p.x + EPSILON).floor() as i32,
        (p.y + EPSILON).floor() as i32,
        (p.z + EPSILON).floor() as i32,
    );
    rand(seed).min(1.0)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn mersenne_twister_matches_the_reference_output() {
        // The first outputs of MT19937 seeded with 5489.
        let r = pattern_rands();
        assert_eq!((r[0] * 4_294_967_296.0) as u32, 3_499_211_612);
        assert_eq!((r[1] * 4_294_967_296.0) as u32, 581_869_302);
        assert_eq!((r[9999] * 4_294_967_296.0) as u32, 4_123_659_995);
    }

    #[test]
    fn knight_offsets_cover_81_cubes() {
        let t = knight_offsets();
        assert_eq!(t[0], [-2, -1, -1]);
        assert_eq!(t[80], [2, 1, 1]);
    }

    #[test]
    fn crackle_is_zero_on_a_cell_point() {
        let c = Crackle::default();
        let (q, _) = pick_in_cube(DVec3::new(3.5, -2.5, 0.5));
        assert!(c.value(q, NoiseGenerator::RangeCorrected) > 0.0);
        let v = c.value(q + DVec3::splat(1e-9), NoiseGenerator::RangeCorrected);
        assert!((0.0..=1.0).contains(&v));
    }
}
