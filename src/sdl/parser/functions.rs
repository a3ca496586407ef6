//! Built-in float and vector functions of expressions (POV-Ray's `Parse_Num_Factor`),
//! with POV-Ray's domain rules and its random number streams.

use crate::scene::random::pov_rand;
use glam::DVec3;

use super::expr::bool_f;
use super::*;

/// Every function name this module evaluates.
const FUNCTIONS: &[&str] = &[
    "abs",
    "acos",
    "acosh",
    "asc",
    "asin",
    "asinh",
    "atan",
    "atan2",
    "atanh",
    "bitwise_and",
    "bitwise_or",
    "bitwise_xor",
    "ceil",
    "cos",
    "cosh",
    "defined",
    "degrees",
    "dimension_size",
    "dimensions",
    "div",
    "exp",
    "file_exists",
    "floor",
    "inside",
    "int",
    "ln",
    "log",
    "max",
    "max_extent",
    "min",
    "min_extent",
    "mod",
    "pow",
    "radians",
    "rand",
    "seed",
    "select",
    "sin",
    "sinh",
    "sqr",
    "sqrt",
    "strcmp",
    "strlen",
    "tan",
    "tanh",
    "trace",
    "val",
    "vaxis_rotate",
    "vcross",
    "vdot",
    "vlength",
    "vnormalize",
    "vrotate",
    "vturbulence",
];

/// Whether `w` names a built-in function of expressions.
pub(super) fn is_function(w: &str) -> bool {
    FUNCTIONS.contains(&w)
}

/// A box corner as POV-Ray reports it: its bounding boxes are single precision, a lower
/// corner and lengths (`max_extent` adds them in single precision).
fn extent(bbox: Option<(DVec3, DVec3)>, upper: bool) -> DVec3 {
    // An infinite object's box spans POV-Ray's `±BOUND_HUGE / 2`.
    let (lo, hi) = bbox.unwrap_or((DVec3::splat(-1e10), DVec3::splat(1e10)));
    let low = lo.as_vec3();
    if !upper {
        return low.as_dvec3();
    }
    (low + (hi - lo).as_vec3()).as_dvec3()
}

impl<'a> Parser<'a> {
    /// `inside(O, P)`, `trace(O, A, D [, N])`, `min_extent(O)`, `max_extent(O)` after the
    /// `(` (POV-Ray `Parse_Inside`, `Parse_Trace`, the extents of the object's bounding
    /// box). `trace` casts a ray from `A` along the normalised `D` and returns the nearest
    /// hit at least `MIN_ISECT_DEPTH` away, or `<0, 0, 0>`; the vector identifier `N`
    /// receives the normal there (turned round on an inverted shape), or `<0, 0, 0>`.
    fn object_query(&mut self, name: &str) -> PResult<Numeric> {
        let id = self.next()?;
        let node = match id.kind {
            TokenKind::Ident(w) => match self.symbol_value(w) {
                Some(Value::Object(o)) => o,
                _ => return Err(self.expected(id, &format!("an object identifier in `{name}(…)`"))),
            },
            _ => return Err(self.expected(id, &format!("an object identifier in `{name}(…)`"))),
        };
        let key = std::sync::Arc::as_ptr(&node);
        let object = match self.queried.get(&key) {
            Some((_, o)) => o.clone(),
            None => {
                let o =
                    std::rc::Rc::new(crate::scene::build::object_geometry(&node, self.sources)?);
                self.queried.insert(key, (node, o.clone()));
                o
            }
        };
        Ok(match name {
            "min_extent" | "max_extent" => {
                Numeric::vector(extent(object.bbox, name == "max_extent"))
            }
            "inside" => {
                self.eat_punct(',')?;
                let p = self.parse_vector()?;
                Numeric::float(bool_f(object.inside(p)))
            }
            _ => {
                self.eat_punct(',')?;
                let origin = self.parse_vector()?;
                self.eat_punct(',')?;
                let at = self.peek()?.span;
                let d = self.parse_vector()?;
                if d.length() == 0.0 {
                    return Err(self.error(
                        at.to(self.last_span),
                        "the direction of `trace` is zero",
                        "zero direction",
                    ));
                }
                let ray = crate::scene::geometry::Ray::new(origin, d.normalize());
                let hit =
                    object.nearest(&ray, crate::scene::geometry::MIN_ISECT_DEPTH, f64::INFINITY);
                let (point, normal) = match hit {
                    Some(h) => {
                        let n = h.object.normal(h.point, h.sub);
                        let n = if h.object.flags.inverted { -n } else { n };
                        (h.point, n)
                    }
                    None => (DVec3::ZERO, DVec3::ZERO),
                };
                if self.eat_punct(',')? {
                    let t = self.raw()?;
                    let TokenKind::Ident(w) = t.kind else {
                        return Err(
                            self.expected(t, "a vector identifier for the normal in `trace`")
                        );
                    };
                    let Some(cell) = self.symbols.lookup(w).cloned() else {
                        return Err(self.error(
                            t.span,
                            format!("`{w}` is not declared: `trace` stores the normal in a declared identifier"),
                            "undeclared",
                        ));
                    };
                    cell.borrow_mut().value = Value::Num(Numeric::vector(normal));
                }
                Numeric::vector(point)
            }
        })
    }

