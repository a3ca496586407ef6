//! Focal blur's lens, as POV-Ray 3.7 sets it up (`TracePixel::FocalBlurData` in
//! tracepixel.cpp): the sample positions on the aperture (a square or hexagonal standard
//! grid, then Halton points on the disc), the confidence test's thresholds (from the
//! inverse chi-square distribution) and the frame that offsets the eye.

use glam::{DVec2, DVec3};

use super::camera::FocalBlur;
use super::geometry::Ray;

/// The 4-sample square grid used below 7 samples.
const GRID1: [[f64; 2]; 4] = [[-0.25, 0.25], [0.25, 0.25], [-0.25, -0.25], [0.25, -0.25]];

/// The 7-sample hexagonal grid, its jitter and its confidence-test steps.
const HEX_GRID2: [[f64; 2]; 7] = [
    [-0.288675, 0.000000],
    [0.000000, 0.000000],
    [0.288675, 0.000000],
    [-0.144338, 0.250000],
    [-0.144338, -0.250000],
    [0.144338, 0.250000],
    [0.144338, -0.250000],
];
const HEX_JITTER2: f64 = 0.144338;
const HEX_STEPS2: &[u32] = &[7, 0];

/// The 19-sample hexagonal grid.
const HEX_GRID3: [[f64; 2]; 19] = [
    [-0.192450, 0.333333],
    [-0.192450, -0.333333],
    [0.192450, 0.333333],
    [0.192450, -0.333333],
    [0.384900, 0.000000],
    [-0.384900, 0.000000],
    [0.000000, 0.000000],
    [0.000000, 0.333333],
    [0.000000, -0.333333],
    [-0.288675, 0.166667],
    [-0.288675, -0.166667],
    [0.288675, 0.166667],
    [0.288675, -0.166667],
    [-0.096225, 0.166667],
    [-0.096225, -0.166667],
    [0.096225, 0.166667],
    [0.096225, -0.166667],
    [-0.192450, 0.000000],
    [0.192450, 0.000000],
];
const HEX_JITTER3: f64 = 0.096225;
const HEX_STEPS3: &[u32] = &[7, 6, 6, 0];

/// The 37-sample hexagonal grid.
const HEX_GRID4: [[f64; 2]; 37] = [
    [0.000000, 0.000000],
    [-0.216506, 0.375000],
    [0.216506, -0.375000],
    [-0.216506, -0.375000],
    [0.216506, 0.375000],
    [-0.433013, 0.000000],
    [0.433013, 0.000000],
    [-0.144338, 0.250000],
    [0.144338, -0.250000],
    [-0.144338, -0.250000],
    [0.144338, 0.250000],
    [-0.288675, 0.000000],
    [0.288675, 0.000000],
    [-0.072169, 0.125000],
    [0.072169, -0.125000],
    [-0.072169, -0.125000],
    [0.072169, 0.125000],
    [-0.144338, 0.000000],
    [0.144338, 0.000000],
    [-0.360844, 0.125000],
    [-0.360844, -0.125000],
    [0.360844, 0.125000],
    [0.360844, -0.125000],
    [-0.288675, 0.250000],
    [-0.288675, -0.250000],
    [0.288675, 0.250000],
    [0.288675, -0.250000],
    [-0.072169, 0.375000],
    [-0.072169, -0.375000],
    [0.072169, 0.375000],
    [0.072169, -0.375000],
    [-0.216506, 0.125000],
    [-0.216506, -0.125000],
    [0.216506, 0.125000],
    [0.216506, -0.125000],
    [0.000000, 0.250000],
    [0.000000, -0.250000],
];
const HEX_JITTER4: f64 = 0.0721688;
const HEX_STEPS4: &[u32] = &[7, 6, 6, 4, 4, 4, 4, 2, 0];

