//! Affine transforms with POV-Ray's conventions: `scale`, `rotate`, `translate` compose in
//! the order written, rotations are x then y then z in degrees (left-handed rule), and every
//! transform keeps its inverse.
//!
//! POV-Ray multiplies row vectors (`p' = p·M`); glam multiplies column vectors, so the
//! matrices here are the transposes of POV-Ray's and "A then B" is `B * A`.

use glam::{DMat4, DVec3};

use crate::sdl::ast::TransformOp;

/// A transform and its inverse.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Transform {
    /// Object → world.
    pub matrix: DMat4,
    /// World → object.
    pub inverse: DMat4,
}

impl Default for Transform {
    fn default() -> Self {
        Transform::IDENTITY
    }
}

/// The glam matrix of POV-Ray's 12 `matrix` values: row `i` of POV-Ray's 4×3 matrix is
/// column `i` here.
pub fn matrix_of(m: &[f64; 12]) -> DMat4 {
    DMat4::from_cols_array(&[
        m[0], m[1], m[2], 0.0, m[3], m[4], m[5], 0.0, m[6], m[7], m[8], 0.0, m[9], m[10], m[11],
        1.0,
    ])
}

impl Transform {
    /// The transform that changes nothing.
    pub const IDENTITY: Transform = Transform {
        matrix: DMat4::IDENTITY,
        inverse: DMat4::IDENTITY,
    };

    /// The matrix of one POV-Ray transform statement.
    pub fn from_op(op: &TransformOp) -> Transform {
        match *op {
            TransformOp::Scale(s) => Transform {
                matrix: DMat4::from_scale(s),
                inverse: DMat4::from_scale(DVec3::ONE / s),
            },
            TransformOp::Translate(t) => Transform {
                matrix: DMat4::from_translation(t),
                inverse: DMat4::from_translation(-t),
            },
            TransformOp::Matrix(m) => {
                let matrix = matrix_of(&m);
                Transform {
                    matrix,
                    inverse: matrix.inverse(),
                }
            }
            TransformOp::Rotate(r) => {
                // Degrees → radians as POV-Ray: multiply by pi/180. Row-vector rotation
                // about X: y' = y cos a − z sin a, z' = y sin a + z cos a (likewise Y, Z),
                // which is glam's column-vector rotation by +a.
                let rad = r * (std::f64::consts::PI / 180.0);
                let m = DMat4::from_rotation_z(rad.z)
                    * DMat4::from_rotation_y(rad.y)
                    * DMat4::from_rotation_x(rad.x);
                Transform {
                    matrix: m,
                    // The inverse of a rotation is its transpose.
                    inverse: m.transpose(),
                }
            }
        }
    }

    /// POV-Ray's 12 matrix values of this transform (`matrix <…>` order).
    pub fn to_pov_values(&self) -> [f64; 12] {
        let c = self.matrix.to_cols_array();
        [
            c[0], c[1], c[2], c[4], c[5], c[6], c[8], c[9], c[10], c[12], c[13], c[14],
        ]
    }

    /// `self` followed by `next`.
    pub fn then(&self, next: &Transform) -> Transform {
        Transform {
            matrix: next.matrix * self.matrix,
            inverse: self.inverse * next.inverse,
        }
    }

    /// Maps a point from object to world space.
    pub fn point(&self, p: DVec3) -> DVec3 {
        self.matrix.transform_point3(p)
    }

    /// Maps a direction from object to world space (no translation).
    pub fn vector(&self, v: DVec3) -> DVec3 {
        self.matrix.transform_vector3(v)
    }

    /// Maps a point from world to object space.
    pub fn inverse_point(&self, p: DVec3) -> DVec3 {
        self.inverse.transform_point3(p)
    }

    /// Maps a direction from world to object space.
    pub fn inverse_vector(&self, v: DVec3) -> DVec3 {
        self.inverse.transform_vector3(v)
    }

    /// World bounds of the object-space box `min..max` under this transform: the box
    /// around its eight transformed corners.
    pub fn bounds(&self, min: DVec3, max: DVec3) -> (DVec3, DVec3) {
        let mut lo = DVec3::splat(f64::INFINITY);
        let mut hi = DVec3::splat(f64::NEG_INFINITY);
        for i in 0..8 {
            let c = DVec3::new(
                if i & 1 == 0 { min.x } else { max.x },
                if i & 2 == 0 { min.y } else { max.y },
                if i & 4 == 0 { min.z } else { max.z },
            );
            let w = self.point(c);
            lo = lo.min(w);
            hi = hi.max(w);
        }
        (lo, hi)
    }

    /// Maps an object-space normal to world space with the inverse transpose
    /// (`n'_i = Σ_j n_j · Minv[i][j]` in POV-Ray's row form); not normalised.
    pub fn normal(&self, n: DVec3) -> DVec3 {
        self.inverse.transpose().transform_vector3(n)
    }
}