    /// A built-in function call whose name `t` was read, or `None` when `name` is not one.
    pub(super) fn parse_function(&mut self, name: &str, t: Token<'a>) -> PResult<Option<Numeric>> {
        if !is_function(name) {
            return Ok(None);
        }
        self.expect_punct_with('(', || format!("after `{name}`"))?;
        let v = match name {
            "strlen" | "asc" | "val" | "file_exists" => {
                let s = self.parse_string()?;
                Numeric::float(match name {
                    "strlen" => s.chars().count() as f64,
                    "asc" => s.chars().next().map_or(0.0, |c| c as u32 as f64),
                    "val" => atof(&s),
                    _ => bool_f(self.file_exists(&s)),
                })
            }
            "strcmp" => {
                let a = self.parse_string()?;
                self.eat_punct(',')?;
                let b = self.parse_string()?;
                Numeric::float(match a.cmp(&b) {
                    std::cmp::Ordering::Less => -1.0,
                    std::cmp::Ordering::Equal => 0.0,
                    std::cmp::Ordering::Greater => 1.0,
                })
            }
            "defined" => {
                let id = self.raw()?;
                let TokenKind::Ident(w) = id.kind else {
                    return Err(self.expected(id, "an identifier in `defined(…)`"));
                };
                Numeric::float(bool_f(self.symbols.contains(w)))
            }
            "dimensions" | "dimension_size" => {
                let id = self.next()?;
                let a = match id.kind {
                    TokenKind::Ident(w) => match self.symbol_value(w) {
                        Some(Value::Array(a)) => a,
                        _ => return Err(self.expected(id, "an array identifier")),
                    },
                    _ => return Err(self.expected(id, "an array identifier")),
                };
                if name == "dimensions" {
                    Numeric::float(a.dims.len() as f64)
                } else {
                    self.eat_punct(',')?;
                    let at = self.peek()?.span;
                    let d = self.parse_float()? as i64;
                    if d < 1 || d as usize > a.dims.len() {
                        return Err(self.error(
                            at.to(self.last_span),
                            format!("the array has {} dimension(s), {d} asked", a.dims.len()),
                            "no such dimension",
                        ));
                    }
                    Numeric::float(a.dims[d as usize - 1] as f64)
                }
            }
            "inside" | "trace" | "min_extent" | "max_extent" => self.object_query(name)?,
            _ => {
                let mut args = vec![self.parse_full_expr()?];
                while self.eat_punct(',')? {
                    args.push(self.parse_full_expr()?);
                }
                self.expect_punct_with(')', || format!("to close `{name}(`"))?;
                let span = t.span.to(self.last_span);
                return self.apply(name, &args, span).map(Some);
            }
        };
        self.expect_punct_with(')', || format!("to close `{name}(`"))?;
        Ok(Some(v))
    }

