//! The fractal patterns: `mandel`, `julia` (exponents 2 to 33) and `magnet 1|2 mandel|julia`,
//! with their `interior` and `exterior` colourings (pattern.cpp's `mandel_pattern`,
//! `julia_pattern`, `magnet1m_pattern`, …).

use std::sync::OnceLock;

/// Which fractal.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum FractalKind {
    /// `mandel`: z ← z^e + c with c the point.
    Mandel,
    /// `julia <c>`: z ← z^e + c with z starting at the point.
    Julia([f64; 2]),
    /// `magnet 1 mandel`.
    Magnet1Mandel,
    /// `magnet 1 julia <c>`.
    Magnet1Julia([f64; 2]),
    /// `magnet 2 mandel`.
    Magnet2Mandel,
    /// `magnet 2 julia <c>`.
    Magnet2Julia([f64; 2]),
}

/// A fractal pattern and its colouring.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Fractal {
    /// The fractal.
    pub kind: FractalKind,
    /// The iteration limit.
    pub iterations: u32,
    /// `exponent` (mandel and julia; 2 to 33, default 2).
    pub exponent: i32,
    /// `exterior TYPE, FACTOR` (default 1, 1).
    pub exterior: (u8, f64),
    /// `interior TYPE, FACTOR` (default 0, 1).
    pub interior: (u8, f64),
}

impl Fractal {
    /// A fractal with POV-Ray's default colouring and exponent.
    pub fn new(kind: FractalKind, iterations: u32) -> Self {
        Fractal {
            kind,
            iterations,
            exponent: 2,
            exterior: (1, 1.0),
            interior: (0, 1.0),
        }
    }

    /// `fractal_exterior_color`: the value of a point that escaped after `iters` steps at
    /// `(a, b)`.
    fn exterior(&self, iters: u32, a: f64, b: f64) -> f64 {
        let f = self.exterior.1;
        match self.exterior.0 {
            0 => f,
            1 => iters as f64 / self.iterations as f64,
            2 => a * f,
            3 => b * f,
            4 => a * a * f,
            5 => b * b * f,
            6 => (a * a + b * b).sqrt() * f,
            7 => match f as u32 {
                0 => 0.0,
                n => (iters % n) as f64 / f,
            },
            8 => match (1.0 + f) as u32 {
                0 => 0.0,
                n => (iters % n) as f64 / f,
            },
            _ => 0.0,
        }
    }

    /// `fractal_interior_color`: the value of a point that did not escape.
    fn interior(&self, a: f64, b: f64, mindist2: f64) -> f64 {
        let f = self.interior.1;
        match self.interior.0 {
            0 => f,
            1 => mindist2.sqrt() * f,
            2 => a * f,
            3 => b * f,
            4 => a * a * f,
            5 => b * b * f,
            // As POV-Ray writes it: only b² is scaled.
            6 => a * a + b * b * f,
            _ => 0.0,
        }
    }

    /// The pattern value at `(x, y)`.
    pub fn value(&self, x: f64, y: f64) -> f64 {
        match self.kind {
            FractalKind::Mandel => self.power(x, y, x, y),
            FractalKind::Julia(c) => self.power(x, y, c[0], c[1]),
            FractalKind::Magnet1Mandel => self.magnet1(0.0, 0.0, x, y, 10000.0),
            FractalKind::Magnet1Julia(c) => self.magnet1(x, y, c[0], c[1], x * x + y * y),
            FractalKind::Magnet2Mandel => self.magnet2(0.0, 0.0, x, y, 10000.0),
            FractalKind::Magnet2Julia(c) => self.magnet2(x, y, c[0], c[1], x * x + y * y),
        }
    }

    /// z ← z^e + c from z = (a, b), for exponents 2, 3, 4 (expanded as POV-Ray writes
    /// them) and 5 to 33 (binomial expansion).
    fn power(&self, a0: f64, b0: f64, cr: f64, ci: f64) -> f64 {
        let (mut a, mut b) = (a0, b0);
        let (mut a2, mut b2) = (a * a, b * b);
        let mut mindist2 = a2 + b2;
        let e = self.exponent;
        let coeff = if e > 4 { Some(binomial_row(e)) } else { None };
        for col in 0..self.iterations {
            match e {
                3 => {
                    b = 3.0 * a2 * b - b2 * b + ci;
                    a = a2 * a - 3.0 * a * b2 + cr;
                }
                4 => {
                    b = 4.0 * (a2 * a * b - a * b2 * b) + ci;
                    a = a2 * a2 - 6.0 * a2 * b2 + b2 * b2 + cr;
                }
                2 => {
                    b = 2.0 * a * b + ci;
                    a = a2 - b2 + cr;
                }
                _ => {
                    let c = coeff.unwrap_or(&[]);
                    let ef = e as f64;
                    let mut na = a.powf(ef);
                    let mut k = 2;
                    while k <= e {
                        na += c[k as usize] as f64 * a.powf((e - k) as f64) * b.powf(k as f64);
                        k += 2;
                    }
                    let mut nb = 0.0;
                    let mut l = 1;
                    while l <= e {
                        nb += c[l as usize] as f64 * a.powf((e - l) as f64) * b.powf(l as f64);
                        l += 2;
                    }
                    a = na + cr;
                    b = nb + ci;
                }
            }
            let dist2 = if e > 4 {
                a * a + b * b
            } else {
                a2 = a * a;
                b2 = b * b;
                a2 + b2
            };
            if dist2 < mindist2 {
                mindist2 = dist2;
            }
            if dist2 > 4.0 {
                return self.exterior(col, a, b);
            }
        }
        self.interior(a, b, mindist2)
    }

