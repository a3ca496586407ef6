//! Render statistics: rays traced by kind, counted per thread without atomics.
//!
//! The tracer bumps plain thread-local counters ([`count_shadow`], [`count_transmitted`]);
//! each render block reads its thread's counters before and after it runs and keeps the
//! difference, and the blocks' counts are summed at the end. A block runs on one thread
//! from start to finish, so the sums are exact and the same for any number of threads.

use std::cell::Cell;
use std::ops::{Add, AddAssign, Sub};
use std::time::Duration;

/// Rays traced, by kind (POV-Ray's "Ray Statistics").
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct RayCounts {
    /// Camera rays: one per sample, centre samples and anti-aliasing sub-samples alike.
    pub primary: u64,
    /// Shadow tests: one per light tested at a hit point (not shadowless lights).
    pub shadow: u64,
    /// Rays continued through a transparent surface or refracted.
    pub transmitted: u64,
    /// Reflected rays (total internal reflections included).
    pub reflected: u64,
}

impl RayCounts {
    /// All rays together.
    pub fn total(&self) -> u64 {
        self.primary + self.shadow + self.transmitted + self.reflected
    }
}

impl Add for RayCounts {
    type Output = RayCounts;
    fn add(self, o: RayCounts) -> RayCounts {
        RayCounts {
            primary: self.primary + o.primary,
            shadow: self.shadow + o.shadow,
            transmitted: self.transmitted + o.transmitted,
            reflected: self.reflected + o.reflected,
        }
    }
}

impl AddAssign for RayCounts {
    fn add_assign(&mut self, o: RayCounts) {
        *self = *self + o;
    }
}

impl Sub for RayCounts {
    type Output = RayCounts;
    fn sub(self, o: RayCounts) -> RayCounts {
        RayCounts {
            primary: self.primary - o.primary,
            shadow: self.shadow - o.shadow,
            transmitted: self.transmitted - o.transmitted,
            reflected: self.reflected - o.reflected,
        }
    }
}

thread_local! {
    static COUNTS: Cell<RayCounts> = const {
        Cell::new(RayCounts {
            primary: 0,
            shadow: 0,
            transmitted: 0,
            reflected: 0,
        })
    };
}

fn bump(f: impl FnOnce(&mut RayCounts)) {
    COUNTS.with(|c| {
        let mut v = c.get();
        f(&mut v);
        c.set(v);
    });
}

/// Counts one camera ray on this thread.
pub fn count_primary() {
    bump(|c| c.primary += 1);
}

/// Counts one shadow test on this thread.
pub fn count_shadow() {
    bump(|c| c.shadow += 1);
}

/// Counts one transmitted ray on this thread.
pub fn count_transmitted() {
    bump(|c| c.transmitted += 1);
}

/// Counts one reflected ray on this thread.
pub fn count_reflected() {
    bump(|c| c.reflected += 1);
}

/// This thread's counts so far (they only grow; take differences).
pub fn thread_counts() -> RayCounts {
    COUNTS.with(Cell::get)
}

/// What one render did and how long its stages took.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct RenderStats {
    /// Rays traced, by kind.
    pub rays: RayCounts,
    /// Pixels in the image.
    pub pixels: u64,
    /// Objects in the scene (the BVH's primitives).
    pub primitives: usize,
    /// Time to build the BVH.
    pub bvh_build: Duration,
    /// Time to trace every block.
    pub trace: Duration,
}

impl RenderStats {
    /// Camera rays per pixel: 1 without anti-aliasing, more where it supersampled.
    pub fn samples_per_pixel(&self) -> f64 {
        if self.pixels == 0 {
            0.0
        } else {
            self.rays.primary as f64 / self.pixels as f64
        }
    }

    /// Rays of every kind per second of trace time.
    pub fn rays_per_second(&self) -> f64 {
        let s = self.trace.as_secs_f64();
        if s > 0.0 {
            self.rays.total() as f64 / s
        } else {
            0.0
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn counters_are_per_thread_and_differences_add_up() {
        let before = thread_counts();
        count_primary();
        count_primary();
        count_shadow();
        count_transmitted();
        let d = thread_counts() - before;
        assert_eq!(
            d,
            RayCounts {
                primary: 2,
                shadow: 1,
                transmitted: 1,
                reflected: 0,
            }
        );
        assert_eq!(d.total(), 4);
        let other = std::thread::spawn(thread_counts).join().unwrap();
        assert_eq!(other, RayCounts::default());
    }

    #[test]
    fn derived_figures() {
        let s = RenderStats {
            rays: RayCounts {
                primary: 300,
                shadow: 100,
                transmitted: 0,
                reflected: 0,
            },
            pixels: 100,
            trace: Duration::from_secs(2),
            ..Default::default()
        };
        assert_eq!(s.samples_per_pixel(), 3.0);
        assert_eq!(s.rays_per_second(), 200.0);
    }
}
