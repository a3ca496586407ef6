//! POV-Ray 3.7's lattice noise: `Noise` (scalar, generators 1, 2 and 3), `DNoise` (vector)
//! and the Perlin gradient noise behind generator 3, with the turbulence sums built on them.
//!
//! All of it is a pure function of the point, reproduced operation by operation (double
//! precision, products and sums in POV-Ray's order, no fused multiply-add) so that the
//! patterns and bump maps built on it match POV-Ray's renders.

use std::sync::OnceLock;

use glam::DVec3;

use crate::render::jitter::hash_table;

/// The 267 random coefficients of POV-Ray's noise (its "RTable" source values). The table
/// used for evaluation interleaves them with their halves, see [`r_table`].
#[rustfmt::skip]
const R_VALUES: [f64; 267] = [
    -1.0, 0.604974, -0.937102, 0.414115, 0.576226, -0.0161593, 0.432334, 0.103685,
    0.590539, 0.0286412, 0.46981, -0.84622, -0.0734112, -0.304097, -0.40206, -0.210132,
    -0.919127, 0.652033, -0.83151, -0.183948, -0.671107, 0.852476, 0.043595, -0.404532,
    0.75494, -0.335653, 0.618433, 0.605707, 0.708583, -0.477195, 0.899474, 0.490623,
    0.221729, -0.400381, -0.853727, -0.932586, 0.659113, 0.961303, 0.325948, -0.750851,
    0.842466, 0.734401, -0.649866, 0.394491, -0.466056, -0.434073, 0.109026, 0.0847028,
    -0.738857, 0.241505, 0.16228, -0.71426, -0.883665, -0.150408, -0.90396, -0.686549,
    -0.785214, 0.488548, 0.0246433, 0.142473, -0.602136, 0.375845, -0.00779736, 0.498955,
    -0.268147, 0.856382, -0.386007, -0.596094, -0.867735, -0.570977, -0.914366, 0.28896,
    0.672206, -0.233783, 0.94815, 0.895262, 0.343252, -0.173388, -0.767971, -0.314748,
    0.824308, -0.342092, 0.721431, -0.24004, -0.63653, 0.553277, 0.376272, 0.158984,
    -0.452659, 0.396323, -0.420676, -0.454154, 0.122179, 0.295857, 0.0664225, -0.202075,
    -0.724788, 0.453513, 0.224567, -0.908812, 0.176349, -0.320516, -0.697139, 0.742702,
    -0.900786, 0.471489, -0.133532, 0.119127, -0.889769, -0.23183, -0.669673, -0.046891,
    -0.803433, -0.966735, 0.475578, -0.652644, 0.0112459, -0.730007, 0.128283, 0.145647,
    -0.619318, 0.272023, 0.392966, 0.646418, -0.0207675, -0.315908, 0.480797, 0.535668,
    -0.250172, -0.83093, -0.653773, -0.443809, 0.119982, -0.897642, 0.89453, 0.165789,
    0.633875, -0.886839, 0.930877, -0.537194, 0.587732, 0.722011, -0.209461, -0.0424659,
    -0.814267, -0.919432, 0.280262, -0.66302, -0.558099, -0.537469, -0.598779, 0.929656,
    -0.170794, -0.537163, 0.312581, 0.959442, 0.722652, 0.499931, 0.175616, -0.534874,
    -0.685115, 0.444999, 0.17171, 0.108202, -0.768704, -0.463828, 0.254231, 0.546014,
    0.869474, 0.875212, -0.944427, 0.130724, -0.110185, 0.312184, -0.33138, -0.629206,
    0.0606546, 0.722866, -0.0979477, 0.821561, 0.0931258, -0.972808, 0.0318151, -0.867033,
    -0.387228, 0.280995, -0.218189, -0.539178, -0.427359, -0.602075, 0.311971, 0.277974,
    0.773159, 0.592493, -0.0331884, -0.630854, -0.269947, 0.339132, 0.581079, 0.209461,
    -0.317433, -0.284993, 0.181323, 0.341634, 0.804959, -0.229572, -0.758907, -0.336721,
    0.605463, -0.991272, -0.0188754, -0.300191, 0.368307, -0.176135, -0.3832, -0.749569,
    0.62356, -0.573938, 0.278309, -0.971313, 0.839994, -0.830686, 0.439078, 0.66128,
    0.694514, 0.0565042, 0.54342, -0.438804, -0.0228428, -0.687068, 0.857267, 0.301991,
    -0.494255, -0.941039, 0.775509, 0.410575, -0.362081, -0.671534, -0.348379, 0.932433,
    0.886442, 0.868681, -0.225666, -0.062211, -0.0976425, -0.641444, -0.848112, 0.724697,
    0.473503, 0.998749, 0.174701, 0.559625, -0.029099, -0.337392, -0.958129, -0.659785,
    0.236042, -0.246937, 0.659449, -0.027512, 0.821897, -0.226215, 0.0181735, 0.500481,
    -0.420127, -0.427878, 0.566186,
];

