//! POV-Ray 3.7's polynomial root solver (`polysolv.cpp`), used by the torus, the
//! cubic/quartic/poly surfaces, blobs, lathes, surfaces of revolution and prisms.
//!
//! Everything here follows POV-Ray's control flow and floating-point operation order, so the
//! roots agree with POV-Ray's bit for bit: closed forms for degrees 1–4 (quadratic formula,
//! trigonometric/Cardano cubic, Vieta's quartic via a resolvent cubic) and, for higher
//! degrees or on request, Sturm sequences with bisection and regula falsi.
//!
//! Coefficients are given highest degree first: `c[0]·xⁿ + c[1]·xⁿ⁻¹ + … + c[n]`. Nothing
//! allocates; the Sturm sequence lives in a fixed-size array on the stack.

use super::geometry::MAX_DISTANCE;

/// Highest polynomial degree the solver handles (POV-Ray's `MAX_ORDER`).
pub const MAX_ORDER: usize = 35;

/// A coefficient ratio beyond which a quartic is handed to the Sturm solver instead of the
/// closed form (POV-Ray's `FUDGE_FACTOR1`).
const FUDGE_FACTOR1: f64 = 1.0e12;

/// 2π/3 (POV-Ray's `TWO_M_PI_3`, same literal).
#[allow(clippy::excessive_precision)]
const TWO_M_PI_3: f64 = 2.0943951023931954923084;
/// 4π/3 (POV-Ray's `FOUR_M_PI_3`, same literal).
#[allow(clippy::excessive_precision)]
const FOUR_M_PI_3: f64 = 4.1887902047863909846168;

/// Iteration cap of bisection and regula falsi (POV-Ray's `MAX_ITERATIONS`).
const MAX_ITERATIONS: usize = 50;

/// Magnitudes below this count as zero (POV-Ray's `SMALL_ENOUGH`).
const SMALL_ENOUGH: f64 = 1.0e-10;

/// Relative precision the iterative Sturm root finders stop at (POV-Ray's `RELERROR`).
const RELERROR: f64 = 1.0e-12;

/// Solves `c[0]·xⁿ + … + c[n] = 0` for `n = order`, writing the real roots to `roots` and
/// returning how many were written, as POV-Ray's `Solve_Polynomial`.
///
/// * Leading coefficients with magnitude below 10⁻¹⁰ are dropped first, lowering the degree.
/// * Degree 1 and 2 are solved directly; degree 3 and 4 by closed form unless `sturm` is set
///   (a quartic whose coefficients span more than 12 orders of magnitude, as POV-Ray's
///   `difficult_coeffs` judges it, always takes the Sturm path); degree 5 and up always use
///   Sturm sequences.
/// * With `epsilon > 0`, a cubic or quartic whose constant term over its linear term is
///   smaller than `epsilon` in magnitude is treated as having a root at 0: that root is
///   divided out (the constant term dropped) and the remaining lower-degree polynomial solved.
///   POV-Ray makes the same test for degree 5 and up but then discards its outcome, so there
///   it has no effect (and is not made here).
///
/// The closed forms return every real root they find (in no particular order, possibly
/// repeated, and possibly NaN for degenerate input exactly as POV-Ray's do); the Sturm path
/// returns only the distinct roots in `(0, MAX_DISTANCE]`, in increasing order.
///
/// Panics if `order > MAX_ORDER` or `coeffs` has fewer than `order + 1` entries.
pub fn solve_polynomial(
    order: usize,
    coeffs: &[f64],
    roots: &mut [f64; MAX_ORDER],
    sturm: bool,
    epsilon: f64,
) -> usize {
    assert!(
        order <= MAX_ORDER,
        "polynomial degree {order} above {MAX_ORDER}"
    );
    let coeffs = &coeffs[..=order];

    // The "real" degree: skip negligible leading coefficients.
    let mut i = 0;
    while coeffs[i].abs() < SMALL_ENOUGH && i < order {
        i += 1;
    }
    let n = order - i;
    let c = &coeffs[i..];

    match n {
        0 => 0,
        1 => {
            if c[0] != 0.0 {
                roots[0] = -c[1] / c[0];
                1
            } else {
                0
            }
        }
        2 => solve_quadratic(first3(c), first_mut(roots)),
        3 => {
            if epsilon > 0.0 && c[2] != 0.0 && (c[3] / c[2]).abs() < epsilon {
                return solve_quadratic(first3(c), first_mut(roots));
            }
            if sturm {
                solve_sturm(3, c, roots)
            } else {
                solve_cubic(first4(c), first_mut(roots))
            }
        }
        4 => {
            if epsilon > 0.0 && c[3] != 0.0 && (c[4] / c[3]).abs() < epsilon {
                return if sturm {
                    solve_sturm(3, c, roots)
                } else {
                    solve_cubic(first4(c), first_mut(roots))
                };
            }
            let c5: &[f64; 5] = c[..5].try_into().expect("five coefficients");
            if sturm || difficult_coeffs(c5) {
                solve_sturm(4, c, roots)
            } else {
                solve_quartic(c5, first_mut(roots))
            }
        }
        // POV-Ray also runs the Sturm solver on the deflated polynomial here when the
        // constant term is negligible, but then overwrites that result with the full-degree
        // solve, so only the full-degree solve is done.
        _ => solve_sturm(n, c, roots),
    }
}

