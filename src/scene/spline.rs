//! POV-Ray's splines (`spline { }` values of the scene language, and later the paths of
//! `sphere_sweep`, `lathe` and `prism`): linear, quadratic, cubic (Catmull-Rom) and natural
//! interpolation of up to five components, evaluated as POV-Ray's `splines.cpp` does.

/// How a spline interpolates between its points.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum SplineKind {
    /// `linear_spline` (the default).
    #[default]
    Linear,
    /// `quadratic_spline`: a parabola through three neighbouring points.
    Quadratic,
    /// `cubic_spline`: Catmull-Rom, which cannot interpolate before its second point or
    /// after its next-to-last.
    Cubic,
    /// `natural_spline`: a natural cubic spline through every point.
    Natural,
}

impl SplineKind {
    /// The kind a keyword names.
    pub fn from_keyword(w: &str) -> Option<Self> {
        Some(match w {
            "linear_spline" => SplineKind::Linear,
            "quadratic_spline" => SplineKind::Quadratic,
            "cubic_spline" => SplineKind::Cubic,
            "natural_spline" => SplineKind::Natural,
            _ => return None,
        })
    }
}

/// One point: its parameter and value.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SplineEntry {
    /// Parameter (the "time" of the point).
    pub par: f64,
    /// Value, five components.
    pub vec: [f64; 5],
}

/// A spline: its points sorted by parameter, how many components its values have.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Spline {
    /// Interpolation.
    pub kind: SplineKind,
    /// Points, sorted by parameter; one per parameter.
    pub entries: Vec<SplineEntry>,
    /// Number of components of its values (2 to 5).
    pub terms: usize,
}

impl Spline {
    /// Index of the first point whose parameter is at least `t` (POV-Ray's `findt`:
    /// 0 before the first point, the number of points at or after the last).
    fn findt(&self, t: f64) -> usize {
        let se = &self.entries;
        let n = se.len();
        if n == 0 || t <= se[0].par {
            return 0;
        }
        if t >= se[n - 1].par {
            return n;
        }
        let mut i = n / 2;
        if t > se[i].par {
            let mut i2 = n - 1;
            while i2 - i > 1 {
                if t > se[i + (i2 - i) / 2].par {
                    i += (i2 - i) / 2;
                } else {
                    i2 = i + (i2 - i) / 2;
                }
            }
            i2
        } else {
            let mut i2 = 0;
            while i - i2 > 1 {
                if t > se[i2 + (i - i2) / 2].par {
                    i2 += (i - i2) / 2;
                } else {
                    i = i2 + (i - i2) / 2;
                }
            }
            i
        }
    }

    /// Adds a point, replacing one of the same parameter (POV-Ray's
    /// `Insert_Spline_Entry`).
    pub fn insert(&mut self, par: f64, vec: [f64; 5]) {
        let i = self.findt(par);
        let n = self.entries.len();
        if n != 0 && i < n && self.entries[i].par == par {
            self.entries[i].vec = vec;
        } else if n != 0 && i == n && self.entries[n - 1].par == par {
            self.entries[n - 1].vec = vec;
        } else {
            self.entries.insert(i, SplineEntry { par, vec });
        }
    }

    /// The second derivatives of a natural spline at each point, per component
    /// (POV-Ray's `Precompute_Cubic_Coeffs`).
    #[allow(clippy::needless_range_loop)] // POV-Ray's index form, kept to compare with it
    fn natural_coeffs(&self) -> Vec<[f64; 5]> {
        let se = &self.entries;
        let n = se.len();
        let mut coeff = vec![[0.0; 5]; n];
        if n < 3 {
            return coeff;
        }
        let (mut h, mut b, mut u, mut v) = (vec![0.0; n], vec![0.0; n], vec![0.0; n], vec![0.0; n]);
        for k in 0..5 {
            for i in 0..=n - 2 {
                h[i] = se[i + 1].par - se[i].par;
                b[i] = (se[i + 1].vec[k] - se[i].vec[k]) / h[i];
            }
            u[1] = 2.0 * (h[0] + h[1]);
            v[1] = 6.0 * (b[1] - b[0]);
            for i in 2..=n - 2 {
                u[i] = 2.0 * (h[i] + h[i - 1]) - (h[i - 1] * h[i - 1]) / u[i - 1];
                v[i] = 6.0 * (b[i] - b[i - 1]) - (h[i - 1] * v[i - 1]) / u[i - 1];
            }
            coeff[n - 1][k] = 0.0;
            for i in (1..=n - 2).rev() {
                coeff[i][k] = (v[i] - h[i] * coeff[i + 1][k]) / u[i];
            }
            coeff[0][k] = 0.0;
        }
        coeff
    }

    /// The value at `t` (POV-Ray's `Get_Spline_Val`), all five components.
    pub fn eval(&self, t: f64) -> [f64; 5] {
        let se = &self.entries;
        let mut out = [0.0; 5];
        if se.is_empty() {
            return out;
        }
        let last = se.len() - 1;
        if last == 0 {
            return se[0].vec;
        }
        let i = self.findt(t);
        let coeff = if self.kind == SplineKind::Natural {
            self.natural_coeffs()
        } else {
            Vec::new()
        };
        for (k, slot) in out.iter_mut().enumerate() {
            *slot = match self.kind {
                SplineKind::Linear | SplineKind::Quadratic | SplineKind::Natural if i == 0 => {
                    se[0].vec[k]
                }
                SplineKind::Linear | SplineKind::Quadratic | SplineKind::Natural if i > last => {
                    se[last].vec[k]
                }
                SplineKind::Linear => linear(se, i - 1, k, t),
                SplineKind::Quadratic if last == 1 => linear(se, i - 1, k, t),
                SplineKind::Quadratic if i > 1 => quadratic(se, i - 1, k, t),
                SplineKind::Quadratic => quadratic(se, i, k, t),
                SplineKind::Natural => natural(se, &coeff, i - 1, k, t),
                SplineKind::Cubic if last == 1 => (se[0].vec[k] + se[1].vec[k]) / 2.0,
                SplineKind::Cubic if i < 2 => se[1].vec[k],
                SplineKind::Cubic if i >= last => se[last - 1].vec[k],
                SplineKind::Cubic => catmull_rom(se, i - 1, k, t),
            };
        }
        out
    }
}