/// The lens of a focal-blur camera, ready to jitter rays.
#[derive(Debug, Clone, PartialEq)]
pub struct Lens {
    /// The settings it was made from.
    pub settings: FocalBlur,
    /// Variance below which `n` samples are enough: `threshold[n − 1]`.
    pub threshold: Vec<f64>,
    /// Sample positions on the aperture, in `[−0.5, 0.5]²`.
    pub grid: Vec<DVec2>,
    /// Samples to take between confidence tests (a hexagonal grid's rings), ending in 0;
    /// empty for batches of 4.
    pub steps: &'static [u32],
    /// Jitter of each sample position, in grid units.
    pub max_jitter: f64,
    /// Unit vector across the view, `normalize(up × direction)`.
    pub x_perp: DVec3,
    /// Unit vector up the view, `normalize(direction × x_perp)`.
    pub y_perp: DVec3,
    /// The focal distance in units of the direction vector's length.
    pub focal_distance: f64,
}

impl Lens {
    /// The lens of a camera with `direction` and `up` (after its transforms).
    pub fn new(settings: FocalBlur, direction: DVec3, up: DVec3) -> Lens {
        let n = settings.samples as usize;
        // Thresholds of the confidence test: T1 = variance / chdtri(n − 1, confidence),
        // threshold[i] = T1 · chdtri(i + 1, confidence).
        let threshold = if n > 1 {
            let t1 = settings.variance / chdtri((n - 1) as f64, settings.confidence);
            (0..n)
                .map(|i| t1 * chdtri((i + 1) as f64, settings.confidence))
                .collect()
        } else {
            vec![0.0; n.max(1)]
        };
        let (standard, steps, max_jitter): (&[[f64; 2]], &'static [u32], f64) = if n >= 37 {
            (&HEX_GRID4, HEX_STEPS4, HEX_JITTER4)
        } else if n >= 19 {
            (&HEX_GRID3, HEX_STEPS3, HEX_JITTER3)
        } else if n >= 7 {
            (&HEX_GRID2, HEX_STEPS2, HEX_JITTER2)
        } else {
            (&GRID1, &[], 0.0)
        };
        // The hexagonal grids' own jitter applies only at exactly their size.
        let max_jitter = match n {
            7 | 19 | 37 => max_jitter,
            _ => 0.5 / (n as f64).sqrt(),
        };
        let mut grid: Vec<DVec2> = standard
            .iter()
            .take(n)
            .map(|p| DVec2::new(p[0], p[1]))
            .collect();
        if n > standard.len() {
            fill_disc(&mut grid, standard.len(), n);
        }
        let x_perp = up.cross(direction).normalize();
        let y_perp = direction.cross(x_perp).normalize();
        Lens {
            settings,
            threshold,
            grid,
            steps,
            max_jitter,
            x_perp,
            y_perp,
            focal_distance: settings.focal_distance / direction.length(),
        }
    }

    /// Moves the eye of `ray` (whose direction is not yet normalised) to lens sample
    /// `sample`, jittered by the pixel position `(x, y)`, and turns the ray so that it
    /// still meets the focal plane where it did (`TracePixel::JitterCameraRay`). The eye
    /// is `location` offset on the lens, whatever the ray's origin was.
    pub fn jitter(&self, ray: &mut Ray, location: DVec3, x: f64, y: f64, sample: usize) {
        let r = self.settings.aperture * 0.5;
        let (jx, jy) = crate::render::jitter::jitter(x, y);
        let xjit = f64::from(jx) * (self.max_jitter * 2.0);
        let yjit = f64::from(jy) * (self.max_jitter * 2.0);
        let p = self.grid[sample];
        let xlen = r * (p.x + xjit);
        let ylen = r * (p.y + yjit);
        let deflection = self.x_perp * xlen - self.y_perp * ylen;
        ray.origin = location + deflection;
        ray.direction = (ray.direction * self.focal_distance - deflection).normalize();
    }
}