    /// The common tail of a magnet step: `z = (t1/t2)²`, then the escape test.
    fn magnet_step(tmp1r: f64, tmp1i: f64, tmp2r: f64, tmp2i: f64) -> (f64, f64) {
        let tmp = tmp2r * tmp2r + tmp2i * tmp2i;
        let a = (tmp1r * tmp2r + tmp1i * tmp2i) / tmp;
        let b = (tmp1i * tmp2r - tmp1r * tmp2i) / tmp;
        let b2 = b * b;
        let b = 2.0 * a * b;
        let a = a * a - b2;
        (a, b)
    }

    /// Magnet type 1: `z ← ((z² + c − 1)/(2z + c − 2))²`.
    fn magnet1(&self, a0: f64, b0: f64, cr: f64, ci: f64, mindist0: f64) -> f64 {
        self.magnet_orbit(a0, b0, mindist0, |a, b, a2, b2| {
            (
                a2 - b2 + cr - 1.0,
                2.0 * a * b + ci,
                2.0 * a + cr - 2.0,
                2.0 * b + ci,
            )
        })
    }

    /// Magnet type 2: `z ← ((z³ + 3(c−1)z + (c−1)(c−2)) / (3z² + 3(c−2)z + (c−1)(c−2) + 1))²`.
    fn magnet2(&self, a0: f64, b0: f64, cr: f64, ci: f64, mindist0: f64) -> f64 {
        let c1r = cr - 1.0;
        let c2r = cr - 2.0;
        let c1c2r = c1r * c2r - ci * ci;
        let c1c2i = (c1r + c2r) * ci;
        self.magnet_orbit(a0, b0, mindist0, |a, b, a2, b2| {
            (
                a2 * a - 3.0 * a * b2 + 3.0 * (a * c1r - b * ci) + c1c2r,
                3.0 * a2 * b - b2 * b + 3.0 * (a * ci + b * c1r) + c1c2i,
                3.0 * (a2 - b2) + 3.0 * (a * c2r - b * ci) + c1c2r + 1.0,
                6.0 * a * b + 3.0 * (a * ci + b * c2r) + c1c2i,
            )
        })
    }

    /// The orbit of a magnet fractal from `z = a0 + b0 i`: `terms(a, b, a², b²)` gives the
    /// numerator and denominator of the step (real and imaginary parts), [`Self::magnet_step`]
    /// squares their quotient; the orbit escapes far out or near 1.
    #[inline]
    fn magnet_orbit(
        &self,
        a0: f64,
        b0: f64,
        mindist0: f64,
        terms: impl Fn(f64, f64, f64, f64) -> (f64, f64, f64, f64),
    ) -> f64 {
        let (mut a, mut b) = (a0, b0);
        let (mut a2, mut b2) = (a * a, b * b);
        let mut mindist2 = mindist0;
        for col in 0..self.iterations {
            let (tmp1r, tmp1i, tmp2r, tmp2i) = terms(a, b, a2, b2);
            (a, b) = Self::magnet_step(tmp1r, tmp1i, tmp2r, tmp2i);
            a2 = a * a;
            b2 = b * b;
            let dist2 = a2 + b2;
            if dist2 < mindist2 {
                mindist2 = dist2;
            }
            let t = a - 1.0;
            if dist2 > 10000.0 || t * t + b2 < 1.0 / 10000.0 {
                return self.exterior(col, a, b);
            }
        }
        self.interior(a, b, mindist2)
    }
}

/// The binomial coefficients of exponent `n` with POV-Ray's signs
/// (`InitializeBinomialCoefficients`): `C(n, k)`, negated when `k & 2`, so that the real
/// and imaginary parts of `(a + bi)^n` are plain sums.
fn binomial_row(n: i32) -> &'static [i64] {
    static ROWS: OnceLock<Vec<Vec<i64>>> = OnceLock::new();
    let rows = ROWS.get_or_init(|| {
        (0..=33)
            .map(|n: i64| {
                let mut row = vec![1i64; n as usize + 1];
                for k in 1..n as usize {
                    row[k] = row[k - 1] * (n - k as i64 + 1) / k as i64;
                }
                for (k, c) in row.iter_mut().enumerate() {
                    if k & 2 != 0 {
                        *c = -*c;
                    }
                }
                row
            })
            .collect()
    });
    &rows[n.clamp(0, 33) as usize]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn binomial_rows_carry_the_signs_of_i_powers() {
        assert_eq!(binomial_row(5), &[1, 5, -10, -10, 5, 1]);
    }

    #[test]
    fn mandel_inside_and_outside() {
        let m = Fractal::new(FractalKind::Mandel, 50);
        assert_eq!(m.value(0.0, 0.0), 1.0);
        assert!(m.value(2.0, 2.0) < 0.05);
    }
}
