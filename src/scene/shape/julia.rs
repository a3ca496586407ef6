//! `julia_fractal { <c> [quaternion | hypercomplex] [function] [max_iteration N]
//! [precision P] [slice <s>, d] }` (POV-Ray `fractal.cpp`, `quatern.cpp`, `hcmplx.cpp`):
//! the 3-D slice of a 4-D Julia set, the points whose orbit under `q → f(q) + c` stays
//! within the escape radius for `max_iteration` steps. A ray marches through the
//! bounding sphere with steps from a distance estimate, then halves its last step until
//! it is within the tolerance of the surface.
//!
//! The formulas follow POV-Ray's term for term, including its quirks: hypercomplex
//! `cube` squares, the hypercomplex function variants start the inside test's orbit at
//! `<x, y, y>`, and their normals multiply the function's values rather than its
//! derivatives.

use std::cell::RefCell;

use glam::DVec3;

use super::{Bounds, Geometry};
use crate::scene::geometry::{EPSILON, Ray};
use crate::scene::transform::Transform;
use crate::sdl::ast::TransformOp;

/// `Fractal_Tolerance` of `fractal.cpp`: the march's smallest step and final precision.
const TOLERANCE: f64 = 1e-7;
/// `Fractal_Tolerance` of `hcmplx.cpp`: how much the estimated normal must face the ray
/// for a distance estimate.
const H_TOLERANCE: f64 = 1e-8;

/// The algebra the orbit is computed in.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Algebra {
    /// `quaternion` (the default): only `sqr` and `cube`.
    Quaternion,
    /// `hypercomplex`.
    Hypercomplex,
}

/// The function of the iteration `q → f(q) + c`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum JuliaFunction {
    /// `sqr` (the default).
    Sqr,
    /// `cube`.
    Cube,
    /// `reciprocal` (hypercomplex only).
    Reciprocal,
    /// A complex function applied to the two complex halves of a hypercomplex number.
    Complex(ComplexFunction),
}

/// The complex functions of the hypercomplex algebra (POV-Ray `Complex_Function_List`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum ComplexFunction {
    /// `exp`
    Exp,
    /// `ln`
    Ln,
    /// `sin`
    Sin,
    /// `asin`
    Asin,
    /// `cos`
    Cos,
    /// `acos`
    Acos,
    /// `tan`
    Tan,
    /// `atan`
    Atan,
    /// `sinh`
    Sinh,
    /// `asinh`
    Asinh,
    /// `cosh`
    Cosh,
    /// `acosh`
    Acosh,
    /// `tanh`
    Tanh,
    /// `atanh`
    Atanh,
    /// `pwr(re, im)`: the power of that complex exponent.
    Pwr(f64, f64),
}

/// A 4-D point `(x, y, z, w)`.
type Q = [f64; 4];

thread_local! {
    /// The orbit of the last iteration (POV-Ray's per-thread `Fractal_IStack`).
    static ORBIT: RefCell<Vec<Q>> = const { RefCell::new(Vec::new()) };
}

/// How many recent hits keep their normals for shading.
const KEPT: usize = 1024;

/// The normals of a thread's recent fractal hits, with their world points.
struct Hits {
    next: usize,
    points: [DVec3; KEPT],
    normals: [DVec3; KEPT],
}

impl Hits {
    /// Keeps a hit; its slot is its part number.
    fn push(&mut self, p: DVec3, n: DVec3) -> u32 {
        let slot = self.next;
        self.next = (slot + 1) % KEPT;
        self.points[slot] = p;
        self.normals[slot] = n;
        slot as u32
    }

    /// The normal kept in `slot`, when it was kept for a point within a hair of `p`.
    fn get(&self, slot: u32, p: DVec3) -> Option<DVec3> {
        let slot = slot as usize;
        if slot >= KEPT {
            return None;
        }
        let q = self.points[slot];
        let close = (q - p).abs().max_element() <= 1e-6 * (1.0 + p.abs().max_element());
        close.then_some(self.normals[slot])
    }
}

thread_local! {
    /// The thread's recent hits.
    static HITS: RefCell<Hits> = const {
        RefCell::new(Hits {
            next: 0,
            points: [DVec3::ZERO; KEPT],
            normals: [DVec3::ZERO; KEPT],
        })
    };
}