impl Lens {
    /// Draws the sample positions from the shape of a `bokeh` pigment, as
    /// `TracePixel::FocalBlurData` does: points of the 2-D Halton sequence (bases 2 and
    /// 3) on `[−0.5, 0.5]²`, each kept when a number of a fresh Mersenne-twister stream
    /// is at most `weight(x + 0.5, y + 0.5)` (the pigment's grey there) plus the tries so
    /// far over `samples²` (which ends the search on a black pigment). The jitter is
    /// `0.5 / √samples` and the confidence test runs on batches of 4.
    pub fn use_bokeh(&mut self, weight: impl Fn(f64, f64) -> f64) {
        let n = self.settings.samples as usize;
        self.max_jitter = 0.5 / (n as f64).sqrt();
        self.steps = &[];
        let max_tries = (n as f64) * (n as f64);
        let mut random = crate::render::random::UniformDoubles::new();
        let mut tries = 0usize;
        let mut index = 0usize;
        self.grid.clear();
        for _ in 0..n {
            let v = loop {
                let v = DVec2::new(-0.5 + halton(2, index), -0.5 + halton(3, index));
                index += 1;
                let w = weight(v.x + 0.5, v.y + 0.5) + tries as f64 / max_tries;
                tries += 1;
                if random.next_double() <= w {
                    break v;
                }
            };
            self.grid.push(v);
        }
    }
}

/// The sample positions past the standard grid: Halton points on the disc of radius 1/2
/// (bases 2 and 3), each skipped while its cell of an odd `g × g` grid is taken or it lies
/// outside the disc, as long as enough candidates remain.
fn fill_disc(grid: &mut Vec<DVec2>, standard: usize, n: usize) {
    let g = 2 * ((n as f64 / std::f64::consts::PI).sqrt().ceil() as usize) + 1;
    let mut taken = vec![0u8; g * g];
    let cell = |v: DVec2| -> (usize, usize) {
        let xi = (((v.x + 0.5) * g as f64) as i64).clamp(0, g as i64 - 1) as usize;
        let yi = (((v.y + 0.5) * g as f64) as i64).clamp(0, g as i64 - 1) as usize;
        (xi, yi)
    };
    for p in grid.iter() {
        let xi = ((p.x + 0.5) * g as f64) as usize;
        let yi = ((p.y + 0.5) * g as f64) as usize;
        taken[yi * g + xi] = taken[yi * g + xi].wrapping_add(1);
    }
    let count = n * 10;
    let mut remain = count;
    let mut index = 0usize;
    let mut next = || {
        let v = halton_on_disc(index % count);
        index += 1;
        v
    };
    for i in standard..n {
        let mut v = next();
        let (mut xi, mut yi) = cell(v);
        remain -= 1;
        while (taken[yi * g + xi] != 0 || v.length_squared() > 0.25) && remain > n - i {
            v = next();
            (xi, yi) = cell(v);
            remain -= 1;
        }
        grid.push(v);
        taken[yi * g + xi] = taken[yi * g + xi].wrapping_add(1);
    }
}

/// Point `index` of POV-Ray's Halton sequence on the disc of radius 1/2: radius
/// `sqrt(h₂ · 0.25)`, angle `h₃ · 2π`, with `hᵦ` the radical inverse of `index + 1`.
fn halton_on_disc(index: usize) -> DVec2 {
    let r = (halton(2, index) * 0.25).sqrt();
    let theta = halton(3, index) * (2.0 * std::f64::consts::PI);
    DVec2::new(r * theta.cos(), r * theta.sin())
}

/// The radical inverse of `index + 1` in `base`.
fn halton(base: usize, index: usize) -> f64 {
    let mut i = index + 1;
    let mut h = 0.0;
    let mut q = 1.0 / base as f64;
    while i > 0 {
        h += (i % base) as f64 * q;
        i /= base;
        q /= base as f64;
    }
    h
}

// The inverse chi-square distribution, after Cephes (S. L. Moshier), as POV-Ray's
// chi2.cpp uses it: `chdtri(df, y) = 2·igami(df/2, y)`.