/// The transform that takes POV-Ray's canonical cone, cylinder or disc (unit radius
/// about the z axis, `0 ≤ z ≤ 1`) to one of `radius` and `length` along the unit vector
/// `up` from `origin` (POV-Ray `Compute_Coordinate_Transform`): scale by
/// `<radius, radius, length>`, rotate by `acos(up.z)` about `<−up.y, up.x, 0>` (about x
/// when `up` is within ε of the z axis, `up.z` then taken as ±1), translate to `origin`.
pub fn coordinate_transform(origin: DVec3, up: DVec3, radius: f64, length: f64) -> Transform {
    let scale = Transform::from_op(&TransformOp::Scale(DVec3::new(radius, radius, length)));
    let mut up = up;
    let axis = if up.z.abs() > 1.0 - crate::scene::geometry::EPSILON {
        up.z = if up.z < 0.0 { -1.0 } else { 1.0 };
        DVec3::X
    } else {
        DVec3::new(-up.y, up.x, 0.0)
    };
    scale
        .then(&axis_rotation(axis, up.z.acos()))
        .then(&Transform::from_op(&TransformOp::Translate(origin)))
}

/// Rotation by `angle` radians about `axis` (POV-Ray `Compute_Axis_Rotation_Transform`,
/// whose rows are the columns here); the inverse is the transpose.
pub fn axis_rotation(axis: DVec3, angle: f64) -> Transform {
    let v = axis.normalize();
    let (s, c) = (angle.sin(), angle.cos());
    let row0 = glam::DVec4::new(
        v.x * v.x + c * (1.0 - v.x * v.x),
        v.x * v.y * (1.0 - c) + v.z * s,
        v.x * v.z * (1.0 - c) - v.y * s,
        0.0,
    );
    let row1 = glam::DVec4::new(
        v.x * v.y * (1.0 - c) - v.z * s,
        v.y * v.y + c * (1.0 - v.y * v.y),
        v.y * v.z * (1.0 - c) + v.x * s,
        0.0,
    );
    let row2 = glam::DVec4::new(
        v.x * v.z * (1.0 - c) + v.y * s,
        v.y * v.z * (1.0 - c) - v.x * s,
        v.z * v.z + c * (1.0 - v.z * v.z),
        0.0,
    );
    let matrix = DMat4::from_cols(row0, row1, row2, glam::DVec4::W);
    Transform {
        matrix,
        inverse: matrix.transpose(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn close(a: DVec3, b: DVec3) -> bool {
        (a - b).length() < 1e-12
    }

    #[test]
    fn rotation_follows_the_left_hand_rule() {
        // rotate 90 about y takes +x to -z in POV-Ray's frame (x' = x cos b + z sin b,
        // z' = -x sin b + z cos b).
        let t = Transform::from_op(&TransformOp::Rotate(DVec3::new(0.0, 90.0, 0.0)));
        assert!(close(t.point(DVec3::X), DVec3::new(0.0, 0.0, -1.0)));
        // rotate 90 about z takes +x to +y.
        let t = Transform::from_op(&TransformOp::Rotate(DVec3::new(0.0, 0.0, 90.0)));
        assert!(close(t.point(DVec3::X), DVec3::Y));
        // rotate 90 about x takes +y to +z.
        let t = Transform::from_op(&TransformOp::Rotate(DVec3::new(90.0, 0.0, 0.0)));
        assert!(close(t.point(DVec3::Y), DVec3::Z));
    }

    #[test]
    fn order_is_as_written() {
        let s = Transform::from_op(&TransformOp::Scale(DVec3::splat(2.0)));
        let t = Transform::from_op(&TransformOp::Translate(DVec3::X));
        // scale 2 then translate x: (1,0,0) -> (3,0,0)
        assert!(close(s.then(&t).point(DVec3::X), DVec3::new(3.0, 0.0, 0.0)));
        // translate x then scale 2: (1,0,0) -> (4,0,0)
        assert!(close(t.then(&s).point(DVec3::X), DVec3::new(4.0, 0.0, 0.0)));
    }

    #[test]
    fn inverse_round_trips_and_normals_stay_perpendicular() {
        let ops = [
            TransformOp::Scale(DVec3::new(1.0, 2.0, 0.5)),
            TransformOp::Rotate(DVec3::new(10.0, 20.0, 30.0)),
            TransformOp::Translate(DVec3::new(1.0, -2.0, 3.0)),
        ];
        let t = ops.iter().fold(Transform::IDENTITY, |acc, op| {
            acc.then(&Transform::from_op(op))
        });
        let p = DVec3::new(0.3, -0.7, 1.1);
        assert!(close(t.inverse_point(t.point(p)), p));
        // A tangent of the plane z = 0 stays perpendicular to its transformed normal.
        let tangent = t.vector(DVec3::X);
        let normal = t.normal(DVec3::Z);
        assert!(tangent.dot(normal).abs() < 1e-12);
    }
}