/// A Julia fractal in its own space, with POV-Ray's derived escape value and bound.
#[derive(Debug, Clone, PartialEq)]
pub struct JuliaFractal {
    /// The constant `c` of the iteration.
    pub c: Q,
    /// The algebra.
    pub algebra: Algebra,
    /// The iterated function.
    pub function: JuliaFunction,
    /// Steps of the orbit (`max_iteration`, at least 1).
    pub iterations: usize,
    /// The march's smallest step: 1 / `precision`.
    pub precision: f64,
    /// The unit 4-D normal of the slicing hyperplane (its `w` not 0).
    pub slice: Q,
    /// The hyperplane's distance from the origin.
    pub slice_dist: f64,
    /// Squared orbit magnitude beyond which a point escapes.
    exit_value: f64,
    /// Squared radius of the bounding sphere about the origin.
    radius2: f64,
    /// Own space → world, once transformed.
    pub transform: Option<Transform>,
    /// Whether the inside test is turned round (reset by every transform, as POV-Ray's
    /// `Compute_BBox` does).
    pub inverted: bool,
}

/// Real part first.
#[derive(Debug, Clone, Copy)]
struct Cx {
    x: f64,
    y: f64,
}

fn cmul(a: Cx, b: Cx) -> Cx {
    Cx {
        x: a.x * b.x - a.y * b.y,
        y: a.x * b.y + a.y * b.x,
    }
}

/// `a / b`; `target` when `b` is 0, where POV-Ray's `Complex_Div` leaves its result as it was.
fn cdiv(target: Cx, a: Cx, b: Cx) -> Cx {
    let m = b.x * b.x + b.y * b.y;
    if m == 0.0 {
        return target;
    }
    let yx = b.x / m;
    let yy = -b.y / m;
    Cx {
        x: a.x * yx - a.y * yy,
        y: a.x * yy + a.y * yx,
    }
}

fn cln(a: Cx) -> Cx {
    let m = (a.x * a.x + a.y * a.y).sqrt();
    Cx {
        x: m.ln(),
        y: a.y.atan2(a.x),
    }
}

fn csqrt(a: Cx) -> Cx {
    if a.x == 0.0 && a.y == 0.0 {
        return Cx { x: 0.0, y: 0.0 };
    }
    let mag = (a.x * a.x + a.y * a.y).sqrt().sqrt();
    let theta = a.y.atan2(a.x) / 2.0;
    Cx {
        x: mag * theta.cos(),
        y: mag * theta.sin(),
    }
}

fn catanh(target: Cx, a: Cx) -> Cx {
    if a.x == 0.0 {
        return Cx {
            x: 0.0,
            y: a.y.atan(),
        };
    }
    if a.x.abs() == 1.0 && a.y == 0.0 {
        return target;
    }
    if a.x.abs() < 1.0 && a.y == 0.0 {
        return Cx {
            x: ((1.0 + a.x) / (1.0 - a.x)).ln() / 2.0,
            y: 0.0,
        };
    }
    let t0 = Cx {
        x: 1.0 + a.x,
        y: a.y,
    };
    let t1 = Cx {
        x: 1.0 - a.x,
        y: -a.y,
    };
    // POV-Ray's quotient lands in an unset temporary when the divisor is 0.
    let t2 = cln(cdiv(Cx { x: 0.0, y: 0.0 }, t0, t1));
    Cx {
        x: 0.5 * t2.x,
        y: 0.5 * t2.y,
    }
}