/// The first three coefficients as an array.
#[inline]
fn first3(c: &[f64]) -> &[f64; 3] {
    c[..3].try_into().expect("three coefficients")
}

/// The first four coefficients as an array.
#[inline]
fn first4(c: &[f64]) -> &[f64; 4] {
    c[..4].try_into().expect("four coefficients")
}

/// The first `N` root slots as an array.
#[inline]
fn first_mut<const N: usize>(roots: &mut [f64]) -> &mut [f64; N] {
    roots.first_chunk_mut::<N>().expect("room for the roots")
}

/// Solves `x[0]·t² + x[1]·t + x[2] = 0`, as POV-Ray's `solve_quadratic`; returns the number
/// of roots written to `y`.
///
/// With `x[0] = 0` it solves the linear equation (no root if `x[1]` is 0 too). Otherwise the
/// equation is divided through by `x[0]`; a discriminant within ±10⁻¹⁰ of zero gives one
/// (double) root, a negative one none, and a positive one the two roots `(b ± √d)/2` with
/// `b = −x[1]/x[0]`, the `+` root first.
pub fn solve_quadratic(x: &[f64; 3], y: &mut [f64; 2]) -> usize {
    let mut a = x[0];
    let mut b = -x[1];
    let mut c = x[2];

    if a == 0.0 {
        if b == 0.0 {
            return 0;
        }
        y[0] = c / b;
        return 1;
    }

    b /= a;
    c /= a;
    a = 1.0;

    let mut d = b * b - 4.0 * a * c;

    if d > -SMALL_ENOUGH && d < SMALL_ENOUGH {
        y[0] = 0.5 * b / a;
        return 1;
    } else if d < 0.0 {
        return 0;
    }

    d = d.sqrt();
    let t = 2.0 * a;
    y[0] = (b + d) / t;
    y[1] = (b - d) / t;
    2
}

/// Solves `x[0]·t³ + x[1]·t² + x[2]·t + x[3] = 0`, as POV-Ray's `solve_cubic`; returns the
/// number of roots written to `y`.
///
/// A zero leading coefficient falls back to [`solve_quadratic`]. Otherwise, for the monic
/// cubic `t³ + a₁t² + a₂t + a₃` with `Q = (a₁² − 3a₂)/9` and `R = (2a₁³ − 9a₁a₂ + 27a₃)/54`:
/// when `Q³ ≥ R²` all three roots are real and come from the trigonometric form
/// `−2√Q·cos((acos(R/√Q³) + 2πk)/3) − a₁/3`; otherwise the single real root is
/// `∓(S + Q/S) − a₁/3` with `S = ∛(√(R² − Q³) + |R|)`, the sign opposite to `R`'s.
///
/// As in POV-Ray, a triple root (`Q = R = 0`) yields three NaNs.
pub fn solve_cubic(x: &[f64; 4], y: &mut [f64; 3]) -> usize {
    let a0 = x[0];
    if a0 == 0.0 {
        return solve_quadratic(&[x[1], x[2], x[3]], first_mut(y));
    }
    let (a1, a2, a3) = if a0 != 1.0 {
        (x[1] / a0, x[2] / a0, x[3] / a0)
    } else {
        (x[1], x[2], x[3])
    };

    let a1_sq = a1 * a1;
    let q = (a1_sq - 3.0 * a2) / 9.0;
    let r = (a1 * (a1_sq - 4.5 * a2) + 13.5 * a3) / 27.0;
    let q3 = q * q * q;
    let r2 = r * r;
    let d = q3 - r2;
    let an = a1 / 3.0;

    if d >= 0.0 {
        // Three real roots.
        let d = r / q3.sqrt();
        let theta = d.acos() / 3.0;
        let sq = -2.0 * q.sqrt();
        y[0] = sq * theta.cos() - an;
        y[1] = sq * (theta + TWO_M_PI_3).cos() - an;
        y[2] = sq * (theta + FOUR_M_PI_3).cos() - an;
        3
    } else {
        let sq = ((r2 - q3).sqrt() + r.abs()).powf(1.0 / 3.0);
        y[0] = if r < 0.0 {
            (sq + q / sq) - an
        } else {
            -(sq + q / sq) - an
        };
        1
    }
}

/// Whether a quartic's nonzero coefficients span too many orders of magnitude for the closed
/// form, as POV-Ray's `difficult_coeffs` (the variant POV-Ray 3.7 builds).
///
/// POV-Ray keeps the signed value of the coefficient found largest in magnitude as it scans,
/// so a negative one makes every later coefficient (even a zero) "larger"; that quirk is kept,
/// since it decides which solver runs.
fn difficult_coeffs(x: &[f64; 5]) -> bool {
    let mut biggest = 0.0;
    for &v in x {
        if v.abs() > biggest {
            biggest = v;
        }
    }
    if biggest == 0.0 {
        return false;
    }
    x.iter()
        .any(|&v| v != 0.0 && (biggest / v).abs() > FUDGE_FACTOR1)
}