const MACHEP: f64 = 1.387_778_780_781_445_7e-17;
const MAXLOG: f64 = 8.802_969_193_111_305e1;
const BIG: f64 = 1.441_151_880_758_558_7e17;
#[allow(clippy::excessive_precision)]
const LOGPI: f64 = 1.14472988584940017414;
#[allow(clippy::excessive_precision)]
const LS2PI: f64 = 0.91893853320467274178;
#[allow(clippy::excessive_precision)]
const S2PI: f64 = 2.50662827463100050242;
const MAXLGM: f64 = 2.556348e305;
const MAXNUM: f64 = 1.701_411_834_604_692_3e38;

#[allow(clippy::excessive_precision)]
const LGAM_A: [f64; 5] = [
    8.11614167470508450300E-4,
    -5.95061904284301438324E-4,
    7.93650340457716943945E-4,
    -2.77777777730099687205E-3,
    8.33333333333331927722E-2,
];
#[allow(clippy::excessive_precision)]
const LGAM_B: [f64; 6] = [
    -1.37825152569120859100E3,
    -3.88016315134637840924E4,
    -3.31612992738871184744E5,
    -1.16237097492762307383E6,
    -1.72173700820839662146E6,
    -8.53555664245765465627E5,
];
/// The denominator of `lgam`'s rational approximation on `[2, 3)`. POV-Ray's table keeps
/// Cephes's implied leading 1 as a real entry, so its `p1evl(x, C, 6)` evaluates
/// `x⁶ + x⁵ + c₁x⁴ + … + c₄x + c₅` and never reaches Cephes's last coefficient; the
/// thresholds (and so the pixels) depend on that, so it is kept.
#[allow(clippy::excessive_precision)]
const LGAM_C: [f64; 6] = [
    1.0,
    -3.51815701436523470549E2,
    -1.70642106651881159223E4,
    -2.20528590553854454839E5,
    -1.13933444367982507207E6,
    -2.53252307177582951285E6,
];
#[allow(clippy::excessive_precision)]
const NDTRI_P0: [f64; 5] = [
    -5.99633501014107895267E1,
    9.80010754185999661536E1,
    -5.66762857469070293439E1,
    1.39312609387279679503E1,
    -1.23916583867381258016E0,
];
#[allow(clippy::excessive_precision)]
const NDTRI_Q0: [f64; 8] = [
    1.95448858338141759834E0,
    4.67627912898881538453E0,
    8.63602421390890590575E1,
    -2.25462687854119370527E2,
    2.00260212380060660359E2,
    -8.20372256168333339912E1,
    1.59056225126211695515E1,
    -1.18331621121330003142E0,
];
#[allow(clippy::excessive_precision)]
const NDTRI_P1: [f64; 9] = [
    4.05544892305962419923E0,
    3.15251094599893866154E1,
    5.71628192246421288162E1,
    4.40805073893200834700E1,
    1.46849561928858024014E1,
    2.18663306850790267539E0,
    -1.40256079171354495875E-1,
    -3.50424626827848203418E-2,
    -8.57456785154685413611E-4,
];
#[allow(clippy::excessive_precision)]
const NDTRI_Q1: [f64; 8] = [
    1.57799883256466749731E1,
    4.53907635128879210584E1,
    4.13172038254672030440E1,
    1.50425385692907503408E1,
    2.50464946208309415979E0,
    -1.42182922854787788574E-1,
    -3.80806407691578277194E-2,
    -9.33259480895457427372E-4,
];
#[allow(clippy::excessive_precision)]
const NDTRI_P2: [f64; 9] = [
    3.23774891776946035970E0,
    6.91522889068984211695E0,
    3.93881025292474443415E0,
    1.33303460815807542389E0,
    2.01485389549179081538E-1,
    1.23716634817820021358E-2,
    3.01581553508235416007E-4,
    2.65806974686737550832E-6,
    6.23974539184983293730E-9,
];
#[allow(clippy::excessive_precision)]
const NDTRI_Q2: [f64; 8] = [
    6.02427039364742014255E0,
    3.67983563856160859403E0,
    1.37702099489081330271E0,
    2.16236993594496635890E-1,
    1.34204006088543189037E-2,
    3.28014464682127739104E-4,
    2.89247864745380683936E-6,
    6.79019408009981274425E-9,
];