impl ComplexFunction {
    /// The function's value at `a`; `target` is what POV-Ray leaves in the result when
    /// a case sets nothing (POV-Ray `Complex_Exp`, `Complex_Ln`, … in `hcmplx.cpp`).
    fn eval(self, target: Cx, a: Cx) -> Cx {
        match self {
            ComplexFunction::Exp => {
                let e = a.x.exp();
                Cx {
                    x: e * a.y.cos(),
                    y: e * a.y.sin(),
                }
            }
            ComplexFunction::Ln => cln(a),
            ComplexFunction::Sin => Cx {
                x: a.x.sin() * a.y.cosh(),
                y: a.x.cos() * a.y.sinh(),
            },
            ComplexFunction::Sinh => Cx {
                x: a.x.sinh() * a.y.cos(),
                y: a.x.cosh() * a.y.sin(),
            },
            ComplexFunction::Cos => Cx {
                x: a.x.cos() * a.y.cosh(),
                y: -a.x.sin() * a.y.sinh(),
            },
            ComplexFunction::Cosh => Cx {
                x: a.x.cosh() * a.y.cos(),
                y: a.x.sinh() * a.y.sin(),
            },
            ComplexFunction::Asin => {
                let mut t = cmul(a, a);
                t.x = 1.0 - t.x;
                t.y = -t.y;
                let mut t = csqrt(t);
                t.x += -a.y;
                t.y += a.x;
                let t = cln(t);
                Cx { x: t.y, y: -t.x }
            }
            ComplexFunction::Acos => {
                let mut t = cmul(a, a);
                t.x -= 1.0;
                let mut t = csqrt(t);
                t.x += a.x;
                t.y += a.y;
                let t = cln(t);
                Cx { x: t.y, y: -t.x }
            }
            ComplexFunction::Asinh | ComplexFunction::Acosh => {
                let mut t = cmul(a, a);
                if self == ComplexFunction::Asinh {
                    t.x += 1.0;
                } else {
                    t.x -= 1.0;
                }
                let mut t = csqrt(t);
                t.x += a.x;
                t.y += a.y;
                cln(t)
            }
            ComplexFunction::Atanh => catanh(target, a),
            ComplexFunction::Atan => {
                if a.x == 0.0 && a.y == 0.0 {
                    Cx { x: 0.0, y: 0.0 }
                } else if a.y == 0.0 {
                    Cx {
                        x: a.x.atan(),
                        y: 0.0,
                    }
                } else if a.x == 0.0 {
                    let t0 = Cx { x: a.y, y: 0.0 };
                    let t = catanh(t0, t0);
                    Cx { x: -t.y, y: t.x }
                } else {
                    let t0 = Cx { x: -a.y, y: a.x };
                    let t1 = Cx {
                        x: 1.0 - t0.x,
                        y: -t0.y,
                    };
                    let t2 = Cx {
                        x: 1.0 + t0.x,
                        y: t0.y,
                    };
                    let t3 = cln(cdiv(Cx { x: 0.0, y: 0.0 }, t1, t2));
                    Cx {
                        x: -t3.y * 0.5,
                        y: 0.5 * t3.x,
                    }
                }
            }
            ComplexFunction::Tan | ComplexFunction::Tanh => {
                let x = 2.0 * a.x;
                let y = 2.0 * a.y;
                let (num_x, num_y, denom) = if self == ComplexFunction::Tan {
                    (x.sin(), y.sinh(), x.cos() + y.cosh())
                } else {
                    (x.sinh(), y.sin(), x.cosh() + y.cos())
                };
                if denom == 0.0 {
                    return target;
                }
                Cx {
                    x: num_x / denom,
                    y: num_y / denom,
                }
            }
            ComplexFunction::Pwr(re, im) => {
                if a.x == 0.0 && a.y == 0.0 {
                    return Cx { x: 0.0, y: 0.0 };
                }
                let t = cmul(cln(a), Cx { x: re, y: im });
                let e = if t.x < -690.0 { 0.0 } else { t.x.exp() };
                Cx {
                    x: e * t.y.cos(),
                    y: e * t.y.sin(),
                }
            }
        }
    }
}

/// The hypercomplex product `a·b` (POV-Ray's `HMult`).
fn hmul(a: Q, b: Q) -> Q {
    let [x1, y1, z1, w1] = a;
    let [x2, y2, z2, w2] = b;
    [
        x1 * x2 - y1 * y2 - z1 * z2 + w1 * w2,
        y1 * x2 + x1 * y2 - w1 * z2 - z1 * w2,
        z1 * x2 - w1 * y2 + x1 * z2 - y1 * w2,
        w1 * x2 + z1 * y2 + y1 * z2 + x1 * w2,
    ]
}

/// The hypercomplex square (POV-Ray's `HSqr`).
fn hsqr([x, y, z, w]: Q) -> Q {
    [
        x * x - y * y - z * z + w * w,
        2.0 * (x * y - z * w),
        2.0 * (z * x - w * y),
        2.0 * (w * x + z * y),
    ]
}

/// The hypercomplex reciprocal, or `None` where it does not exist (POV-Ray's
/// `HReciprocal`).
fn hreciprocal([x, y, z, w]: Q) -> Option<Q> {
    let det = ((x - w) * (x - w) + (y + z) * (y + z)) * ((x + w) * (x + w) + (y - z) * (y - z));
    if det == 0.0 {
        return None;
    }
    let m = x * x + y * y + z * z + w * w;
    let t = x * w - y * z;
    Some([
        (x * m - 2.0 * w * t) / det,
        (-y * m - 2.0 * z * t) / det,
        (-z * m - 2.0 * y * t) / det,
        (w * m - 2.0 * x * t) / det,
    ])
}