    fn apply(&mut self, name: &str, args: &[Numeric], span: Span) -> PResult<Numeric> {
        let (min_args, max_args) = match name {
            "atan2" | "pow" | "mod" | "div" | "vdot" | "vcross" | "vrotate" => (2, 2),
            "vturbulence" => (4, 4),
            "vaxis_rotate" => (3, 3),
            "min" | "max" => (1, usize::MAX),
            "bitwise_and" | "bitwise_or" | "bitwise_xor" => (1, usize::MAX),
            "select" => (3, 4),
            _ => (1, 1),
        };
        if args.len() < min_args || args.len() > max_args {
            let wanted = if min_args == max_args {
                format!("{min_args}")
            } else if max_args == usize::MAX {
                format!("at least {min_args}")
            } else {
                format!("{min_args} or {max_args}")
            };
            return Err(self.error(
                span,
                format!("`{name}` takes {wanted} argument(s), {} given", args.len()),
                "wrong number of arguments",
            ));
        }
        let vector_args = matches!(
            name,
            "vlength"
                | "vnormalize"
                | "vdot"
                | "vcross"
                | "vrotate"
                | "vaxis_rotate"
                | "vturbulence"
        );
        for (i, a) in args.iter().enumerate() {
            let vector_here = vector_args
                && !(name == "vaxis_rotate" && i == 2)
                && !(name == "vturbulence" && i < 3);
            if !vector_here && a.n != 1 {
                return Err(self.error(
                    span,
                    format!("`{name}` expects float arguments, found {}", a.kind_name()),
                    "expected a float",
                ));
            }
        }
        let f = |i: usize| args[i].v[0];
        let vecs = |i: usize| args[i].as_vector();
        let domain = |ok: bool, what: &str| -> PResult<()> {
            if ok {
                Ok(())
            } else {
                Err(self.error(span, format!("domain error: {what}"), "out of domain"))
            }
        };
        Ok(Numeric::float(match name {
            "abs" => f(0).abs(),
            "sqrt" => {
                domain(f(0) >= 0.0, "sqrt of a negative number")?;
                f(0).sqrt()
            }
            "sqr" => f(0) * f(0),
            "sin" => f(0).sin(),
            "cos" => f(0).cos(),
            "tan" => f(0).tan(),
            // POV-Ray clamps the arguments of asin and acos to [-1, 1] (with a warning).
            "asin" => f(0).clamp(-1.0, 1.0).asin(),
            "acos" => f(0).clamp(-1.0, 1.0).acos(),
            "atan" => f(0).atan(),
            "sinh" => f(0).sinh(),
            "cosh" => f(0).cosh(),
            "tanh" => f(0).tanh(),
            "asinh" => f(0).asinh(),
            "acosh" => f(0).acosh(),
            "atanh" => f(0).atanh(),
            "exp" => f(0).exp(),
            "log" => {
                domain(f(0) > 0.0, "log of a number that is not positive")?;
                f(0).log10()
            }
            "ln" => {
                domain(f(0) > 0.0, "ln of a number that is not positive")?;
                f(0).ln()
            }
            "floor" => f(0).floor(),
            "ceil" => f(0).ceil(),
            // C's (int) cast.
            "int" => c_int(f(0)) as f64,
            "radians" => f(0) * std::f64::consts::PI / 180.0,
            "degrees" => f(0) * 180.0 / std::f64::consts::PI,
            "atan2" => f(0).atan2(f(1)),
            "pow" => f(0).powf(f(1)),
            "mod" => f(0) % f(1),
            "div" => {
                domain(f(1) != 0.0, "division by zero in div")?;
                c_int(f(0) / f(1)) as f64
            }
            "min" => args.iter().map(|a| a.v[0]).fold(f64::INFINITY, f64::min),
            "max" => args
                .iter()
                .map(|a| a.v[0])
                .fold(f64::NEG_INFINITY, f64::max),
            "bitwise_and" => args.iter().map(|a| c_int(a.v[0])).fold(-1, |x, y| x & y) as f64,
            "bitwise_or" => args.iter().map(|a| c_int(a.v[0])).fold(0, |x, y| x | y) as f64,
            "bitwise_xor" => args.iter().map(|a| c_int(a.v[0])).fold(0, |x, y| x ^ y) as f64,
            "select" => {
                if f(0) < 0.0 {
                    f(1)
                } else if args.len() == 3 || f(0) == 0.0 {
                    f(2)
                } else {
                    f(3)
                }
            }
            "seed" => {
                self.rand_streams.push(c_int(f(0)) as u32);
                (self.rand_streams.len() - 1) as f64
            }
            "rand" => {
                let i = c_int(f(0));
                if i < 0 || i as usize >= self.rand_streams.len() {
                    return Err(self.error(
                        span,
                        format!("illegal random number generator {i} (make one with `seed(…)`)"),
                        "no such stream",
                    ));
                }
                pov_rand(&mut self.rand_streams[i as usize])
            }
            "vlength" => vecs(0).length(),
            "vdot" => vecs(0).dot(vecs(1)),
            "vnormalize" => {
                let v = vecs(0);
                let l = v.length();
                return Ok(Numeric::vector(if l == 0.0 { v } else { v / l }));
            }
            "vcross" => return Ok(Numeric::vector(vecs(0).cross(vecs(1)))),
            "vrotate" => {
                let t = crate::scene::transform::Transform::from_op(&TransformOp::Rotate(vecs(1)));
                return Ok(Numeric::vector(t.vector(vecs(0))));
            }
            "vaxis_rotate" => return Ok(Numeric::vector(axis_rotate(vecs(0), vecs(1), f(2)))),
            "vturbulence" => {
                // POV-Ray's DTurbulence; lambda and omega are stored in single precision
                // and octaves clamped to 1..=10, as its parser does.
                let t = crate::scene::noise::Turbulence {
                    amount: DVec3::ONE,
                    octaves: (c_int(f(2)).clamp(1, 10)) as u32,
                    omega: f(1) as f32 as f64,
                    lambda: f(0) as f32 as f64,
                };
                return Ok(Numeric::vector(t.dturb(vecs(3))));
            }
            _ => unreachable!("FUNCTIONS lists every name"),
        }))
    }