/// Solves `x[0]·t⁴ + x[1]·t³ + x[2]·t² + x[3]·t + x[4] = 0`, as POV-Ray's `solve_quartic`
/// (Vieta's method; `x[0]` must be nonzero); returns the number of roots written to `y`.
///
/// The monic quartic `t⁴ + c₁t³ + c₂t² + c₃t + c₄` is depressed by `t = u − c₁/4` to
/// `u⁴ + pu² + qu + r`; the first root `z` [`solve_cubic`] gives for the resolvent cubic
/// `z³ − (p/2)z² − rz + (rp/2 − q²/8)` (the smallest, when it has three) splits it into the
/// quadratics `u² ± d₁u + (z ∓ d₂)` with `d₁ = √(2z − p)` and `d₂ = q/(2d₁)` (or `d₂ = √(z² − r)` when
/// `2z − p` is within 10⁻¹⁰ of zero), each solved for its real roots.
///
/// A quadratic factor with an exactly zero discriminant contributes one root, computed as
/// POV-Ray does (with the `c₁/4` shift applied with the opposite sign to the other roots').
pub fn solve_quartic(x: &[f64; 5], y: &mut [f64; 4]) -> usize {
    let c0 = x[0];
    let (c1, c2, c3, c4) = if c0 != 1.0 {
        (x[1] / c0, x[2] / c0, x[3] / c0, x[4] / c0)
    } else {
        (x[1], x[2], x[3], x[4])
    };

    // The resolvent cubic.
    let c12 = c1 * c1;
    let mut p = -0.375 * c12 + c2;
    let q = 0.125 * c12 * c1 - 0.5 * c1 * c2 + c3;
    let r = -0.01171875 * c12 * c12 + 0.0625 * c12 * c2 - 0.25 * c1 * c3 + c4;

    let cubic = [1.0, -0.5 * p, -r, 0.5 * r * p - 0.125 * q * q];
    let mut cubic_roots = [0.0; 3];
    if solve_cubic(&cubic, &mut cubic_roots) == 0 {
        return 0;
    }
    let z = cubic_roots[0];

    let mut d1 = 2.0 * z - p;
    if d1 < 0.0 {
        if d1 > -SMALL_ENOUGH {
            d1 = 0.0;
        } else {
            return 0;
        }
    }

    let d2;
    if d1 < SMALL_ENOUGH {
        let t = z * z - r;
        if t < 0.0 {
            return 0;
        }
        d2 = t.sqrt();
    } else {
        d1 = d1.sqrt();
        d2 = 0.5 * q / d1;
    }

    // The two quadratic factors.
    let q1 = d1 * d1;
    let q2 = -0.25 * c1;
    let mut i = 0;

    p = q1 - 4.0 * (z - d2);
    if p == 0.0 {
        y[i] = -0.5 * d1 - q2;
        i += 1;
    } else if p > 0.0 {
        p = p.sqrt();
        y[i] = -0.5 * (d1 + p) + q2;
        y[i + 1] = -0.5 * (d1 - p) + q2;
        i += 2;
    }

    p = q1 - 4.0 * (z + d2);
    if p == 0.0 {
        y[i] = 0.5 * d1 - q2;
        i += 1;
    } else if p > 0.0 {
        p = p.sqrt();
        y[i] = 0.5 * (d1 + p) + q2;
        y[i + 1] = 0.5 * (d1 - p) + q2;
        i += 2;
    }

    i
}

/// A polynomial in a Sturm sequence, lowest degree first (POV-Ray's `polynomial`), with room
/// for degree `N − 1`.
#[derive(Clone, Copy)]
struct Poly<const N: usize> {
    /// Degree.
    ord: usize,
    /// Coefficients, `coef[k]` multiplying `xᵏ`; entries above `ord` are meaningless.
    coef: [f64; N],
}

/// Finds the distinct real roots in `(0, MAX_DISTANCE]` of `coeffs[0]·xⁿ + … + coeffs[n]`
/// (`n = order`, `coeffs[0]` nonzero) with a Sturm sequence, as POV-Ray's `polysolve`;
/// writes them to `roots` in increasing order and returns how many.
///
/// The Sturm sequence counts the roots between 0 and `MAX_DISTANCE`; intervals holding more
/// than one are bisected until each holds exactly one, which is then found by regula falsi
/// (falling back on bisection). POV-Ray uses this for degree ≥ 3 only.
///
/// Panics if `order` is 0 or above [`MAX_ORDER`], `coeffs` has fewer than `order + 1`
/// entries, or `roots` fewer than `order`.
pub fn solve_sturm(order: usize, coeffs: &[f64], roots: &mut [f64]) -> usize {
    assert!(
        (1..=MAX_ORDER).contains(&order),
        "Sturm solver degree {order}"
    );
    assert!(roots.len() >= order, "room for {order} roots");
    // The common cases (torus, quartic) keep the stack frame small.
    if order <= 4 {
        polysolve::<5>(order, coeffs, roots)
    } else {
        polysolve::<{ MAX_ORDER + 1 }>(order, coeffs, roots)
    }
}