/// `RT[2k] = R[k]`, `RT[2k+1] = 0.5·R[k]` (534 entries).
#[cfg_attr(all(target_arch = "x86_64", target_feature = "avx2"), allow(dead_code))]
fn r_table() -> &'static [f64; 534] {
    &R_TABLE
}

/// [`r_table`], made when the program is compiled.
const RT: [f64; 534] = make_r_table();

/// [`RT`] in one place in memory.
#[cfg_attr(all(target_arch = "x86_64", target_feature = "avx2"), allow(dead_code))]
static R_TABLE: [f64; 534] = RT;

const fn make_r_table() -> [f64; 534] {
    let mut t = [0.0; 534];
    let mut k = 0;
    while k < 267 {
        t[2 * k] = R_VALUES[k];
        t[2 * k + 1] = 0.5 * R_VALUES[k];
        k += 1;
    }
    t
}

/// Which scalar noise a pattern uses (`noise_generator 1|2|3`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum NoiseGenerator {
    /// 1: the original noise, `sum + 0.5` clamped to [0, 1].
    Original,
    /// 2: the range-corrected noise, POV-Ray's default from version 3.5 on.
    #[default]
    RangeCorrected,
    /// 3: Perlin gradient noise.
    Perlin,
}

impl NoiseGenerator {
    /// The generator numbered `n` (1, 2 or 3).
    pub fn from_number(n: i64) -> Option<Self> {
        match n {
            1 => Some(NoiseGenerator::Original),
            2 => Some(NoiseGenerator::RangeCorrected),
            3 => Some(NoiseGenerator::Perlin),
            _ => None,
        }
    }
}

/// One axis of the lattice set-up: integer cell (with POV-Ray's biased floor for negative
/// values), lattice index `(cell + 10000) & 0xFFF`, fraction `f`, `f − 1`, smoothstep
/// `s = f²(3 − 2f)` and `1 − s`.
#[derive(Clone, Copy)]
struct Axis {
    i: usize,
    f: f64,
    f1: f64,
    s: f64,
    t: f64,
}

#[inline]
fn axis(c: f64) -> Axis {
    let t = if c >= 0.0 { c } else { c - (1.0 - 1e-10) };
    // POV-Ray's `(int)` on x86: truncation, and INT_MIN for a value out of range (or NaN).
    let ci = if t > -2_147_483_649.0 && t < 2_147_483_648.0 {
        t as i32
    } else {
        i32::MIN
    };
    let i = (ci.wrapping_add(10000) & 0xFFF) as usize;
    let f = c - ci as f64;
    let s = f * f * (3.0 - 2.0 * f);
    Axis {
        i,
        f,
        f1: f - 1.0,
        s,
        t: 1.0 - s,
    }
}

/// `term(m, w, X, Y, Z) = w·(RT[m+1] + RT[m+2]·X + RT[m+4]·Y + RT[m+6]·Z)`, left to right,
/// with `m` the corner's index plus `OFF` (0, 8 or 16). Corner indices are at most 510, so
/// masking with 511 changes nothing and lets the compiler drop the bounds checks.
#[inline]
fn term<const OFF: usize>(rt: &[f64; 534], m: usize, w: f64, x: f64, y: f64, z: f64) -> f64 {
    let m = (m & 511) + OFF;
    w * (rt[m + 1] + rt[m + 2] * x + rt[m + 4] * y + rt[m + 6] * z)
}

/// The eight lattice corners of a point: hash indices into the coefficient table, weights and
/// local coordinates, in the order `Noise` sums them (x fastest, then y, then z).
struct Lattice {
    m: [usize; 8],
    w: [f64; 8],
    x: [f64; 8],
    y: [f64; 8],
    z: [f64; 8],
}

/// The coefficient numbers (0 to 255; the corner's coefficients start at twice that in
/// [`RT`]) of the eight lattice corners around the cell of the axes `x`, `y`, `z`, in
/// the order `Noise` sums them (x fastest, then y, then z): POV-Ray's `Hash2d` of x and
/// y, then `Hash1dRTableIndex` with z.
#[inline(always)]
fn corner_coefficients(x: &Axis, y: &Axis, z: &Axis) -> [usize; 8] {
    // SAFETY: an `Axis`'s lattice index is masked with 0xFFF where `axis` makes it, and
    // the hash table's entries are below 4096.
    unsafe { corners::<0xFF>(x.i, y.i, z.i, hash_table()) }
}