/// `f` applied to the two complex halves `x − w + i(y + z)` and `x + w + i(y − z)`
/// (POV-Ray's `HFunc`).
fn hfunc(f: ComplexFunction, [x, y, z, w]: Q) -> Q {
    let zero = Cx { x: 0.0, y: 0.0 };
    let ra = f.eval(zero, Cx { x: x - w, y: y + z });
    let rb = f.eval(zero, Cx { x: x + w, y: y - z });
    [
        0.5 * (ra.x + rb.x),
        0.5 * (ra.y + rb.y),
        0.5 * (ra.y - rb.y),
        0.5 * (rb.x - ra.x),
    ]
}

/// The 3-D part of the hypercomplex normal formula shared by POV-Ray's
/// `Normal_Calc_HCompl*`: the product `p` against the last orbit point `n`.
fn hnormal([x, y, z, w]: Q, [n1, n2, n3, n4]: Q) -> DVec3 {
    DVec3::new(
        x * n1 + y * n2 + z * n3 + w * n4,
        -y * n1 + x * n2 - w * n3 + z * n4,
        -z * n1 - w * n2 + x * n3 + y * n4,
    )
}

impl JuliaFractal {
    /// A fractal of constant `c` with POV-Ray's derived escape value and bound
    /// (`Fractal::Compute_BBox`): for quaternions a radius of `1 + |c|` (plus the
    /// tolerance) up to 2, for hypercomplex numbers 4 and an escape value of 16.
    #[allow(clippy::too_many_arguments)]
    pub fn new(
        c: Q,
        algebra: Algebra,
        function: JuliaFunction,
        iterations: usize,
        precision: f64,
        slice: Q,
        slice_dist: f64,
    ) -> JuliaFractal {
        let (r, exit_value) = match algebra {
            Algebra::Quaternion => {
                let mut r = 1.0 + (c[0] * c[0] + c[1] * c[1] + c[2] * c[2] + c[3] * c[3]).sqrt();
                r += TOLERANCE;
                if r > 2.0 {
                    r = 2.0;
                }
                (r, r * r + TOLERANCE)
            }
            Algebra::Hypercomplex => (4.0, 16.0),
        };
        JuliaFractal {
            c,
            algebra,
            function,
            iterations: iterations.max(1),
            precision,
            slice,
            slice_dist,
            exit_value,
            radius2: r * r,
            transform: None,
            inverted: false,
        }
    }

    /// The radius of the bounding sphere.
    fn radius(&self) -> f64 {
        self.radius2.sqrt()
    }

    /// The 4-D point of the slice over own-space point `(x, y, z)`.
    fn lift(&self, x: f64, y: f64, z: f64) -> Q {
        let s = &self.slice;
        let w = (self.slice_dist - s[0] * x - s[1] * y - s[2] * z) / s[3];
        [x, y, z, w]
    }

    /// The squared magnitude the escape test compares, as each variant writes it.
    #[inline]
    fn norm(&self, [x, y, z, w]: Q) -> f64 {
        match (self.algebra, self.function) {
            (Algebra::Quaternion, _) => {
                let d = y * y + z * z + w * w;
                d + x * x
            }
            (Algebra::Hypercomplex, JuliaFunction::Sqr) => {
                let yz = y * y + z * z;
                let xw = x * x + w * w;
                xw + yz
            }
            _ => x * x + y * y + z * z + w * w,
        }
    }

    /// One step `q → f(q) + c`; `last` is the previous step's `f(q)`, which a
    /// reciprocal that does not exist leaves in place.
    #[inline]
    fn advance(&self, q: Q, last: &mut Q) -> Q {
        let [x, y, z, w] = q;
        let c = &self.c;
        match (self.algebra, self.function) {
            (Algebra::Quaternion, JuliaFunction::Cube) => {
                let d = y * y + z * z + w * w;
                let x2 = x * x;
                let tmp = 3.0 * x2 - d;
                [
                    x * (x2 - 3.0 * d) + c[0],
                    y * tmp + c[1],
                    z * tmp + c[2],
                    w * tmp + c[3],
                ]
            }
            (Algebra::Quaternion, _) => {
                let d = y * y + z * z + w * w;
                let x2 = x * x;
                let x = 2.0 * x;
                [x2 - d + c[0], x * y + c[1], x * z + c[2], x * w + c[3]]
            }
            (Algebra::Hypercomplex, JuliaFunction::Sqr) => {
                let yz = y * y + z * z;
                let xw = x * x + w * w;
                [
                    xw - yz + c[0],
                    2.0 * (x * y - z * w) + c[1],
                    2.0 * (x * z - w * y) + c[2],
                    2.0 * (x * w + y * z) + c[3],
                ]
            }
            (Algebra::Hypercomplex, f) => {
                let r = match f {
                    JuliaFunction::Cube => hsqr(q),
                    JuliaFunction::Reciprocal => hreciprocal(q).unwrap_or(*last),
                    JuliaFunction::Complex(f) => hfunc(f, q),
                    JuliaFunction::Sqr => unreachable!("handled above"),
                };
                *last = r;
                [r[0] + c[0], r[1] + c[1], r[2] + c[2], r[3] + c[3]]
            }
        }
    }