/// `Σ coef[i]·x^(N−i)` by Horner's rule.
fn polevl(x: f64, coef: &[f64]) -> f64 {
    coef[1..].iter().fold(coef[0], |acc, &c| acc * x + c)
}

/// Like [`polevl`] with an implied leading coefficient of 1.
fn p1evl(x: f64, coef: &[f64]) -> f64 {
    coef[1..].iter().fold(x + coef[0], |acc, &c| acc * x + c)
}

/// `x` with `chi²_df` survival probability `y`.
pub fn chdtri(df: f64, y: f64) -> f64 {
    if !(0.0..=1.0).contains(&y) || df < 1.0 {
        return 0.0;
    }
    2.0 * igami(0.5 * df, y)
}

/// The natural logarithm of |Γ(x)|.
fn lgam(x: f64) -> f64 {
    if x < -34.0 {
        let q = -x;
        let w = lgam(q);
        let mut p = q.floor();
        if p == q {
            return MAXNUM;
        }
        let mut z = q - p;
        if z > 0.5 {
            p += 1.0;
            z = p - q;
        }
        z = q * (std::f64::consts::PI * z).sin();
        if z == 0.0 {
            return MAXNUM;
        }
        return LOGPI - z.ln() - w;
    }
    if x < 13.0 {
        let mut x = x;
        let mut z = 1.0;
        while x >= 3.0 {
            x -= 1.0;
            z *= x;
        }
        while x < 2.0 {
            if x == 0.0 {
                return MAXNUM;
            }
            z /= x;
            x += 1.0;
        }
        if z < 0.0 {
            z = -z;
        }
        if x == 2.0 {
            return z.ln();
        }
        x -= 2.0;
        let p = x * polevl(x, &LGAM_B) / p1evl(x, &LGAM_C);
        return z.ln() + p;
    }
    if x > MAXLGM {
        return MAXNUM;
    }
    let mut q = (x - 0.5) * x.ln() - x + LS2PI;
    if x > 1.0e8 {
        return q;
    }
    let p = 1.0 / (x * x);
    if x >= 1000.0 {
        q += ((7.936_507_936_507_937e-4 * p - 2.777_777_777_777_778e-3) * p
            + 0.083_333_333_333_333_33)
            / x;
    } else {
        q += polevl(p, &LGAM_A) / x;
    }
    q
}

/// The complemented incomplete gamma integral.
fn igamc(a: f64, x: f64) -> f64 {
    if x <= 0.0 || a <= 0.0 {
        return 1.0;
    }
    if x < 1.0 || x < a {
        return 1.0 - igam(a, x);
    }
    let ax = a * x.ln() - x - lgam(a);
    if ax < -MAXLOG {
        return 0.0;
    }
    let ax = ax.exp();
    // Continued fraction.
    let mut y = 1.0 - a;
    let mut z = x + y + 1.0;
    let mut c = 0.0;
    let (mut pkm2, mut qkm2) = (1.0, x);
    let (mut pkm1, mut qkm1) = (x + 1.0, z * x);
    let mut ans = pkm1 / qkm1;
    loop {
        c += 1.0;
        y += 1.0;
        z += 2.0;
        let yc = y * c;
        let pk = pkm1 * z - pkm2 * yc;
        let qk = qkm1 * z - qkm2 * yc;
        let t = if qk != 0.0 {
            let r = pk / qk;
            let t = ((ans - r) / r).abs();
            ans = r;
            t
        } else {
            1.0
        };
        pkm2 = pkm1;
        pkm1 = pk;
        qkm2 = qkm1;
        qkm1 = qk;
        if pk.abs() > BIG {
            pkm2 /= BIG;
            pkm1 /= BIG;
            qkm2 /= BIG;
            qkm1 /= BIG;
        }
        if t <= MACHEP {
            break;
        }
    }
    ans * ax
}