/// [`corner_coefficients`] with the last look-up, `Hash1dRTableIndex`'s, made in `last`
/// and masked with `MASK` (the hash table itself and `0xFF`, or a table derived from its
/// entries).
///
/// # Safety
/// `ix`, `iy` and `iz` must be below 4096 (the lattice indices are masked with 0xFFF
/// where they are made), and `last`'s entries below 4096: the look-ups are unchecked.
#[inline(always)]
unsafe fn corners<const MASK: usize>(
    ix: usize,
    iy: usize,
    iz: usize,
    last: &[u16; 8192],
) -> [usize; 8] {
    debug_assert!(ix < 4096 && iy < 4096 && iz < 4096);
    let ht = hash_table();
    // Every index is below 8192: the table's entries are below 4096, the axis indices
    // below 4096 (4096 after the `+ 1`), and the exclusive or of two numbers below 4096
    // and at most 4096 is below 8192.
    // SAFETY: `i` is below 8192, the length of both tables (see above).
    let at = |t: &[u16; 8192], i: usize| unsafe { *t.get_unchecked(i) } as usize;
    let hash2 = |a: usize, b: usize| at(ht, at(ht, a) ^ b);
    let r_idx = |h: usize, z: usize| at(last, h ^ z) & MASK;
    let h00 = hash2(ix, iy);
    let h10 = hash2(ix + 1, iy);
    let h01 = hash2(ix, iy + 1);
    let h11 = hash2(ix + 1, iy + 1);
    let jz = iz + 1;
    [
        r_idx(h00, iz),
        r_idx(h10, iz),
        r_idx(h01, iz),
        r_idx(h11, iz),
        r_idx(h00, jz),
        r_idx(h10, jz),
        r_idx(h01, jz),
        r_idx(h11, jz),
    ]
}

#[inline(always)]
#[cfg_attr(all(target_arch = "x86_64", target_feature = "avx2"), allow(dead_code))]
fn lattice(p: DVec3) -> Lattice {
    let (ax, ay, az) = (axis(p.x), axis(p.y), axis(p.z));
    let txty = ax.t * ay.t;
    let sxty = ax.s * ay.t;
    let txsy = ax.t * ay.s;
    let sxsy = ax.s * ay.s;
    Lattice {
        m: corner_coefficients(&ax, &ay, &az).map(|c| 2 * c),
        w: [
            txty * az.t,
            sxty * az.t,
            txsy * az.t,
            sxsy * az.t,
            txty * az.s,
            sxty * az.s,
            txsy * az.s,
            sxsy * az.s,
        ],
        x: [ax.f, ax.f1, ax.f, ax.f1, ax.f, ax.f1, ax.f, ax.f1],
        y: [ay.f, ay.f, ay.f1, ay.f1, ay.f, ay.f, ay.f1, ay.f1],
        z: [az.f, az.f, az.f, az.f, az.f1, az.f1, az.f1, az.f1],
    }
}

/// POV-Ray's scalar `Noise(P)` in [0, 1] for the given generator:
/// generator 1 `clamp(sum + 0.5)`, 2 `clamp((sum + 1.05242)·0.48985582)`,
/// 3 `clamp(0.5·(1.59·SolidNoise(P) + 0.985))`, where `sum` is the 8-corner lattice sum.
pub fn noise(p: DVec3, generator: NoiseGenerator) -> f64 {
    if generator == NoiseGenerator::Perlin {
        return (0.5 * (1.59 * solid_noise(p) + 0.985)).clamp(0.0, 1.0);
    }
    let sum = lattice_sum(p);
    let v = match generator {
        NoiseGenerator::Original => sum + 0.5,
        _ => (sum + 1.05242) * 0.48985582,
    };
    v.clamp(0.0, 1.0)
}

/// The 8-corner lattice sum of `Noise` at `p`, before the generator's mapping.
#[inline]
fn lattice_sum(p: DVec3) -> f64 {
    #[cfg(all(target_arch = "x86_64", target_feature = "avx2"))]
    {
        // SAFETY: the build enables AVX2 (this branch is compiled only then).
        unsafe { avx2::lattice_sum(p) }
    }
    #[cfg(not(all(target_arch = "x86_64", target_feature = "avx2")))]
    {
        lattice_sum_portable(p)
    }
}

/// [`lattice_sum`] one corner at a time.
#[cfg_attr(all(target_arch = "x86_64", target_feature = "avx2"), allow(dead_code))]
fn lattice_sum_portable(p: DVec3) -> f64 {
    let rt = r_table();
    let l = lattice(p);
    let mut sum = term::<0>(rt, l.m[0], l.w[0], l.x[0], l.y[0], l.z[0]);
    for k in 1..8 {
        sum += term::<0>(rt, l.m[k], l.w[k], l.x[k], l.y[k], l.z[k]);
    }
    sum
}

/// The order in which `DNoise` sums the corners of [`corner_coefficients`]:
/// (h00,iz) (h10,iz) (h11,iz) (h01,iz) (h01,iz+1) (h11,iz+1) (h10,iz+1) (h00,iz+1).
const DNOISE_ORDER: [usize; 8] = [0, 1, 3, 2, 6, 7, 5, 4];

/// POV-Ray's vector noise `DNoise(P)`: per corner `m`, the x, y, z components use the
/// coefficients at `m`, `m + 8` and `m + 16`, the corners summed in [`DNOISE_ORDER`].
/// Independent of the noise generator.
#[inline]
pub fn dnoise(p: DVec3) -> DVec3 {
    #[cfg(all(target_arch = "x86_64", target_feature = "avx2"))]
    {
        // SAFETY: the build enables AVX2 (this branch is compiled only then).
        unsafe { avx2::dnoise(p) }
    }
    #[cfg(not(all(target_arch = "x86_64", target_feature = "avx2")))]
    {
        dnoise_portable(p)
    }
}