    /// Runs `f` with the thread's orbit buffer, long enough for this fractal.
    fn with_orbit<R>(&self, f: impl FnOnce(&mut [Q]) -> R) -> R {
        ORBIT.with(|o| {
            let mut o = o.borrow_mut();
            if o.len() < self.iterations + 1 {
                o.resize(self.iterations + 1, [0.0; 4]);
            }
            f(&mut o[..self.iterations + 1])
        })
    }

    /// Whether own-space point `p` stays bounded (POV-Ray's `Iteration_*`), its orbit in
    /// `orbit`. The hypercomplex function variants start from `<x, y, y>`, as POV-Ray's
    /// `Iteration_HCompl_Func` does.
    fn iterate(&self, p: DVec3, orbit: &mut [Q]) -> bool {
        let z = match (self.algebra, self.function) {
            (Algebra::Hypercomplex, JuliaFunction::Complex(_)) => p.y,
            _ => p.z,
        };
        let mut q = self.lift(p.x, p.y, z);
        orbit[0] = q;
        let mut last = [0.0; 4];
        for slot in orbit.iter_mut().skip(1) {
            if self.norm(q) > self.exit_value {
                return false;
            }
            q = self.advance(q, &mut last);
            *slot = q;
        }
        true
    }

    /// Whether own-space point `p` stays bounded, and how far the march may step from
    /// it along unit direction `dir` (POV-Ray's `D_Iteration_*`).
    fn d_iterate(&self, p: DVec3, dir: DVec3, orbit: &mut [Q]) -> (bool, f64) {
        let mut q = self.lift(p.x, p.y, p.z);
        orbit[0] = q;
        let mut last = [0.0; 4];
        for i in 1..=self.iterations {
            let norm = self.norm(q);
            if norm > self.exit_value {
                return (false, self.escape_step(i, norm, dir, orbit));
            }
            q = self.advance(q, &mut last);
            orbit[i] = q;
        }
        (true, self.precision)
    }

    /// The distance estimate of a point whose orbit escaped at step `i` with squared
    /// magnitude `norm`.
    fn escape_step(&self, i: usize, norm: f64, dir: DVec3, orbit: &[Q]) -> f64 {
        match self.algebra {
            Algebra::Quaternion => {
                // The product of the orbit's points, as `D_Iteration_Julia` and
                // `D_Iteration_z3` write it.
                let cube = self.function == JuliaFunction::Cube;
                let [mut x, mut y, mut z, mut w] = orbit[0];
                let base = if cube { 3.0 } else { 2.0 };
                let mut pow = 1.0 / base;
                for s in &orbit[1..i] {
                    let (xx, yy, zz, ww);
                    if cube {
                        xx = x * s[0] - y * s[1] - z * s[2] - w * s[3];
                        yy = x * s[1] + y * s[0] - z * s[3] + w * s[2];
                        zz = x * s[2] + y * s[3] + z * s[0] - w * s[1];
                        ww = x * s[3] - y * s[2] + z * s[1] + w * s[0];
                    } else {
                        xx = x * s[0] - y * s[1] - z * s[2] - w * s[3];
                        yy = x * s[1] + y * s[0] + w * s[2] - z * s[3];
                        zz = x * s[2] + z * s[0] + y * s[3] - w * s[1];
                        ww = x * s[3] + w * s[0] + z * s[1] - y * s[2];
                    }
                    (x, y, z, w) = (xx, yy, zz, ww);
                    pow /= base;
                }
                pow * (norm / (x * x + y * y + z * z + w * w)).sqrt() * norm.ln()
            }
            Algebra::Hypercomplex => {
                let n = self.orbit_normal(i - 1, orbit);
                let step = n.dot(dir);
                if step < -H_TOLERANCE {
                    let step = -2.0 * step;
                    if norm > self.precision * step && norm < 30.0 * self.precision * step {
                        return norm / step;
                    }
                }
                self.precision
            }
        }
    }