fn linear(se: &[SplineEntry], i: usize, k: usize, p: f64) -> f64 {
    let (p1, p2) = (se[i].par, se[i + 1].par);
    let (v1, v2) = (se[i].vec[k], se[i + 1].vec[k]);
    (p - p1) * (v2 - v1) / (p2 - p1) + v1
}

/// The parabola through points `i - 1`, `i`, `i + 1`, in POV-Ray's form.
fn quadratic(se: &[SplineEntry], i: usize, k: usize, p: f64) -> f64 {
    let (p1, p2, p3) = (se[i - 1].par, se[i].par, se[i + 1].par);
    let (v1, v2, v3) = (se[i - 1].vec[k], se[i].vec[k], se[i + 1].vec[k]);
    let n = (p2 - p1) * (p3 - p1) * (p3 - p2);
    let a = (-p2 * v1 + p3 * v1 + p1 * v2 - p3 * v2 - p1 * v3 + p2 * v3) / n;
    let b = (p2 * p2 * v1 - p3 * p3 * v1 - p1 * p1 * v2 + p3 * p3 * v2 + p1 * p1 * v3
        - p2 * p2 * v3)
        / n;
    let c = (-p2 * p2 * p3 * v1 + p2 * p3 * p3 * v1 + p1 * p1 * p3 * v2
        - p1 * p3 * p3 * v2
        - p1 * p1 * p2 * v3
        + p1 * p2 * p2 * v3)
        / n;
    (a * p + b) * p + c
}

fn natural(se: &[SplineEntry], coeff: &[[f64; 5]], i: usize, k: usize, p: f64) -> f64 {
    let h = se[i + 1].par - se[i].par;
    let d = p - se[i].par;
    let mut tmp = coeff[i][k] / 2.0 + (d * (coeff[i + 1][k] - coeff[i][k])) / (6.0 * h);
    tmp = -(h / 6.0) * (coeff[i + 1][k] + 2.0 * coeff[i][k])
        + (se[i + 1].vec[k] - se[i].vec[k]) / h
        + d * tmp;
    se[i].vec[k] + d * tmp
}

fn catmull_rom(se: &[SplineEntry], i: usize, k: usize, p: f64) -> f64 {
    let dt = se[i + 1].par - se[i].par;
    let u = (p - se[i].par) / dt;
    let dp0 = ((se[i].vec[k] - se[i - 1].vec[k]) / (se[i].par - se[i - 1].par)
        + (se[i + 1].vec[k] - se[i].vec[k]) / (se[i + 1].par - se[i].par))
        / 2.0
        * dt;
    let dp1 = ((se[i + 2].vec[k] - se[i + 1].vec[k]) / (se[i + 2].par - se[i + 1].par)
        + (se[i + 1].vec[k] - se[i].vec[k]) / (se[i + 1].par - se[i].par))
        / 2.0
        * dt;
    se[i].vec[k] * (2.0 * u * u * u - 3.0 * u * u + 1.0)
        + se[i + 1].vec[k] * (3.0 * u * u - 2.0 * u * u * u)
        + dp0 * (u * u * u - 2.0 * u * u + u)
        + dp1 * (u * u * u - u * u)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn spline(kind: SplineKind, pts: &[(f64, f64)]) -> Spline {
        let mut s = Spline {
            kind,
            terms: 2,
            ..Default::default()
        };
        for &(t, v) in pts {
            s.insert(t, [v; 5]);
        }
        s
    }

    #[test]
    fn linear_interpolates_and_clamps() {
        let s = spline(SplineKind::Linear, &[(1.0, 10.0), (0.0, 0.0), (2.0, 0.0)]);
        assert_eq!(s.entries[0].par, 0.0, "points are kept sorted");
        assert_eq!(s.eval(0.5)[0], 5.0);
        assert_eq!(s.eval(1.5)[0], 5.0);
        assert_eq!(s.eval(-1.0)[0], 0.0);
        assert_eq!(s.eval(9.0)[0], 0.0);
    }

    #[test]
    fn quadratic_and_natural_pass_through_points() {
        let pts = [(0.0, 1.0), (1.0, 3.0), (2.0, 2.0), (3.0, 5.0)];
        for kind in [SplineKind::Quadratic, SplineKind::Natural] {
            let s = spline(kind, &pts);
            for &(t, v) in &pts[1..] {
                assert!((s.eval(t)[0] - v).abs() < 1e-12, "{kind:?} at {t}");
            }
        }
        // A parabola is reproduced exactly by the quadratic spline.
        let p = spline(SplineKind::Quadratic, &[(0.0, 0.0), (1.0, 1.0), (2.0, 4.0)]);
        assert!((p.eval(1.5)[0] - 2.25).abs() < 1e-12);
    }

    #[test]
    fn cubic_holds_its_second_and_next_to_last_points_outside() {
        let s = spline(
            SplineKind::Cubic,
            &[(0.0, 0.0), (1.0, 1.0), (2.0, 4.0), (3.0, 9.0)],
        );
        assert_eq!(s.eval(0.5)[0], 1.0);
        assert_eq!(s.eval(2.5)[0], 4.0);
        let mid = s.eval(1.5)[0];
        assert!(mid > 1.0 && mid < 4.0);
    }
}