/// [`dnoise`] one corner and one component at a time.
#[cfg_attr(all(target_arch = "x86_64", target_feature = "avx2"), allow(dead_code))]
fn dnoise_portable(p: DVec3) -> DVec3 {
    const ORDER: [usize; 8] = DNOISE_ORDER;
    let rt = r_table();
    let l = lattice(p);
    let k = ORDER[0];
    let (mut x, mut y, mut z) = (
        term::<0>(rt, l.m[k], l.w[k], l.x[k], l.y[k], l.z[k]),
        term::<8>(rt, l.m[k], l.w[k], l.x[k], l.y[k], l.z[k]),
        term::<16>(rt, l.m[k], l.w[k], l.x[k], l.y[k], l.z[k]),
    );
    for &k in &ORDER[1..] {
        x += term::<0>(rt, l.m[k], l.w[k], l.x[k], l.y[k], l.z[k]);
        y += term::<8>(rt, l.m[k], l.w[k], l.x[k], l.y[k], l.z[k]);
        z += term::<16>(rt, l.m[k], l.w[k], l.x[k], l.y[k], l.z[k]);
    }
    DVec3::new(x, y, z)
}

/// `Noise` and `DNoise` with AVX2: the same products and sums as [`lattice_sum_portable`]
/// and [`dnoise_portable`], each in its own lane (no fused multiply-add, the corners summed
/// in the same order), so the values are the same bits.
#[cfg(all(target_arch = "x86_64", target_feature = "avx2"))]
mod avx2 {
    use std::arch::x86_64::*;

    use glam::DVec3;

    use super::{DNOISE_ORDER, RT, corners};

    /// Four doubles, aligned for one load.
    #[derive(Clone, Copy)]
    #[repr(C, align(32))]
    struct Row([f64; 4]);

    /// Per coefficient number `c` (`m = 2c` in [`RT`]), the rows `RT[m+1]`, `RT[m+2]`,
    /// `RT[m+4]`, `RT[m+6]` of the x, y and z components of `DNoise` (offsets 0, 8 and 16;
    /// the fourth lane unused).
    static DNOISE_ROWS: [[Row; 4]; 256] = make_dnoise_rows();

    /// Per coefficient number, `RT[m+1]`, `RT[m+2]`, `RT[m+4]`, `RT[m+6]` (what `Noise`
    /// reads of a corner).
    static NOISE_ROWS: [Row; 256] = make_noise_rows();

    const fn make_dnoise_rows() -> [[Row; 4]; 256] {
        let mut t = [[Row([0.0; 4]); 4]; 256];
        let mut c = 0;
        while c < 256 {
            let m = 2 * c;
            let mut j = 0;
            while j < 4 {
                // Coefficients 1, 2, 4, 6 after the corner's start.
                let k = if j == 0 { 1 } else { 2 * j };
                t[c][j] = Row([RT[m + k], RT[m + 8 + k], RT[m + 16 + k], 0.0]);
                j += 1;
            }
            c += 1;
        }
        t
    }

    /// Per hash table index, 16 times the coefficient number `Hash1dRTableIndex` reads
    /// there (`(entry & 0xFF)·16`): twice that is the byte offset of the corner's row in
    /// [`NOISE_ROWS`], eight times in [`DNOISE_ROWS`], both x86 address scales, so no
    /// shift is needed per corner.
    static ROW_OFFSETS: [u16; 8192] = make_row_offsets();

    const fn make_row_offsets() -> [u16; 8192] {
        let ht = crate::render::jitter::make_hash_table();
        let mut t = [0u16; 8192];
        let mut i = 0;
        while i < 8192 {
            t[i] = (ht[i] & 0xFF) * 16;
            i += 1;
        }
        t
    }