    /// The unnormalised own-space normal from the orbit's first `n_max + 1` points
    /// (POV-Ray's `Normal_Calc_*`).
    fn orbit_normal(&self, n_max: usize, orbit: &[Q]) -> DVec3 {
        match (self.algebra, self.function) {
            (Algebra::Quaternion, f) => {
                let cube = f == JuliaFunction::Cube;
                let mut n = [
                    [1.0, 0.0, 0.0, 0.0],
                    [0.0, 1.0, 0.0, 0.0],
                    [0.0, 0.0, 1.0, 0.0],
                ];
                let [mut x, mut y, mut z, mut w] = orbit[0];
                for s in &orbit[1..=n_max] {
                    if cube {
                        let tmp = y * y + z * z + w * w;
                        let x2 = x * x;
                        let x3 = x2 - tmp;
                        let x4 = 3.0 * x2 - tmp;
                        for r in &mut n {
                            let dtmp = 2.0 * (r[1] * y + r[2] * z + r[3] * w);
                            let dtmp2 = 6.0 * x * r[0] - dtmp;
                            r[0] = (r[0] * x3 - x * dtmp) * 3.0;
                            r[1] = r[1] * x4 + y * dtmp2;
                            r[2] = r[2] * x4 + z * dtmp2;
                            r[3] = r[3] * x4 + w * dtmp2;
                        }
                    } else {
                        for r in &mut n {
                            let tmp = r[0] * x - r[1] * y - r[2] * z - r[3] * w;
                            r[1] = r[0] * y + x * r[1];
                            r[2] = r[0] * z + x * r[2];
                            r[3] = r[0] * w + x * r[3];
                            r[0] = tmp;
                        }
                    }
                    [x, y, z, w] = *s;
                }
                let row = |r: &[f64; 4]| r[0] * x + r[1] * y + r[2] * z + r[3] * w;
                DVec3::new(row(&n[0]), row(&n[1]), row(&n[2]))
            }
            (Algebra::Hypercomplex, f) => {
                let mut p = orbit[0];
                let mut pow = 2.0;
                for s in orbit.iter().take(n_max.max(1)).skip(1) {
                    p = match f {
                        JuliaFunction::Sqr => {
                            pow *= 2.0;
                            hmul(*s, p)
                        }
                        JuliaFunction::Cube => hmul(*s, p),
                        JuliaFunction::Reciprocal => {
                            // A reciprocal that does not exist leaves POV-Ray's
                            // temporaries as they were: the running product.
                            let r = hreciprocal(*s).unwrap_or(p);
                            let [a, b, c, d] = hsqr(r);
                            hmul(p, [-a, -b, -c, -d])
                        }
                        JuliaFunction::Complex(g) => hmul(hfunc(g, *s), p),
                    };
                }
                let mut last = orbit[n_max];
                if f == JuliaFunction::Sqr {
                    last = last.map(|v| v * pow);
                }
                hnormal(p, last)
            }
        }
    }

