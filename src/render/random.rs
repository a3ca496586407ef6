//! POV-Ray's per-thread random sequence of the tracer (`Trace::randomNumbers` in
//! trace.cpp): 32768 doubles in `[0, 1)` drawn once from a Mersenne twister (MT19937 with
//! its default seed 5489, each word scaled by 2⁻³², as boost's `uniform_real<double>`
//! makes them; `RandomDoubles` in randomsequences.cpp), read in a cycle from a cursor
//! that starts at the beginning of the render and is never reset. Jittered area lights
//! and rainbow jitter draw from it; `crand` draws from the tracer's other stream, POV-Ray's
//! `POV_rand` from 0 (`Trace::crandRandomNumberGenerator`). An image that uses either is
//! rendered on one thread in POV-Ray's block order, which keeps it the same at any
//! thread count.

use std::cell::Cell;
use std::sync::OnceLock;

/// Length of the sequence (`RandomDoubleSequence(0.0, 1.0, 32768)`).
const COUNT: usize = 32768;

/// The sequence, made on first use.
fn sequence() -> &'static [f64] {
    static TABLE: OnceLock<Vec<f64>> = OnceLock::new();
    TABLE.get_or_init(|| {
        let mut mt = Mt19937::new(5489);
        (0..COUNT)
            .map(|_| mt.next() as f64 / 4_294_967_296.0)
            .collect()
    })
}

thread_local! {
    /// Index of the value last read on this thread.
    static CURSOR: Cell<usize> = const { Cell::new(0) };
    /// The state of this thread's `crand` stream.
    static CRAND: Cell<u32> = const { Cell::new(0) };
}

/// Starts both sequences over (POV-Ray makes a fresh tracer, at index 0, per render).
pub fn reset() {
    CURSOR.set(0);
    CRAND.set(0);
}

/// The next number of this thread's `crand` stream (`POV_rand(crandRandomNumberGenerator)`).
pub fn next_crand() -> f64 {
    let mut s = CRAND.get();
    let v = crate::scene::random::pov_rand(&mut s);
    CRAND.set(s);
    v
}

/// The next value of the sequence (`RandomDoubleSequence::Generator::operator()`: the
/// cursor moves on first, so the first value read is the second drawn).
pub fn next() -> f64 {
    let i = (CURSOR.get() + 1) % COUNT;
    CURSOR.set(i);
    sequence()[i]
}

/// A fresh stream of doubles in `[0, 1)` (POV-Ray's `GetRandomDoubleGenerator(0, 1)`:
/// MT19937 from seed 5489, each word scaled by 2⁻³², the first number dropped).
pub struct UniformDoubles(Mt19937);

impl UniformDoubles {
    /// The stream, at its second number.
    pub fn new() -> UniformDoubles {
        let mut mt = Mt19937::new(5489);
        mt.next();
        UniformDoubles(mt)
    }

    /// The next number.
    pub fn next_double(&mut self) -> f64 {
        self.0.next() as f64 / 4_294_967_296.0
    }
}

impl Default for UniformDoubles {
    fn default() -> Self {
        Self::new()
    }
}

/// The 32-bit Mersenne twister MT19937.
struct Mt19937 {
    state: [u32; 624],
    index: usize,
}

impl Mt19937 {
    fn new(seed: u32) -> Mt19937 {
        let mut state = [0u32; 624];
        state[0] = seed;
        for i in 1..624 {
            let prev = state[i - 1];
            state[i] = 1_812_433_253u32
                .wrapping_mul(prev ^ (prev >> 30))
                .wrapping_add(i as u32);
        }
        Mt19937 { state, index: 624 }
    }

    fn next(&mut self) -> u32 {
        if self.index >= 624 {
            for i in 0..624 {
                let y = (self.state[i] & 0x8000_0000) | (self.state[(i + 1) % 624] & 0x7fff_ffff);
                let mut v = self.state[(i + 397) % 624] ^ (y >> 1);
                if y & 1 != 0 {
                    v ^= 0x9908_b0df;
                }
                self.state[i] = v;
            }
            self.index = 0;
        }
        let mut y = self.state[self.index];
        self.index += 1;
        y ^= y >> 11;
        y ^= (y << 7) & 0x9d2c_5680;
        y ^= (y << 15) & 0xefc6_0000;
        y ^ (y >> 18)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn mersenne_twister_matches_its_reference_output() {
        // The 10000th output of MT19937 seeded with 5489 is 4123659995 (C++ `std::mt19937`).
        let mut mt = Mt19937::new(5489);
        let mut v = 0;
        for _ in 0..10000 {
            v = mt.next();
        }
        assert_eq!(v, 4_123_659_995);
        assert_eq!(sequence()[0], 3_499_211_612.0 / 4_294_967_296.0);
    }

    #[test]
    fn crand_stream_restarts() {
        reset();
        let (a, b) = (next_crand(), next_crand());
        reset();
        assert_eq!((next_crand(), next_crand()), (a, b));
        assert_ne!(a, b);
    }

    #[test]
    fn sequence_starts_after_its_first_value_and_cycles() {
        reset();
        let s = sequence();
        assert_eq!(next(), s[1]);
        assert_eq!(next(), s[2]);
        CURSOR.set(COUNT - 1);
        assert_eq!(next(), s[0]);
        reset();
    }
}