/// [`solve_sturm`] with room for degree `N − 1` (POV-Ray's `polysolve`).
fn polysolve<const N: usize>(order: usize, coeffs: &[f64], roots: &mut [f64]) -> usize {
    let mut sseq = [Poly {
        ord: 0,
        coef: [0.0; N],
    }; N];

    // The normalised polynomial heads the sequence, reversed to lowest degree first.
    for i in 0..=order {
        sseq[0].coef[order - i] = coeffs[i] / coeffs[0];
    }

    let np = build_sturm(order, &mut sseq);

    if visible_roots(&sseq[..=np]) == 0 {
        return 0;
    }

    let min_value = 0.0;
    let max_value = MAX_DISTANCE;
    let atmin = num_changes(&sseq[..=np], min_value);
    let atmax = num_changes(&sseq[..=np], max_value);
    if atmin == atmax {
        return 0;
    }

    sbisect(&sseq[..=np], min_value, max_value, atmin, atmax, roots)
}

/// The remainder of `u` divided by `v` (whose leading coefficient must be ±1) into `r`,
/// returning its degree, as POV-Ray's `modp`. Trailing top coefficients below 10⁻¹⁰ in
/// magnitude are zeroed and drop out of the degree.
fn modp<const N: usize>(u: &Poly<N>, v: &Poly<N>, r: &mut Poly<N>) -> usize {
    *r = *u;
    let uo = u.ord as isize;
    let vo = v.ord as isize;

    if v.coef[v.ord] < 0.0 {
        // Dividing by −1·xᵐ + …: negate alternate coefficients first, then fold the sign
        // into each elimination step.
        let mut k = uo - vo - 1;
        while k >= 0 {
            r.coef[k as usize] = -r.coef[k as usize];
            k -= 2;
        }
        let mut k = uo - vo;
        while k >= 0 {
            let lead = (vo + k) as usize;
            let mut j = vo + k - 1;
            while j >= k {
                let ju = j as usize;
                r.coef[ju] = -r.coef[ju] - r.coef[lead] * v.coef[(j - k) as usize];
                j -= 1;
            }
            k -= 1;
        }
    } else {
        let mut k = uo - vo;
        while k >= 0 {
            let lead = (vo + k) as usize;
            let mut j = vo + k - 1;
            while j >= k {
                let ju = j as usize;
                r.coef[ju] -= r.coef[lead] * v.coef[(j - k) as usize];
                j -= 1;
            }
            k -= 1;
        }
    }

    let mut k = vo - 1;
    while k >= 0 && r.coef[k as usize].abs() < SMALL_ENOUGH {
        r.coef[k as usize] = 0.0;
        k -= 1;
    }
    r.ord = if k < 0 { 0 } else { k as usize };
    r.ord
}

/// Fills in the Sturm sequence headed by `sseq[0]` (degree `ord`, leading coefficient 1),
/// returning the index of its last (constant) member, as POV-Ray's `buildsturm`.
///
/// The second member is the derivative scaled to a leading coefficient of 1; each further
/// member is the remainder of the two before it, scaled so its leading coefficient is ∓1
/// (the negated remainder, normalised); the final constant is negated.
fn build_sturm<const N: usize>(ord: usize, sseq: &mut [Poly<N>; N]) -> usize {
    sseq[0].ord = ord;
    sseq[1].ord = ord - 1;

    let f = (sseq[0].coef[ord] * ord as f64).abs();
    for i in 1..=ord {
        sseq[1].coef[i - 1] = sseq[0].coef[i] * i as f64 / f;
    }

    let mut sp = 2;
    loop {
        let (done, rest) = sseq.split_at_mut(sp);
        let r = &mut rest[0];
        if modp(&done[sp - 2], &done[sp - 1], r) == 0 {
            break;
        }
        let f = -r.coef[r.ord].abs();
        for k in (0..=r.ord).rev() {
            r.coef[k] /= f;
        }
        sp += 1;
    }

    sseq[sp].coef[0] = -sseq[sp].coef[0];
    sp
}

/// The number of sign changes of the sequence's values at 0 minus those at +∞ (from the
/// constant and leading coefficients), as POV-Ray's `visible_roots`: the count of roots
/// above 0.
fn visible_roots<const N: usize>(sseq: &[Poly<N>]) -> isize {
    let changes = |pick: &dyn Fn(&Poly<N>) -> f64| {
        let mut n = 0isize;
        let mut lf = pick(&sseq[0]);
        for s in &sseq[1..] {
            let f = pick(s);
            if lf == 0.0 || lf * f < 0.0 {
                n += 1;
            }
            lf = f;
        }
        n
    };
    let at_pos_inf = changes(&|s| s.coef[s.ord]);
    let at_zero = changes(&|s| s.coef[0]);
    at_zero - at_pos_inf
}

/// The number of sign changes of the Sturm sequence evaluated at `a`, as POV-Ray's
/// `numchanges` (a zero value counts as a change, as there).
fn num_changes<const N: usize>(sseq: &[Poly<N>], a: f64) -> isize {
    let mut changes = 0;
    let mut lf = polyeval(a, sseq[0].ord, &sseq[0].coef);
    for s in &sseq[1..] {
        let f = polyeval(a, s.ord, &s.coef);
        if lf == 0.0 || lf * f < 0.0 {
            changes += 1;
        }
        lf = f;
    }
    changes
}

/// Whether a bisection interval `[min, max]` around `mid` is narrow enough, relative to
/// `mid` (absolutely near zero), as POV-Ray's bisection tests.
#[inline]
fn narrow(min_value: f64, max_value: f64, mid: f64) -> bool {
    if mid.abs() > RELERROR {
        ((max_value - min_value) / mid).abs() < RELERROR
    } else {
        (max_value - min_value).abs() < RELERROR
    }
}