    /// The march along the own-space ray `origin + t·dir` (`dir` a unit vector) through
    /// the bounding sphere: steps by the distance estimate (at least the precision)
    /// until the inside test changes, then halves the last step down to the tolerance
    /// (POV-Ray `Fractal::All_Intersections`). Calls `hit` with each own-space distance,
    /// point and unnormalised normal, stopping after the first when `first_only`
    /// (POV-Ray reports only the first hit of a fractal that is not in a CSG).
    fn march(
        &self,
        origin: DVec3,
        dir: DVec3,
        first_only: bool,
        hit: &mut dyn FnMut(f64, DVec3, DVec3),
    ) {
        // The bounding sphere (POV-Ray `Sphere::Intersect` about the origin).
        let oc = -origin;
        let oc2 = oc.dot(oc);
        let tca = oc.dot(dir);
        if oc2 >= self.radius2 && tca < EPSILON {
            return;
        }
        let h2 = self.radius2 - oc2 + tca * tca;
        if h2 <= EPSILON {
            return;
        }
        let h = h2.sqrt();
        let mut depth = tca - h;
        let depth_max = tca + h;
        if depth_max < TOLERANCE {
            return;
        }
        if depth < TOLERANCE {
            depth = TOLERANCE;
        }
        self.with_orbit(|orbit| {
            // What a ray reads of the buffer beyond what its own march wrote is cleared,
            // so that it does not depend on the rays the thread traced before.
            orbit.fill([0.0; 4]);
            let mut next_point = dir * depth + origin;
            let (mut current, mut dist) = self.d_iterate(next_point, dir, orbit);
            if current {
                next_point += (2.0 * TOLERANCE) * dir;
                depth += 2.0 * TOLERANCE;
                if depth > depth_max {
                    return;
                }
                (current, dist) = self.d_iterate(next_point, dir, orbit);
            }
            let mut last = false;
            let mut dist_next;
            let mut next;
            while depth < depth_max {
                let mut point;
                loop {
                    if dist < self.precision {
                        dist = self.precision;
                    }
                    depth += dist;
                    if depth > depth_max {
                        return;
                    }
                    point = next_point;
                    next_point += dist * dir;
                    (next, dist_next) = self.d_iterate(next_point, dir, orbit);
                    if next != current {
                        depth -= dist;
                        break;
                    }
                    dist = dist_next;
                }
                while dist > TOLERANCE {
                    dist *= 0.5;
                    let mid = point + dist * dir;
                    last = self.iterate(mid, orbit);
                    if last == current {
                        point = mid;
                        depth += dist;
                        if depth > depth_max {
                            return;
                        }
                    }
                }
                // The orbit the normal is read from: that of the surface point, or the
                // one the halving left when it ended on the point (POV-Ray keeps one
                // orbit buffer per thread, and reads whatever it holds).
                if !current {
                    point += dist * dir;
                    depth += dist;
                    self.iterate(point, orbit);
                } else if last != current {
                    self.iterate(point, orbit);
                }
                let n = self.orbit_normal(self.iterations, orbit);
                hit(depth, point, n);
                if first_only {
                    return;
                }
                dist = dist_next;
                current = next;
            }
        });
    }

    /// The unit world normal of own-space normal `n`.
    fn world_normal(&self, n: DVec3) -> DVec3 {
        let n = match &self.transform {
            Some(t) => t.normal(n),
            None => n,
        };
        n.normalize()
    }

    /// Records the hit at own-space point `q` with own-space normal `n` for
    /// [`Geometry::normal`]; returns the part number that finds it again.
    fn keep_normal(&self, q: DVec3, n: DVec3) -> u32 {
        let p = self.transform.as_ref().map_or(q, |t| t.point(q));
        let n = self.world_normal(n);
        HITS.with(|h| h.borrow_mut().push(p, n))
    }

    /// The ray in own space with a unit direction, and the factor from own-space to
    /// world distances; `None` for a direction that vanishes.
    fn own_ray(&self, ray: &Ray) -> Option<(DVec3, DVec3, f64)> {
        let Some(t) = &self.transform else {
            return Some((ray.origin, ray.direction, 1.0));
        };
        let mut d = t.inverse_vector(ray.direction);
        let l2 = d.dot(d);
        if l2 == 0.0 {
            return None;
        }
        let mut len = l2;
        if len != 1.0 {
            len = 1.0 / len.sqrt();
            d *= len;
        } else {
            len = 1.0;
        }
        Some((t.inverse_point(ray.origin), d, len))
    }
}

impl Geometry for JuliaFractal {
    /// Every surface crossing along the ray, as a fractal inside a CSG reports them.
    fn intersections(&self, ray: &Ray, hit: &mut dyn FnMut(f64, u32)) {
        let Some((o, d, len)) = self.own_ray(ray) else {
            return;
        };
        self.march(o, d, false, &mut |t, q, n| {
            hit(t * len, self.keep_normal(q, n))
        });
    }

    /// The first crossing only, kept when it lies in `(t_min, limit)`, as POV-Ray
    /// reports one hit for a fractal on its own.
    fn nearest(&self, ray: &Ray, t_min: f64, limit: f64) -> Option<(f64, u32)> {
        let (o, d, len) = self.own_ray(ray)?;
        let mut best = None;
        self.march(o, d, true, &mut |t, q, n| best = Some((t * len, q, n)));
        let (t, q, n) = best?;
        (t > t_min && t < limit).then(|| (t, self.keep_normal(q, n)))
    }