    /// The entry of `table` at `offset` from [`ROW_OFFSETS`]: entries are `16·SCALE`
    /// bytes ([`NOISE_ROWS`]: 2, [`DNOISE_ROWS`]: 8), so `SCALE·offset` is the entry's
    /// byte offset, one of x86's address scales.
    ///
    /// # Safety
    /// `offset` must be one of [`ROW_OFFSETS`]' entries (16 times a number below 256), and
    /// `T` `16·SCALE` bytes: the look-up is unchecked.
    #[inline(always)]
    unsafe fn entry<T, const SCALE: usize>(table: &'static [T; 256], offset: usize) -> &'static T {
        debug_assert!(offset < 4096 && offset.is_multiple_of(16));
        debug_assert_eq!(std::mem::size_of::<T>(), 16 * SCALE);
        // SAFETY: `offset` is 16 times a coefficient number below 256 and an entry is
        // `16·SCALE` bytes, so `SCALE·offset` is the byte offset of that number's entry,
        // inside the table.
        unsafe { &*table.as_ptr().cast::<u8>().add(SCALE * offset).cast::<T>() }
    }

    const fn make_noise_rows() -> [Row; 256] {
        let mut t = [Row([0.0; 4]); 256];
        let mut c = 0;
        while c < 256 {
            let m = 2 * c;
            t[c] = Row([RT[m + 1], RT[m + 2], RT[m + 4], RT[m + 6]]);
            c += 1;
        }
        t
    }

    #[inline]
    #[target_feature(enable = "avx2")]
    fn load(r: &Row) -> __m256d {
        // SAFETY: a `Row` is 32 readable, aligned bytes.
        unsafe { _mm256_load_pd(r.0.as_ptr()) }
    }

    #[inline]
    #[target_feature(enable = "avx2")]
    fn lanes(v: __m256d) -> [f64; 4] {
        let mut a = Row([0.0; 4]);
        // SAFETY: a `Row` is 32 writable, aligned bytes.
        unsafe { _mm256_store_pd(a.0.as_mut_ptr(), v) };
        a.0
    }

    /// The lattice set-up of the three axes at once, as [`super::axis`]: the corners' row
    /// offsets (see [`ROW_OFFSETS`]), then per axis (lanes x, y, z) `f`, `f − 1`, `s`,
    /// `1 − s`.
    struct Setup {
        c: [usize; 8],
        f: [f64; 4],
        f1: [f64; 4],
        s: [f64; 4],
        t: [f64; 4],
    }

    #[inline]
    #[target_feature(enable = "avx2")]
    fn setup(p: DVec3) -> Setup {
        let c = _mm256_set_pd(0.0, p.z, p.y, p.x);
        let ge = _mm256_cmp_pd::<_CMP_GE_OQ>(c, _mm256_setzero_pd());
        let below = _mm256_sub_pd(c, _mm256_set1_pd(1.0 - 1e-10));
        let t = _mm256_blendv_pd(below, c, ge);
        // Truncation, and 0x80000000 for a value out of range or NaN: x86's `(int)`.
        let ci = _mm256_cvttpd_epi32(t);
        let idx = _mm_and_si128(
            _mm_add_epi32(ci, _mm_set1_epi32(10000)),
            _mm_set1_epi32(0xFFF),
        );
        let f = _mm256_sub_pd(c, _mm256_cvtepi32_pd(ci));
        let s = _mm256_mul_pd(
            _mm256_mul_pd(f, f),
            _mm256_sub_pd(_mm256_set1_pd(3.0), _mm256_mul_pd(_mm256_set1_pd(2.0), f)),
        );
        let one = _mm256_set1_pd(1.0);
        let i = [
            _mm_extract_epi32::<0>(idx) as usize,
            _mm_extract_epi32::<1>(idx) as usize,
            _mm_extract_epi32::<2>(idx) as usize,
        ];
        Setup {
            // SAFETY: the indices are masked with 0xFFF above, and the offsets are at
            // most 255·16.
            c: unsafe { corners::<0xFFFF>(i[0], i[1], i[2], &ROW_OFFSETS) },
            f: lanes(f),
            f1: lanes(_mm256_sub_pd(f, one)),
            s: lanes(s),
            t: lanes(_mm256_sub_pd(one, s)),
        }
    }

    /// `w·(((a + b·x) + c·y) + d·z)` lane by lane.
    #[inline]
    #[target_feature(enable = "avx2")]
    fn terms(
        w: __m256d,
        [a, b, c, d]: [__m256d; 4],
        x: __m256d,
        y: __m256d,
        z: __m256d,
    ) -> __m256d {
        let v = _mm256_add_pd(a, _mm256_mul_pd(b, x));
        let v = _mm256_add_pd(v, _mm256_mul_pd(c, y));
        let v = _mm256_add_pd(v, _mm256_mul_pd(d, z));
        _mm256_mul_pd(w, v)
    }

    /// Rows `r0..r3` turned into columns: lane `k` of column `j` is lane `j` of row `k`.
    #[inline]
    #[target_feature(enable = "avx2")]
    fn transpose(r0: __m256d, r1: __m256d, r2: __m256d, r3: __m256d) -> [__m256d; 4] {
        let t0 = _mm256_unpacklo_pd(r0, r1);
        let t1 = _mm256_unpackhi_pd(r0, r1);
        let t2 = _mm256_unpacklo_pd(r2, r3);
        let t3 = _mm256_unpackhi_pd(r2, r3);
        [
            _mm256_permute2f128_pd::<0x20>(t0, t2),
            _mm256_permute2f128_pd::<0x20>(t1, t3),
            _mm256_permute2f128_pd::<0x31>(t0, t2),
            _mm256_permute2f128_pd::<0x31>(t1, t3),
        ]
    }

    /// [`super::lattice_sum_portable`]: the eight corners' terms four at a time (the z = iz
    /// corners, then the z = iz + 1 ones), summed one by one in order.
    #[target_feature(enable = "avx2")]
    pub(super) fn lattice_sum(p: DVec3) -> f64 {
        let Setup { c, f, f1, s, t } = setup(p);
        let [x, x1] = [f[0], f1[0]];
        let [y, y1] = [f[1], f1[1]];
        let xs = _mm256_set_pd(x1, x, x1, x);
        let ys = _mm256_set_pd(y1, y1, y, y);
        let wxy = _mm256_set_pd(s[0] * s[1], t[0] * s[1], s[0] * t[1], t[0] * t[1]);
        let row = |k: usize| load(unsafe { entry::<_, 2>(&NOISE_ROWS, c[k]) });
        let low = transpose(row(0), row(1), row(2), row(3));
        let high = transpose(row(4), row(5), row(6), row(7));
        let low = lanes(terms(
            _mm256_mul_pd(wxy, _mm256_set1_pd(t[2])),
            low,
            xs,
            ys,
            _mm256_set1_pd(f[2]),
        ));
        let high = lanes(terms(
            _mm256_mul_pd(wxy, _mm256_set1_pd(s[2])),
            high,
            xs,
            ys,
            _mm256_set1_pd(f1[2]),
        ));
        let mut sum = low[0];
        sum += low[1];
        sum += low[2];
        sum += low[3];
        sum += high[0];
        sum += high[1];
        sum += high[2];
        sum += high[3];
        sum
    }

    /// [`super::dnoise_portable`].
    #[target_feature(enable = "avx2")]
    pub(super) fn dnoise(p: DVec3) -> DVec3 {
        let v = lanes(dnoise_lanes(p));
        DVec3::new(v[0], v[1], v[2])
    }

    /// [`super::Turbulence::dturb`] with the sum kept in lanes x, y, z:
    /// `r += ω^{i−1}·DNoise(λ^{i−1}·T)` octave by octave.
    #[target_feature(enable = "avx2")]
    pub(super) fn dturb(turb: &super::Turbulence, p: DVec3) -> DVec3 {
        let mut r = dnoise_lanes(p);
        let (mut l, mut o) = (turb.lambda, turb.omega);
        for i in 2..=turb.octaves {
            let v = dnoise_lanes(p * l);
            r = _mm256_add_pd(r, _mm256_mul_pd(_mm256_set1_pd(o), v));
            if i < turb.octaves {
                l *= turb.lambda;
                o *= turb.omega;
            }
        }
        let v = lanes(r);
        DVec3::new(v[0], v[1], v[2])
    }

    /// `DNoise` in lanes x, y, z: per corner, the three components at once.
    #[inline]
    #[target_feature(enable = "avx2")]
    fn dnoise_lanes(p: DVec3) -> __m256d {
        let Setup { c, f, f1, s, t } = setup(p);
        let (txty, sxty, txsy, sxsy) = (t[0] * t[1], s[0] * t[1], t[0] * s[1], s[0] * s[1]);
        let w = [
            txty * t[2],
            sxty * t[2],
            txsy * t[2],
            sxsy * t[2],
            txty * s[2],
            sxty * s[2],
            txsy * s[2],
            sxsy * s[2],
        ];
        let xs = [_mm256_set1_pd(f[0]), _mm256_set1_pd(f1[0])];
        let ys = [_mm256_set1_pd(f[1]), _mm256_set1_pd(f1[1])];
        let zs = [_mm256_set1_pd(f[2]), _mm256_set1_pd(f1[2])];
        let corner = |k: usize| {
            // SAFETY: `c` holds offsets from `ROW_OFFSETS`; a `[Row; 4]` is 128 bytes.
            let r = unsafe { entry::<_, 8>(&DNOISE_ROWS, c[k]) };
            terms(
                _mm256_set1_pd(w[k]),
                [load(&r[0]), load(&r[1]), load(&r[2]), load(&r[3])],
                xs[k & 1],
                ys[(k >> 1) & 1],
                zs[k >> 2],
            )
        };
        let mut sum = corner(DNOISE_ORDER[0]);
        for &k in &DNOISE_ORDER[1..] {
            sum = _mm256_add_pd(sum, corner(k));
        }
        sum
    }
}

const NE: usize = 2048;

/// Gradients and permutation of the Perlin noise (2·NE + 2 entries each).
struct SolidTables {
    g: Vec<[f64; 3]>,
    pm: Vec<usize>,
}

/// The 32-bit LCG shared by POV-Ray's tables: `s ← s·1812433253 + 12345`, output
/// `(s >> 16) & 0x7FFF`.
fn lcg(s: &mut i32) -> i32 {
    *s = s.wrapping_mul(1_812_433_253).wrapping_add(12_345);
    (*s >> 16) & 0x7FFF
}

fn solid_tables() -> &'static SolidTables {
    static TABLES: OnceLock<SolidTables> = OnceLock::new();
    TABLES.get_or_init(|| {
        let mut g = vec![[0.0; 3]; 2 * NE + 2];
        let mut pm = vec![0usize; 2 * NE + 2];
        let mut s: i32 = 1;
        for gi in g.iter_mut().take(NE) {
            loop {
                let mut v = [0.0f64; 3];
                for c in v.iter_mut() {
                    *c = ((lcg(&mut s) % 4096) - 2048) as f64 / 2048.0;
                }
                let len2 = v[0] * v[0] + v[1] * v[1] + v[2] * v[2];
                if (1e-5..=1.0).contains(&len2) {
                    let len = len2.sqrt();
                    *gi = [v[0] / len, v[1] / len, v[2] / len];
                    break;
                }
            }
        }
        for (i, v) in pm.iter_mut().take(NE).enumerate() {
            *v = i;
        }
        let mut i = NE;
        while i >= 2 {
            let k = pm[i];
            let j = (lcg(&mut s) as usize) % NE;
            pm[i] = pm[j];
            pm[j] = k;
            i -= 2;
        }
        for i in 0..NE + 2 {
            pm[NE + i] = pm[i];
            g[NE + i] = g[i];
        }
        SolidTables { g, pm }
    })
}

