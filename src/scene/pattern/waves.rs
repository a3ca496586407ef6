//! The wave sources of `ripples` and `waves` (`global_settings { number_of_waves N }`,
//! default 10) and the two patterns' values.

use std::sync::OnceLock;

use glam::DVec3;

use super::cycloidal;
use crate::scene::noise::dnoise;

/// POV-Ray's default `number_of_waves`.
pub const DEFAULT_WAVES: u32 = 10;

/// Sources kept in a table; more are computed as they are asked for.
const TABLED: usize = 1024;

/// The seed of the frequencies' LCG (`Initialize_Waves` in texture.cpp).
const SEED: i32 = -560_851_967;

/// Source `i`: the centre `normalize(DNoise(<i, 0, 0>))`.
fn centre(i: usize) -> DVec3 {
    dnoise(DVec3::new(i as f64, 0.0, 0.0)).normalize()
}

/// The next frequency of the LCG `s ← s·1812433253 + 12345`: `((s >> 16) & 0x7FFF)·
/// 0.000030518509476 + 0.01`.
fn next_frequency(s: &mut i32) -> f64 {
    *s = s.wrapping_mul(1_812_433_253).wrapping_add(12_345);
    ((*s >> 16) & 0x7FFF) as f64 * 0.000030518509476 + 0.01
}

struct Table {
    sources: Vec<(DVec3, f64)>,
    /// The LCG state after the tabled sources.
    state: i32,
}

fn table() -> &'static Table {
    static TABLE: OnceLock<Table> = OnceLock::new();
    TABLE.get_or_init(|| {
        let mut state = SEED;
        let sources = (0..TABLED)
            .map(|i| (centre(i), next_frequency(&mut state)))
            .collect();
        Table { sources, state }
    })
}

/// The first `count` wave sources: centre and frequency (the frequency is used by
/// `waves` only). Checked against POV-Ray renders.
pub fn wave_sources(count: u32) -> impl Iterator<Item = (DVec3, f64)> {
    let t = table();
    let count = count as usize;
    let mut state = t.state;
    t.sources
        .iter()
        .copied()
        .take(count)
        .chain((TABLED..count.max(TABLED)).map(move |i| (centre(i), next_frequency(&mut state))))
}

/// Ripples (`ripples_pattern`): `0.5·(1 + mean_i sin(2π(|T − c_i|·f + φ)))`.
pub fn ripples(p: DVec3, count: u32, frequency: f64, phase: f64) -> f64 {
    let mut scalar = 0.0;
    for (c, _) in wave_sources(count) {
        let mut len = (p - c).length();
        if len == 0.0 {
            len = 1.0;
        }
        scalar += cycloidal(len * frequency + phase);
    }
    0.5 * (1.0 + scalar / count as f64)
}

/// Waves (`waves_pattern`): `0.2·(2.5 + mean_i sin(2π(|T − c_i|·f·f_i + φ))/f_i)`.
pub fn waves(p: DVec3, count: u32, frequency: f64, phase: f64) -> f64 {
    let mut scalar = 0.0;
    for (c, f) in wave_sources(count) {
        let mut len = (p - c).length();
        if len == 0.0 {
            len = 1.0;
        }
        scalar += cycloidal(len * frequency * f + phase) / f;
    }
    0.2 * (2.5 + scalar / count as f64)
}