/// Isolates and finds the roots in `[min_value, max_value]`, where the sequence has
/// `atmin` and `atmax` sign changes, writing them to `roots` in increasing order, as
/// POV-Ray's `sbisect`.
///
/// A single root is found by regula falsi, or by bisection if that fails; several are split
/// by bisection into sub-intervals solved recursively. An inconsistent change count (a
/// numerical failure of the sequence) abandons the interval, and running out of iterations
/// returns the last midpoint, both as in POV-Ray.
fn sbisect<const N: usize>(
    sseq: &[Poly<N>],
    mut min_value: f64,
    mut max_value: f64,
    atmin: isize,
    atmax: isize,
    roots: &mut [f64],
) -> usize {
    let mut mid = 0.0;

    if atmin - atmax == 1 {
        if let Some(root) = regula_falsi(sseq[0].ord, &sseq[0].coef, min_value, max_value) {
            roots[0] = root;
            return 1;
        }
        for _ in 0..MAX_ITERATIONS {
            mid = (min_value + max_value) / 2.0;
            let atmid = num_changes(sseq, mid);
            if atmid < atmax || atmid > atmin {
                return 0;
            }
            if narrow(min_value, max_value, mid) {
                roots[0] = mid;
                return 1;
            }
            if atmin - atmid == 0 {
                min_value = mid;
            } else {
                max_value = mid;
            }
        }
        roots[0] = mid;
        return 1;
    }

    for _ in 0..MAX_ITERATIONS {
        mid = (min_value + max_value) / 2.0;
        let atmid = num_changes(sseq, mid);
        if atmid < atmax || atmid > atmin {
            return 0;
        }
        if narrow(min_value, max_value, mid) {
            roots[0] = mid;
            return 1;
        }
        let n1 = atmin - atmid;
        let n2 = atmid - atmax;
        if n1 != 0 && n2 != 0 {
            let n1 = sbisect(sseq, min_value, mid, atmin, atmid, roots);
            let n2 = sbisect(sseq, mid, max_value, atmid, atmax, &mut roots[n1..]);
            return n1 + n2;
        }
        if n1 == 0 {
            min_value = mid;
        } else {
            max_value = mid;
        }
    }
    roots[0] = mid;
    1
}

/// `coef[0] + coef[1]·x + … + coef[n]·xⁿ` by Horner's rule, as POV-Ray's `polyeval`.
#[inline]
fn polyeval(x: f64, n: usize, coef: &[f64]) -> f64 {
    let mut val = coef[n];
    for i in (0..n).rev() {
        val = val * x + coef[i];
    }
    val
}