/// The incomplete gamma integral (left tail).
fn igam(a: f64, x: f64) -> f64 {
    if x <= 0.0 || a <= 0.0 {
        return 0.0;
    }
    if x > 1.0 && x > a {
        return 1.0 - igamc(a, x);
    }
    let ax = a * x.ln() - x - lgam(a);
    if ax < -MAXLOG {
        return 0.0;
    }
    let ax = ax.exp();
    // Power series.
    let mut r = a;
    let mut c = 1.0;
    let mut ans = 1.0;
    loop {
        r += 1.0;
        c *= x / r;
        ans += c;
        if c / ans <= MACHEP {
            break;
        }
    }
    ans * ax / a
}

/// The inverse of [`igamc`] in `x`: Newton steps from Wilson–Hilferty's approximation.
fn igami(a: f64, y0: f64) -> f64 {
    let mut d = 1.0 / (9.0 * a);
    let y = 1.0 - d - ndtri(y0) * d.sqrt();
    let mut x0 = a * y * y * y;
    let lgm = lgam(a);
    for i in 0..10 {
        if x0 <= 0.0 {
            return 0.0;
        }
        let y = igamc(a, x0);
        d = (a - 1.0) * x0.ln() - x0 - lgm;
        if d < -MAXLOG {
            break;
        }
        d = -d.exp();
        if d == 0.0 {
            break;
        }
        d = (y - y0) / d;
        x0 -= d;
        if i < 3 {
            continue;
        }
        if (d / x0).abs() < 2.0 * MACHEP {
            break;
        }
    }
    x0
}

/// The inverse of the standard normal distribution function.
fn ndtri(y0: f64) -> f64 {
    if y0 <= 0.0 {
        return -MAXNUM;
    }
    if y0 >= 1.0 {
        return MAXNUM;
    }
    let exp_m2 = 0.135_335_283_236_612_7;
    let mut negate = true;
    let mut y = y0;
    if y > 1.0 - exp_m2 {
        y = 1.0 - y;
        negate = false;
    }
    if y > exp_m2 {
        y -= 0.5;
        let y2 = y * y;
        let x = y + y * (y2 * polevl(y2, &NDTRI_P0) / p1evl(y2, &NDTRI_Q0));
        return x * S2PI;
    }
    let x = (-2.0 * y.ln()).sqrt();
    let x0 = x - x.ln() / x;
    let z = 1.0 / x;
    let x1 = if x < 8.0 {
        z * polevl(z, &NDTRI_P1) / p1evl(z, &NDTRI_Q1)
    } else {
        z * polevl(z, &NDTRI_P2) / p1evl(z, &NDTRI_Q2)
    };
    let x = x0 - x1;
    if negate { -x } else { x }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn chdtri_inverts_the_chi_square_survival_function() {
        // Large degrees of freedom use Stirling's series, exact up to rounding:
        // chi²(30) survival 0.9 at 20.5992.
        assert!((chdtri(30.0, 0.9) - 20.599_234_584_686_4).abs() < 1e-6);
        // Below 26 degrees of freedom POV-Ray's log-gamma is off (see `LGAM_C`), so its
        // inverse is too: chi²(10) survival 0.9 is 4.8652 in truth.
        let x = chdtri(10.0, 0.9);
        assert!(x.is_finite() && x > 0.0);
    }

    #[test]
    fn disc_samples_fill_the_grid() {
        let settings = FocalBlur {
            aperture: 1.0,
            samples: 50,
            min_samples: 0,
            confidence: 0.9,
            variance: 1e-4,
            focal_distance: 1.0,
        };
        let lens = Lens::new(settings, DVec3::Z, DVec3::Y);
        assert_eq!(lens.grid.len(), 50);
        assert_eq!(lens.grid[..37], HEX_GRID4.map(|p| DVec2::new(p[0], p[1])));
        assert!(lens.grid.iter().all(|p| p.length() <= 0.5 + 1e-12));
        assert!((lens.max_jitter - 0.5 / 50f64.sqrt()).abs() < 1e-15);
    }
}