/// Perlin gradient noise (POV-Ray's `SolidNoise`, noise generator 3), roughly in [−1, 1].
pub fn solid_noise(p: DVec3) -> f64 {
    let t = solid_tables();
    let setup = |c: f64| {
        let v = c + 10000000.023157213;
        let it = v.floor();
        let b0 = (it as i64 & (NE as i64 - 1)) as usize;
        let b1 = (b0 + 1) & (NE - 1);
        let r0 = v - it;
        (b0, b1, r0, r0 - 1.0)
    };
    let (bx0, bx1, rx0, rx1) = setup(p.x);
    let (by0, by1, ry0, ry1) = setup(p.y);
    let (bz0, bz1, rz0, rz1) = setup(p.z);
    let i = t.pm[bx0];
    let j = t.pm[bx1];
    let b00 = t.pm[i + by0];
    let b10 = t.pm[j + by0];
    let b01 = t.pm[i + by1];
    let b11 = t.pm[j + by1];
    let s_curve = |r: f64| r * r * (3.0 - 2.0 * r);
    let (sx, sy, sz) = (s_curve(rx0), s_curve(ry0), s_curve(rz0));
    let at = |k: usize, x: f64, y: f64, z: f64| {
        let q = t.g[k];
        x * q[0] + y * q[1] + z * q[2]
    };
    let lerp = |w: f64, a: f64, b: f64| a + w * (b - a);
    let a = lerp(
        sx,
        at(b00 + bz0, rx0, ry0, rz0),
        at(b10 + bz0, rx1, ry0, rz0),
    );
    let b = lerp(
        sx,
        at(b01 + bz0, rx0, ry1, rz0),
        at(b11 + bz0, rx1, ry1, rz0),
    );
    let c = lerp(sy, a, b);
    let a = lerp(
        sx,
        at(b00 + bz1, rx0, ry0, rz1),
        at(b10 + bz1, rx1, ry0, rz1),
    );
    let b = lerp(
        sx,
        at(b01 + bz1, rx0, ry1, rz1),
        at(b11 + bz1, rx1, ry1, rz1),
    );
    let d = lerp(sy, a, b);
    lerp(sz, c, d)
}

