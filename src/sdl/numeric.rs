//! Numeric values of POV-Ray expressions: a float, a 2- to 5-component vector or a colour,
//! and the arithmetic between them with POV-Ray's promotion rules.

use glam::DVec3;

use super::ast::ColourValue;

/// An evaluated expression: `n` meaningful components out of five.
///
/// A float has `n == 1` and its value repeated in every slot, which is how POV-Ray promotes
/// a float to a vector or colour (`sphere { 0, 1 }` has centre `<0,0,0>`; `color 0.5` is
/// `rgbft <0.5,0.5,0.5,0.5,0.5>`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Numeric {
    /// Number of components written (1 = float, 3 = vector, 5 = full colour).
    pub n: usize,
    /// Components; unused ones are 0 (or the float's value for `n == 1`).
    pub v: [f64; 5],
    /// Whether this value came from a colour (`rgb ...`, a declared colour).
    pub colour: bool,
}

/// Arithmetic operators of the expression grammar.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum BinOp {
    /// `+`
    Add,
    /// `-`
    Sub,
    /// `*`
    Mul,
    /// `/`
    Div,
}

impl Numeric {
    /// A float.
    pub fn float(x: f64) -> Self {
        Numeric {
            n: 1,
            v: [x; 5],
            colour: false,
        }
    }

    /// A 3-component vector.
    pub fn vector(v: DVec3) -> Self {
        Numeric {
            n: 3,
            v: [v.x, v.y, v.z, 0.0, 0.0],
            colour: false,
        }
    }

    /// A five-channel colour.
    pub fn from_colour(c: ColourValue) -> Self {
        Numeric {
            n: 5,
            v: c.0,
            colour: true,
        }
    }

    /// The vector reading: a float is promoted, a 2-vector gets z = 0.
    pub fn as_vector(&self) -> DVec3 {
        match self.n {
            1 => DVec3::splat(self.v[0]),
            2 => DVec3::new(self.v[0], self.v[1], 0.0),
            _ => DVec3::new(self.v[0], self.v[1], self.v[2]),
        }
    }

    /// The colour reading: a float sets all five channels, a vector sets red, green, blue
    /// (and a 4-vector filter as well).
    pub fn as_colour(&self) -> ColourValue {
        match self.n {
            1 => ColourValue([self.v[0]; 5]),
            _ => ColourValue(self.v),
        }
    }

    /// Applies `op` component-wise, promoting a float operand to the other's size.
    /// Returns `None` for a division by zero.
    pub fn binary(self, op: BinOp, rhs: Numeric) -> Option<Numeric> {
        let n = self.n.max(rhs.n);
        let mut out = [0.0; 5];
        for (i, slot) in out.iter_mut().enumerate() {
            let a = self.v[i];
            let b = rhs.v[i];
            *slot = match op {
                BinOp::Add => a + b,
                BinOp::Sub => a - b,
                BinOp::Mul => a * b,
                BinOp::Div => {
                    if i < n && b == 0.0 {
                        return None;
                    }
                    if b == 0.0 { 0.0 } else { a / b }
                }
            };
        }
        Some(Numeric {
            n,
            v: out,
            colour: self.colour || rhs.colour,
        })
    }

    /// Applies `f` to each component pair, promoting a float operand to the other's size
    /// (POV-Ray's `Promote_Express`).
    pub fn zip(self, rhs: Numeric, f: impl Fn(f64, f64) -> f64) -> Numeric {
        let n = self.n.max(rhs.n);
        let mut out = [0.0; 5];
        for (i, slot) in out.iter_mut().enumerate() {
            *slot = f(self.v[i], rhs.v[i]);
        }
        Numeric {
            n,
            v: out,
            colour: self.colour || rhs.colour,
        }
    }

    /// Applies `f` to each component.
    pub fn map(self, f: impl Fn(f64) -> f64) -> Numeric {
        Numeric {
            v: self.v.map(f),
            ..self
        }
    }

    /// Unary minus.
    pub fn negated(self) -> Numeric {
        Numeric {
            v: self.v.map(|x| -x),
            ..self
        }
    }

    /// A short name of the kind of value, for messages.
    pub fn kind_name(&self) -> &'static str {
        if self.colour {
            "a colour"
        } else {
            match self.n {
                1 => "a float",
                2 => "a 2-D vector",
                3 => "a vector",
                4 => "a 4-D vector",
                _ => "a 5-D vector",
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn float_promotes_to_vector() {
        let v = Numeric::vector(DVec3::new(1.0, 2.0, 3.0));
        let r = Numeric::float(2.0).binary(BinOp::Mul, v).unwrap();
        assert_eq!(r.n, 3);
        assert_eq!(r.as_vector(), DVec3::new(2.0, 4.0, 6.0));
        let r = v.binary(BinOp::Add, Numeric::float(1.0)).unwrap();
        assert_eq!(r.as_vector(), DVec3::new(2.0, 3.0, 4.0));
    }

    #[test]
    fn float_as_colour_fills_five_channels() {
        assert_eq!(Numeric::float(0.5).as_colour(), ColourValue([0.5; 5]));
    }

    #[test]
    fn division_by_zero_is_detected() {
        assert!(
            Numeric::float(1.0)
                .binary(BinOp::Div, Numeric::float(0.0))
                .is_none()
        );
    }
}