/// Refines the root of `coef` (lowest degree first, degree `order`) in `[a, b]` by regula
/// falsi (with the Illinois-style halving of the stale end's value), as POV-Ray's
/// `regula_falsa`. `None` when the ends do not bracket a sign change or the iterations run
/// out.
fn regula_falsi(order: usize, coef: &[f64], mut a: f64, mut b: f64) -> Option<f64> {
    let mut fa = polyeval(a, order, coef);
    let mut fb = polyeval(b, order, coef);

    if fa * fb > 0.0 {
        return None;
    }
    if fa.abs() < SMALL_ENOUGH {
        return Some(a);
    }
    if fb.abs() < SMALL_ENOUGH {
        return Some(b);
    }

    let mut lfx = fa;
    for _ in 0..MAX_ITERATIONS {
        let x = (fb * a - fa * b) / (fb - fa);
        let fx = polyeval(x, order, coef);

        if x.abs() > RELERROR {
            if (fx / x).abs() < RELERROR {
                return Some(x);
            }
        } else if fx.abs() < RELERROR {
            return Some(x);
        }

        // Replace the end whose value has fx's sign; if fx kept the sign of the previous
        // estimate, halve the other end's value.
        if (fa < 0.0) == (fx < 0.0) {
            a = x;
            fa = fx;
            if lfx * fx > 0.0 {
                fb /= 2.0;
            }
        } else {
            b = x;
            fb = fx;
            if lfx * fx > 0.0 {
                fa /= 2.0;
            }
        }

        if (b - a).abs() < RELERROR {
            return Some(x);
        }
        lfx = fx;
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;

    /// How close the Sturm path gets: regula falsi often runs out of iterations on the
    /// initial `[0, MAX_DISTANCE]` bracket, and 50 bisections of it leave `1e7 / 2⁵⁰ ≈ 9e-9`.
    const STURM_TOL: f64 = 1e-8;
    /// A double root has no sign change, so only bisection on the change counts finds it.
    const DOUBLE_ROOT_TOL: f64 = 1e-7;

    /// Solves and returns the roots sorted.
    fn solve(c: &[f64], sturm: bool, epsilon: f64) -> Vec<f64> {
        let mut r = [0.0; MAX_ORDER];
        let n = solve_polynomial(c.len() - 1, c, &mut r, sturm, epsilon);
        let mut v = r[..n].to_vec();
        v.sort_by(f64::total_cmp);
        v
    }

    /// Asserts the roots match `want` within `tol`.
    fn assert_roots(got: &[f64], want: &[f64], tol: f64) {
        assert_eq!(got.len(), want.len(), "roots {got:?}, want {want:?}");
        for (g, w) in got.iter().zip(want) {
            assert!((g - w).abs() <= tol, "roots {got:?}, want {want:?}");
        }
    }

    /// The coefficients (highest degree first) of the monic polynomial with these roots.
    fn from_roots(roots: &[f64]) -> Vec<f64> {
        let mut c = vec![1.0];
        for &r in roots {
            c.push(0.0);
            for i in (1..c.len()).rev() {
                c[i] -= r * c[i - 1];
            }
        }
        c
    }

    #[test]
    fn quartic_with_four_roots_both_paths() {
        let c = from_roots(&[1.0, 2.0, 3.0, 4.0]);
        assert_eq!(c, [1.0, -10.0, 35.0, -50.0, 24.0]);
        assert_roots(&solve(&c, false, 0.0), &[1.0, 2.0, 3.0, 4.0], 1e-12);
        assert_roots(&solve(&c, true, 0.0), &[1.0, 2.0, 3.0, 4.0], STURM_TOL);
        // A non-monic multiple has the same roots.
        let c3: Vec<f64> = c.iter().map(|v| v * -3.0).collect();
        assert_roots(&solve(&c3, false, 0.0), &[1.0, 2.0, 3.0, 4.0], 1e-12);
        assert_roots(&solve(&c3, true, 0.0), &[1.0, 2.0, 3.0, 4.0], STURM_TOL);
    }

    #[test]
    fn sturm_sees_only_positive_roots() {
        let c = from_roots(&[-2.0, -0.5, 1.5, 6.0]);
        assert_roots(&solve(&c, false, 0.0), &[-2.0, -0.5, 1.5, 6.0], 1e-12);
        assert_roots(&solve(&c, true, 0.0), &[1.5, 6.0], STURM_TOL);
    }

    #[test]
    fn torus_ray_equation() {
        // Torus of major radius R = 2, minor r = 0.5 about the y axis; the ray from
        // (-5, 0, 0) along +x crosses it at x = ±1.5 and ±2.5, i.e. t = 2.5, 3.5, 6.5, 7.5.
        let (big, small) = (2.0f64, 0.5f64);
        let (o, d) = ([-5.0f64, 0.0, 0.0], [1.0f64, 0.0, 0.0]);
        let dot = |a: [f64; 3], b: [f64; 3]| a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
        // (|P|² + R² − r²)² = 4R²(x² + z²) with P = o + t·d.
        let k = dot(o, o) + big * big - small * small;
        let od = dot(o, d);
        let (oxz, dxz, odxz) = (
            o[0] * o[0] + o[2] * o[2],
            d[0] * d[0] + d[2] * d[2],
            o[0] * d[0] + o[2] * d[2],
        );
        let c = [
            1.0,
            4.0 * od,
            2.0 * k + 4.0 * od * od - 4.0 * big * big * dxz,
            4.0 * k * od - 8.0 * big * big * odxz,
            k * k - 4.0 * big * big * oxz,
        ];
        let want = [2.5, 3.5, 6.5, 7.5];
        assert_roots(&solve(&c, false, 0.0), &want, 1e-9);
        assert_roots(&solve(&c, true, 0.0), &want, STURM_TOL);
    }

    #[test]
    fn double_roots() {
        // (x − 1)²(x − 3)²: the closed form reports each double root twice, Sturm once.
        let c = from_roots(&[1.0, 1.0, 3.0, 3.0]);
        assert_roots(&solve(&c, false, 0.0), &[1.0, 1.0, 3.0, 3.0], 1e-7);
        assert_roots(&solve(&c, true, 0.0), &[1.0, 3.0], DOUBLE_ROOT_TOL);
        // Quadratic (x − 2)²: one root.
        assert_roots(&solve(&[1.0, -4.0, 4.0], false, 0.0), &[2.0], 0.0);
        // Cubic (x − 1)²(x − 4).
        let c = from_roots(&[1.0, 1.0, 4.0]);
        assert_roots(&solve(&c, false, 0.0), &[1.0, 1.0, 4.0], 1e-7);
        assert_roots(&solve(&c, true, 0.0), &[1.0, 4.0], DOUBLE_ROOT_TOL);
    }

    #[test]
    fn triple_root_gives_nan_like_pov_ray() {
        let mut y = [0.0; 3];
        assert_eq!(solve_cubic(&[1.0, -3.0, 3.0, -1.0], &mut y), 3);
        assert!(y.iter().all(|v| v.is_nan()));
    }

    #[test]
    fn leading_zero_coefficients_lower_the_degree() {
        // 0·x⁴ + 1e-12·x³ + (x − 2)(x − 5): a quadratic.
        let c = [0.0, 1e-12, 1.0, -7.0, 10.0];
        assert_roots(&solve(&c, false, 0.0), &[2.0, 5.0], 1e-12);
        assert_roots(&solve(&c, true, 0.0), &[2.0, 5.0], 1e-12);
        // Down to linear, and to nothing.
        assert_roots(&solve(&[0.0, 0.0, 2.0, -3.0], false, 0.0), &[1.5], 0.0);
        assert_roots(&solve(&[0.0, 0.0, 0.0, 7.0], false, 0.0), &[], 0.0);
        assert_roots(&solve(&[0.0, 0.0, 0.0, 0.0], true, 0.0), &[], 0.0);
    }

    #[test]
    fn no_real_roots() {
        // (x² + 1)(x² + 4) and x² + 1.
        let c = [1.0, 0.0, 5.0, 0.0, 4.0];
        assert!(solve(&c, false, 0.0).is_empty());
        assert!(solve(&c, true, 0.0).is_empty());
        assert!(solve(&[1.0, 0.0, 1.0], false, 0.0).is_empty());
        // A sixth-degree polynomial with no real root: (x² + 1)³.
        assert!(solve(&[1.0, 0.0, 3.0, 0.0, 3.0, 0.0, 1.0], false, 0.0).is_empty());
    }

    #[test]
    fn cubic_one_and_three_real_roots() {
        let c = from_roots(&[0.5, 2.0, 7.0]);
        assert_roots(&solve(&c, false, 0.0), &[0.5, 2.0, 7.0], 1e-12);
        assert_roots(&solve(&c, true, 0.0), &[0.5, 2.0, 7.0], STURM_TOL);
        // (x − 3)(x² + 1).
        let c = [1.0, -3.0, 1.0, -3.0];
        assert_roots(&solve(&c, false, 0.0), &[3.0], 1e-12);
        assert_roots(&solve(&c, true, 0.0), &[3.0], STURM_TOL);
    }

    #[test]
    fn root_at_zero_is_eliminated_with_epsilon() {
        // x(x − 1)(x − 2)(x − 3) with a tiny constant term.
        let mut c = from_roots(&[0.0, 1.0, 2.0, 3.0]);
        c[4] = 1e-9;
        let got = solve(&c, false, 1e-6);
        assert_roots(&got, &[1.0, 2.0, 3.0], 1e-12);
        assert_roots(&solve(&c, true, 1e-6), &[1.0, 2.0, 3.0], STURM_TOL);
        // Without epsilon the tiny root stays (the closed form sees it).
        assert_eq!(solve(&c, false, 0.0).len(), 4);
        // Cubic x(x − 4)(x − 5) → quadratic.
        let mut c = from_roots(&[0.0, 4.0, 5.0]);
        c[3] = 1e-9;
        assert_roots(&solve(&c, false, 1e-6), &[4.0, 5.0], 1e-12);
    }

    #[test]
    fn high_degree_uses_sturm() {
        let want = [0.25, 1.0, 2.0, 3.5, 5.0, 8.0];
        let c = from_roots(&[-1.0, 0.25, 1.0, 2.0, 3.5, 5.0, 8.0]);
        assert_roots(&solve(&c, false, 0.0), &want, STURM_TOL);
        assert_roots(&solve(&c, true, 0.0), &want, STURM_TOL);
        // Leading zeros ahead of a quintic.
        let mut c = vec![0.0, 0.0];
        c.extend(from_roots(&[1.0, 2.0, 3.0, 4.0, 5.0]));
        assert_roots(
            &solve(&c, false, 0.0),
            &[1.0, 2.0, 3.0, 4.0, 5.0],
            STURM_TOL,
        );
    }

    #[test]
    fn difficult_quartic_goes_to_sturm() {
        let c = from_roots(&[1.0, 3.0, 1e4, 2e4]);
        assert!(!difficult_coeffs(c[..].try_into().unwrap()));
        assert!(difficult_coeffs(&[1e13, -1.0, 0.0, 0.0, 0.0]));
        // The signed-largest quirk: a negative largest coefficient makes later ones "larger".
        assert!(!difficult_coeffs(&[-1.0, 1e-13, 0.0, 0.0, 0.0]));
        // Roots 100, 1e3, 1e4, 2e4: coefficients from 1 to 2e13, so the closed form is
        // skipped even without `sturm`.
        let c = from_roots(&[100.0, 1e3, 1e4, 2e4]);
        let c: [f64; 5] = c[..].try_into().unwrap();
        assert!(difficult_coeffs(&c));
        let mut r = [0.0; MAX_ORDER];
        let n = solve_polynomial(4, &c, &mut r, false, 0.0);
        let mut s = [0.0; MAX_ORDER];
        let m = solve_sturm(4, &c, &mut s);
        assert_eq!(r[..n], s[..m]);
        assert_roots(&r[..n], &[100.0, 1e3, 1e4, 2e4], STURM_TOL);
        // Sturm's sequence degenerates when the normalised coefficients fall below 1e-10:
        // 1e13·x⁴ − x³ − x² − x − 1 has a root near 5.6e-4 that neither path reports.
        let c = [1e13, -1.0, -1.0, -1.0, -1.0];
        assert!(difficult_coeffs(&c));
        assert_eq!(solve_polynomial(4, &c, &mut r, false, 0.0), 0);
    }

    #[test]
    fn quadratic_and_linear_details() {
        let mut y = [0.0; 2];
        // The + root comes first.
        assert_eq!(solve_quadratic(&[2.0, -6.0, 4.0], &mut y), 2);
        assert_eq!(y, [2.0, 1.0]);
        // Linear fallback.
        assert_eq!(solve_quadratic(&[0.0, 4.0, -2.0], &mut y), 1);
        assert_eq!(y[0], 0.5);
        assert_eq!(solve_quadratic(&[0.0, 0.0, 1.0], &mut y), 0);
        // A discriminant within 1e-10 of zero counts as a double root.
        assert_eq!(solve_quadratic(&[1.0, -2.0, 1.0 - 1e-12], &mut y), 1);
        assert_eq!(y[0], 1.0);
    }

    #[test]
    fn sturm_roots_are_increasing() {
        let c = from_roots(&[9.0, 0.1, 4.0, 2.5, 7.0]);
        let mut r = [0.0; MAX_ORDER];
        let n = solve_sturm(5, &c, &mut r);
        assert_roots(&r[..n], &[0.1, 2.5, 4.0, 7.0, 9.0], STURM_TOL);
    }

    /// Bit patterns of POV-Ray 3.7's own `Solve_Polynomial` results (its `polysolv.cpp`
    /// built with `g++ -O3` on x86-64): coefficients, `sturm`, `epsilon`, roots in the
    /// order returned. Covers a torus ray both ways, cubics both ways, a one-root cubic, a
    /// quadratic, a difficult quartic, a sextic, root elimination both ways and a quintic.
    #[test]
    fn bit_identical_to_pov_ray() {
        #[allow(clippy::type_complexity)]
        let cases: &[(&[u64], bool, f64, &[u64])] = &[
            (
                &[
                    0x3ff0000000000000,
                    0xc031f2eea9103912,
                    0x405c3f35032bf351,
                    0xc0722521d4206d24,
                    0x40701ec710cb295d,
                ],
                false,
                0.0,
                &[0x4000adba25a7bb64, 0x4007d50468dc2c4d],
            ),
            (
                &[
                    0x3ff0000000000000,
                    0xc031f2eea9103912,
                    0x405c3f35032bf351,
                    0xc0722521d4206d24,
                    0x40701ec710cb295d,
                ],
                true,
                0.0,
                &[0x4000adba25a7bb2b, 0x4007d50468dc2c99],
            ),
            (
                &[
                    0x4008000000000000,
                    0xbffb333333333333,
                    0xc020666666666666,
                    0x4007333333333333,
                ],
                false,
                0.0,
                &[0xbff919334c58c8be, 0x3ffca92b15cc4154, 0x3fd604651e7661e0],
            ),
            (
                &[
                    0x4008000000000000,
                    0xbffb333333333333,
                    0xc020666666666666,
                    0x4007333333333333,
                ],
                true,
                0.0,
                &[0x3fd604651e7661ed, 0x3ffca92b15cc3e7a],
            ),
            (
                &[
                    0x3ff0000000000000,
                    0xc008000000000000,
                    0x3ff0000000000000,
                    0xc008000000000000,
                ],
                false,
                0.0,
                &[0x4008000000000000],
            ),
            (
                &[0x3fe0000000000000, 0x3fd3333333333333, 0xc000cccccccccccd],
                false,
                0.0,
                &[0x3ffc56f6dc241597, 0xc002f8483aded798],
            ),
            (
                &[
                    0x3ff0000000000000,
                    0xc0de5f0000000000,
                    0x41abc9a5c0000000,
                    0xc249f5eafb000000,
                    0x42b2309ce5400000,
                ],
                false,
                0.0,
                &[
                    0x4058fffffffffffe,
                    0x408f400000000000,
                    0x40c3880000000000,
                    0x40d3880000000000,
                ],
            ),
            (
                &[
                    0x3ff0000000000000,
                    0xc018cccccccccccd,
                    0x401d333333333333,
                    0x3ffe666666666666,
                    0xc01199999999999a,
                    0x3fd3333333333333,
                    0x3fe999999999999a,
                ],
                false,
                0.0,
                &[0x3ff67a94937c97b2, 0x40123248035b28d8],
            ),
            (
                &[
                    0x4000000000000000,
                    0xc01c000000000000,
                    0x4008000000000000,
                    0x4014000000000000,
                    0x3e112e0be826d695,
                ],
                false,
                1e-6,
                &[0xbfe3c6ef372fe950, 0x4004000000000001, 0x3ff9e3779b97f4a4],
            ),
            (
                &[
                    0x4000000000000000,
                    0xc01c000000000000,
                    0x4008000000000000,
                    0x4014000000000000,
                    0x3e112e0be826d695,
                ],
                true,
                1e-6,
                &[0x3ff9e3779b97f4a8, 0x4004000000000000],
            ),
            (
                &[
                    0x3ff0000000000000,
                    0xbfd3333333333333,
                    0xc004cccccccccccd,
                    0x3feccccccccccccd,
                    0x3fd999999999999a,
                    0xbfb999999999999a,
                ],
                true,
                0.0,
                &[0x3fcb0c10729a4b11, 0x3fe0be0606962dee, 0x3ff8627ea6b708b0],
            ),
        ];
        for (i, &(c, sturm, epsilon, want)) in cases.iter().enumerate() {
            let c: Vec<f64> = c.iter().map(|&b| f64::from_bits(b)).collect();
            let mut r = [0.0; MAX_ORDER];
            let n = solve_polynomial(c.len() - 1, &c, &mut r, sturm, epsilon);
            let got: Vec<u64> = r[..n].iter().map(|v| v.to_bits()).collect();
            assert_eq!(got, want, "case {i}: {:?}", &r[..n]);
        }
    }
}
