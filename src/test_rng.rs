//! A fixed stream of uniform numbers for tests (a 64-bit linear congruential generator),
//! so that randomised tests see the same cases on every run.

/// Numbers in `[0, 1)` from the generator started at `seed`: each step multiplies and adds
/// (Knuth's MMIX constants) and keeps the top 53 bits.
pub(crate) fn uniform(seed: u64) -> impl FnMut() -> f64 {
    let mut state = seed;
    move || {
        state = state
            .wrapping_mul(6_364_136_223_846_793_005)
            .wrapping_add(1_442_695_040_888_963_407);
        (state >> 11) as f64 / (1u64 << 53) as f64
    }
}