/// Turbulence parameters (`turbulence V octaves N omega W lambda L`; defaults 6, 0.5, 2).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Turbulence {
    /// Displacement scale per axis (`turbulence V`; a float is uniform).
    pub amount: DVec3,
    /// Number of noise octaves summed (default 6).
    pub octaves: u32,
    /// Amplitude factor between octaves (default 0.5).
    pub omega: f64,
    /// Frequency factor between octaves (default 2).
    pub lambda: f64,
}

impl Default for Turbulence {
    fn default() -> Self {
        Turbulence {
            amount: DVec3::ZERO,
            octaves: 6,
            omega: 0.5,
            lambda: 2.0,
        }
    }
}

impl Turbulence {
    /// Vector turbulence `DTurb(T) = DNoise(T) + Σ_{i=2..octaves} ω^{i−1}·DNoise(λ^{i−1}·T)`.
    pub fn dturb(&self, p: DVec3) -> DVec3 {
        #[cfg(all(target_arch = "x86_64", target_feature = "avx2"))]
        {
            // SAFETY: the build enables AVX2 (this branch is compiled only then).
            unsafe { avx2::dturb(self, p) }
        }
        #[cfg(not(all(target_arch = "x86_64", target_feature = "avx2")))]
        {
            self.dturb_portable(p)
        }
    }

    /// [`Turbulence::dturb`] on [`dnoise`]'s vectors.
    #[cfg_attr(all(target_arch = "x86_64", target_feature = "avx2"), allow(dead_code))]
    fn dturb_portable(&self, p: DVec3) -> DVec3 {
        let mut r = dnoise(p);
        let (mut l, mut o) = (self.lambda, self.omega);
        for i in 2..=self.octaves {
            let v = dnoise(p * l);
            r += o * v;
            if i < self.octaves {
                l *= self.lambda;
                o *= self.omega;
            }
        }
        r
    }

    /// The turbulence warp applied to a pattern point: `T + DTurb(T) ⊙ amount`.
    pub fn warp(&self, p: DVec3) -> DVec3 {
        p + self.dturb(p) * self.amount
    }