    /// The orbit stays bounded, turned round when inverted (POV-Ray `Fractal::Inside`).
    fn inside(&self, p: DVec3) -> bool {
        let q = self.transform.as_ref().map_or(p, |t| t.inverse_point(p));
        self.with_orbit(|orbit| self.iterate(q, orbit)) != self.inverted
    }

    /// The normal the march found with the hit (POV-Ray computes it there, from the
    /// orbit buffer as the march left it); recomputed from the point's own orbit when
    /// that record is gone.
    fn normal(&self, p: DVec3, sub: u32) -> DVec3 {
        if let Some(n) = HITS.with(|h| h.borrow().get(sub, p)) {
            return n;
        }
        let q = self.transform.as_ref().map_or(p, |t| t.inverse_point(p));
        let n = self.with_orbit(|orbit| {
            self.iterate(q, orbit);
            self.orbit_normal(self.iterations, orbit)
        });
        self.world_normal(n)
    }

    /// The bounding sphere's box, transformed (POV-Ray `Fractal::Compute_BBox`).
    fn bounds(&self) -> Option<Bounds> {
        let r = self.radius();
        let lo = DVec3::splat(-r);
        let hi = DVec3::splat(r);
        Some(match &self.transform {
            Some(t) => t.bounds(lo, hi),
            None => (lo, hi),
        })
    }

    /// Composes the transform; like POV-Ray's `Compute_BBox`, which every transform
    /// calls, it clears the inversion.
    fn transform(&mut self, t: &Transform, _: &TransformOp) {
        super::compose(&mut self.transform, t);
        self.inverted = false;
    }

    /// `inverse` turns the inside test round (POV-Ray `Fractal::Invert`).
    fn invert(&mut self) -> bool {
        self.inverted = !self.inverted;
        true
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn quaternion(c: Q) -> JuliaFractal {
        JuliaFractal::new(
            c,
            Algebra::Quaternion,
            JuliaFunction::Sqr,
            20,
            1.0 / 20.0,
            [0.0, 0.0, 0.0, 1.0],
            0.0,
        )
    }

    #[test]
    fn a_zero_constant_is_the_unit_ball() {
        // q → q² keeps exactly the points of magnitude at most 1.
        let j = quaternion([0.0; 4]);
        assert!(j.inside(DVec3::new(0.5, 0.3, 0.2)));
        assert!(!j.inside(DVec3::new(0.8, 0.7, 0.2)));
        let r = Ray::new(DVec3::new(0.0, 0.0, -5.0), DVec3::Z);
        let (t, _) = j.nearest(&r, 1e-6, 1e9).expect("hit");
        assert!((t - 4.0).abs() < 1e-5, "{t}");
        let n = j.normal(r.at(t), 0);
        assert!(
            (n + DVec3::Z).length() < 1e-3 || (n - DVec3::Z).length() < 1e-3,
            "{n}"
        );
        let mut all = Vec::new();
        j.intersections(&r, &mut |t, _| all.push(t));
        assert_eq!(all.len(), 2, "{all:?}");
        // After a crossing POV-Ray's march goes on from the point beyond it while its
        // distance restarts from the crossing: the exit lies up to a step short.
        assert!(all[1] < 6.0 && all[1] > 6.0 - 0.05 - 1e-6, "{all:?}");
    }

    #[test]
    fn complex_functions_match_their_definitions() {
        let a = Cx { x: 0.3, y: -0.4 };
        let zero = Cx { x: 0.0, y: 0.0 };
        // exp(ln a) = a, sin(asin a) = a, tanh(atanh a) = a.
        let back = |f: ComplexFunction, g: ComplexFunction| {
            let r = f.eval(zero, g.eval(zero, a));
            (r.x - a.x).abs() < 1e-12 && (r.y - a.y).abs() < 1e-12
        };
        assert!(back(ComplexFunction::Exp, ComplexFunction::Ln));
        assert!(back(ComplexFunction::Sin, ComplexFunction::Asin));
        assert!(back(ComplexFunction::Cos, ComplexFunction::Acos));
        assert!(back(ComplexFunction::Tan, ComplexFunction::Atan));
        assert!(back(ComplexFunction::Sinh, ComplexFunction::Asinh));
        assert!(back(ComplexFunction::Cosh, ComplexFunction::Acosh));
        assert!(back(ComplexFunction::Tanh, ComplexFunction::Atanh));
        let p = ComplexFunction::Pwr(2.0, 0.0).eval(zero, a);
        let s = cmul(a, a);
        assert!((p.x - s.x).abs() < 1e-12 && (p.y - s.y).abs() < 1e-12);
    }
}