    /// Whether `file_exists("name")` holds: the file is found as an include file would be
    /// (without adding `.inc`).
    fn file_exists(&self, name: &str) -> bool {
        let readable = |p: &std::path::Path| {
            p.is_file()
                && self
                    .ctx
                    .file_access
                    .check(p, crate::file_access::Access::Read)
                    .is_ok()
        };
        let p = std::path::Path::new(name);
        if p.is_absolute() {
            return readable(p);
        }
        self.data_file_dirs()
            .iter()
            .any(|d| readable(&d.join(name)))
    }
}

/// C's conversion of a double to `int`: toward zero, saturating.
fn c_int(x: f64) -> i32 {
    x as i32
}

/// C's `atof`: the longest prefix that reads as a number, 0 when there is none.
fn atof(s: &str) -> f64 {
    let s = s.trim_start();
    let b = s.as_bytes();
    let mut end = 0;
    let mut best = 0.0;
    while end < b.len() {
        end += 1;
        if let Ok(v) = s[..end].parse::<f64>() {
            best = v;
        } else if !matches!(b[end - 1], b'+' | b'-' | b'.' | b'e' | b'E' | b'0'..=b'9') {
            break;
        }
    }
    best
}

/// `vaxis_rotate(V, Axis, Degrees)`: POV-Ray's `Compute_Axis_Rotation_Transform`, the
/// rotation about the normalised axis by the angle, left-handed as all of POV-Ray's.
fn axis_rotate(v: DVec3, axis: DVec3, degrees: f64) -> DVec3 {
    let a = axis.normalize_or_zero();
    let angle = degrees.to_radians();
    let (s, c) = angle.sin_cos();
    let t = 1.0 - c;
    // The matrix POV-Ray builds (row vectors, p' = p · M).
    let m = [
        [
            a.x * a.x + c * (1.0 - a.x * a.x),
            a.x * a.y * t + a.z * s,
            a.x * a.z * t - a.y * s,
        ],
        [
            a.x * a.y * t - a.z * s,
            a.y * a.y + c * (1.0 - a.y * a.y),
            a.y * a.z * t + a.x * s,
        ],
        [
            a.x * a.z * t + a.y * s,
            a.y * a.z * t - a.x * s,
            a.z * a.z + c * (1.0 - a.z * a.z),
        ],
    ];
    DVec3::new(
        v.x * m[0][0] + v.y * m[1][0] + v.z * m[2][0],
        v.x * m[0][1] + v.y * m[1][1] + v.z * m[2][1],
        v.x * m[0][2] + v.y * m[1][2] + v.z * m[2][2],
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn atof_reads_a_prefix() {
        assert_eq!(atof("3.5abc"), 3.5);
        assert_eq!(atof("  -2e2"), -200.0);
        assert_eq!(atof("x"), 0.0);
    }

    #[test]
    fn axis_rotation_matches_rotate_about_y() {
        let r = axis_rotate(DVec3::X, DVec3::Y, 90.0);
        let t = crate::scene::transform::Transform::from_op(&TransformOp::Rotate(DVec3::new(
            0.0, 90.0, 0.0,
        )));
        assert!((r - t.vector(DVec3::X)).length() < 1e-12);
    }
}
