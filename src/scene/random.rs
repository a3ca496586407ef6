//! POV-Ray's `POV_rand` (`support/randomsequences.cpp`): the 32-bit linear congruential
//! step behind the scene language's `rand()` and the tracer's `crand` stream.

/// POV-Ray's `POV_rand`: a linear congruential step of a 32-bit stream
/// (`s ← s·1812433253 + 12345`), scaled to [0, 1] by `s / (2³² − 1)`.
pub fn pov_rand(state: &mut u32) -> f64 {
    *state = state.wrapping_mul(1_812_433_253).wrapping_add(12345);
    f64::from(*state) / f64::from(u32::MAX)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rand_follows_povrays_sequence() {
        // state' = state * 1812433253 + 12345 (mod 2^32), value = state' / (2^32 - 1).
        let mut s = 0u32;
        let a = pov_rand(&mut s);
        assert_eq!(s, 12345);
        assert_eq!(a, 12345.0 / 4294967295.0);
        let b = pov_rand(&mut s);
        assert_eq!(s, 12345u32.wrapping_mul(1812433253).wrapping_add(12345));
        assert!((0.0..=1.0).contains(&b));
    }
}