    /// Scalar turbulence used by marble and agate: generator 1 sums `ω^{i−1}·Noise`,
    /// generators 2 and 3 sum `ω^{i−1}·(2·Noise − 0.5)` (the first term clamped to [0, 1]).
    pub fn scalar(&self, p: DVec3, generator: NoiseGenerator) -> f64 {
        let one = |q: DVec3| match generator {
            NoiseGenerator::Original => noise(q, generator),
            _ => 2.0 * noise(q, generator) - 0.5,
        };
        let mut v = one(p);
        if generator != NoiseGenerator::Original {
            v = v.clamp(0.0, 1.0);
        }
        let (mut l, mut o) = (self.lambda, self.omega);
        for i in 2..=self.octaves {
            v += o * one(p * l);
            if i < self.octaves {
                l *= self.lambda;
                o *= self.omega;
            }
        }
        v
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const POINTS: [[f64; 3]; 4] = [
        [0.3, 0.7, 0.1],
        [-1.25, 2.5, -0.75],
        [10.1, -3.3, 7.7],
        [0.0, 0.0, 0.0],
    ];

    fn p(i: usize) -> DVec3 {
        DVec3::from_array(POINTS[i])
    }

    #[test]
    fn noise_matches_the_published_vectors() {
        let expected = [
            [0.253942564736, 0.395001395366, 0.507016502894],
            [0.715572671838, 0.621133590017, 0.756253295383],
            [0.455258517170, 0.493617186325, 0.572091862192],
            [0.056580500000, 0.298322439308, 0.511354305373],
        ];
        for (i, e) in expected.iter().enumerate() {
            let got = [
                noise(p(i), NoiseGenerator::Original),
                noise(p(i), NoiseGenerator::RangeCorrected),
                noise(p(i), NoiseGenerator::Perlin),
            ];
            for g in 0..3 {
                assert!(
                    (got[g] - e[g]).abs() < 1e-9,
                    "point {i} generator {}: {} vs {}",
                    g + 1,
                    got[g],
                    e[g]
                );
            }
        }
    }

    #[test]
    fn dnoise_matches_the_published_vectors() {
        let expected = [
            [-0.246057435264, -0.210488883555, -0.167081377581],
            [0.215572671838, 0.041279220081, -0.066357287476],
            [-0.044741482830, -0.008985199692, -0.473926930419],
            [-0.443419500000, 0.361005500000, -0.459716000000],
        ];
        for (i, e) in expected.iter().enumerate() {
            let d = dnoise(p(i));
            assert!(
                (d - DVec3::from_array(*e)).abs().max_element() < 1e-9,
                "point {i}: {d:?}"
            );
        }
    }

    /// Points of every size and sign, from a fixed LCG, with the edge cases: lattice
    /// points, values near cell borders, out of `int` range, infinite and NaN.
    fn many_points() -> Vec<DVec3> {
        let mut next = crate::test_rng::uniform(0x2545_f491_4f6c_dd1d);
        let mut points = Vec::new();
        for scale in [1e-3, 0.5, 3.0, 40.0, 1e4, 1e7, 3e9] {
            for _ in 0..4000 {
                let mut c = || (next() * 2.0 - 1.0) * scale;
                points.push(DVec3::new(c(), c(), c()));
            }
        }
        let specials = [
            0.0,
            -0.0,
            1.0,
            -1.0,
            -1e-11,
            1e-11,
            0.999_999_999_99,
            -0.999_999_999_99,
            4095.0,
            -10000.0,
            2_147_483_647.5,
            -2_147_483_648.5,
            -2_147_483_649.5,
            f64::INFINITY,
            f64::NEG_INFINITY,
            f64::NAN,
        ];
        for &a in &specials {
            for &b in &specials {
                points.push(DVec3::new(a, b, 0.25));
                points.push(DVec3::new(0.75, a, b));
            }
        }
        points
    }

    fn same_bits(a: f64, b: f64) -> bool {
        a.to_bits() == b.to_bits() || (a.is_nan() && b.is_nan())
    }

    #[test]
    fn lattice_sum_is_the_portable_one_bit_for_bit() {
        for p in many_points() {
            let (a, b) = (lattice_sum(p), lattice_sum_portable(p));
            assert!(same_bits(a, b), "{p:?}: {a:e} vs {b:e}");
        }
    }

    #[test]
    fn dnoise_is_the_portable_one_bit_for_bit() {
        for p in many_points() {
            let (a, b) = (dnoise(p), dnoise_portable(p));
            for c in 0..3 {
                assert!(same_bits(a[c], b[c]), "{p:?}: {a:?} vs {b:?}");
            }
        }
    }

    #[test]
    fn dturb_is_the_portable_one_bit_for_bit() {
        let turbs = [
            Turbulence::default(),
            Turbulence {
                amount: DVec3::ONE,
                octaves: 3,
                omega: 0.7,
                lambda: 2.3,
            },
            Turbulence {
                octaves: 1,
                ..Turbulence::default()
            },
        ];
        for t in turbs {
            for p in many_points().into_iter().step_by(7) {
                let (a, b) = (t.dturb(p), t.dturb_portable(p));
                for c in 0..3 {
                    assert!(same_bits(a[c], b[c]), "{p:?}: {a:?} vs {b:?}");
                }
            }
        }
    }

    #[test]
    fn perlin_tables_match_the_published_values() {
        let t = solid_tables();
        assert_eq!(&t.pm[..8], &[0, 1, 386, 3, 649, 1576, 1405, 7]);
        let g = t.g[0];
        let e = [0.60442506942642, 0.70526028954412, 0.37051080880456];
        for c in 0..3 {
            assert!((g[c] - e[c]).abs() < 1e-12);
        }
        assert_eq!(t.pm[NE..NE + 8], t.pm[..8]);
    }
}
