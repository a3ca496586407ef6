//! `warp { }`: POV-Ray 3.7's pattern warps (warps.cpp), applied to the pattern point in
//! the order `Warp_EPoint` walks its list.
//!
//! POV-Ray keeps a pattern's transforms and warps in one list: a warp goes to the front, a
//! transform joins the front entry when that is a transform and goes to the front
//! otherwise, and the classic `turbulence` is always the last entry. Evaluation walks the
//! list from the front, so the statements act in reverse order of writing. povrs keeps the
//! front transform as the pattern's transform (object and texture transforms join it) and
//! the classic turbulence on the pattern; the warps in between are a [`Warp`] list.

use std::f64::consts::PI;

use glam::DVec3;

use super::cellular::{hash3d, rand};
use crate::scene::noise::Turbulence;
use crate::scene::transform::Transform;

/// POV-Ray's `EPSILON`.
const EPSILON: f64 = 1e-10;

/// `black_hole <centre>, radius` and its options.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BlackHole {
    /// The centre.
    pub centre: DVec3,
    /// The radius of influence.
    pub radius: f64,
    /// `strength` (default 1).
    pub strength: f64,
    /// `falloff` (default 2).
    pub falloff: f64,
    /// `inverse`: push instead of pull.
    pub inverted: bool,
    /// `type` (only 0 warps).
    pub kind: i32,
    /// `repeat <v>` (zero components do not repeat).
    pub repeat: Option<DVec3>,
    /// `turbulence <v>`: a random shift of each repeated centre.
    pub uncertainty: Option<DVec3>,
}

/// One warp.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Warp {
    /// A transform between warps: the point is mapped through its inverse.
    Transform(Transform),
    /// `warp { turbulence … }`: the turbulence displacement (any pattern, marble too).
    Turbulence(Turbulence),
    /// `repeat <v> [offset <o>] [flip <f>]` along one axis.
    Repeat {
        /// The axis (0, 1, 2).
        axis: usize,
        /// The repeat width (the axis component of the vector).
        width: f64,
        /// `offset`: the shift per block.
        offset: DVec3,
        /// `flip`: −1 on the flipped axes, else 1.
        flip: DVec3,
    },
    /// `black_hole`.
    BlackHole(BlackHole),
    /// `cylindrical [orientation <v>] [dist_exp F]`.
    Cylindrical {
        /// `orientation` (normalised, default z).
        orientation: DVec3,
        /// `dist_exp` (default 0).
        dist_exp: f64,
    },
    /// `spherical [orientation <v>] [dist_exp F]`.
    Spherical {
        /// `orientation` (default z).
        orientation: DVec3,
        /// `dist_exp` (default 0).
        dist_exp: f64,
    },
    /// `toroidal [orientation <v>] [dist_exp F] [major_radius F]`.
    Toroidal {
        /// `orientation` (default z).
        orientation: DVec3,
        /// `dist_exp` (default 0).
        dist_exp: f64,
        /// `major_radius` (default 1).
        major_radius: f64,
    },
    /// `planar [<orientation>, offset]`.
    Planar {
        /// The orientation (default z).
        orientation: DVec3,
        /// The offset (default 0).
        offset: f64,
    },
    /// `cubic`: the six faces of a cube mapped into the unit square.
    Cubic,
}

/// The result `(x, y, z)` of a mapping warp put back along `orientation`, as the mapping
/// warps of warps.cpp do (identity for orientation z).
fn orient(o: DVec3, x: f64, y: f64, z: f64) -> DVec3 {
    if o.x == 0.0 && o.y == 0.0 && o.z == 1.0 {
        DVec3::new(x, y, z)
    } else {
        DVec3::new(
            (o.x * z) + (o.y * x) + (o.z * x),
            (o.x * y) + (o.y * -z) + (o.z * y),
            (o.x * -x) + (o.y * y) + (o.z * z),
        )
    }
}

/// The angle of `(x, z)` from +x in [0, 2π), as the mapping warps compute it.
fn angle_xz(x: f64, z: f64, len: f64) -> f64 {
    if z == 0.0 {
        if x > 0.0 { 0.0 } else { PI }
    } else {
        let t = (x / len).acos();
        if z < 0.0 { 2.0 * PI - t } else { t }
    }
}

impl Warp {
    /// The warped point.
    pub fn apply(&self, p: DVec3) -> DVec3 {
        match *self {
            Warp::Transform(ref t) => t.inverse_point(p),
            Warp::Turbulence(ref t) => p + t.dturb(p) * t.amount,
            Warp::Repeat {
                axis,
                width,
                offset,
                flip,
            } => {
                let mut rp = p;
                // The block number is kept in single precision.
                let blk = (p[axis] / width).floor() as f32 as f64;
                rp[axis] = p[axis] - blk * width;
                if (blk as i32) & 1 != 0 {
                    rp *= flip;
                    if flip[axis] < 0.0 {
                        rp[axis] += width;
                    }
                }
                rp + blk * offset
            }
            Warp::BlackHole(ref b) => black_hole(b, p),
            Warp::Cylindrical {
                orientation,
                dist_exp,
            } => {
                let (x, y, z) = (p.x, p.y, p.z);
                let len = (x * x + z * z).sqrt();
                if len == 0.0 {
                    return p;
                }
                let mut theta = angle_xz(x, z, len) / (2.0 * PI);
                if dist_exp == 1.0 {
                    theta *= len;
                } else if dist_exp != 0.0 {
                    theta *= len.powf(dist_exp);
                }
                orient(orientation, theta, y, len)
            }
            Warp::Spherical {
                orientation,
                dist_exp,
            } => {
                let dist = (p.x * p.x + p.y * p.y + p.z * p.z).sqrt();
                if dist == 0.0 {
                    return p;
                }
                let (x, y, z) = (p.x / dist, p.y / dist, p.z / dist);
                let mut phi = 0.5 + y.asin() / PI;
                let len = (x * x + z * z).sqrt();
                let mut theta = if len == 0.0 {
                    0.0
                } else {
                    angle_xz(x, z, len) / (2.0 * PI)
                };
                if dist_exp == 1.0 {
                    theta *= dist;
                    phi *= dist;
                } else if dist_exp != 0.0 {
                    theta *= dist.powf(dist_exp);
                    phi *= dist.powf(dist_exp);
                }
                orient(orientation, theta, phi, dist)
            }
            Warp::Toroidal {
                orientation,
                dist_exp,
                major_radius,
            } => {
                let (x, y, z) = (p.x, p.y, p.z);
                let len = (x * x + z * z).sqrt();
                if len == 0.0 {
                    return p;
                }
                let mut theta = 0.0 - angle_xz(x, z, len);
                let x = len - major_radius;
                let len = (x * x + y * y).sqrt();
                let mut phi = (-x / len).acos();
                if y > 0.0 {
                    phi = 2.0 * PI - phi;
                }
                theta /= -2.0 * PI;
                phi /= 2.0 * PI;
                if dist_exp == 1.0 {
                    theta *= len;
                    phi *= len;
                } else if dist_exp != 0.0 {
                    theta *= len.powf(dist_exp);
                    phi *= len.powf(dist_exp);
                }
                orient(orientation, theta, phi, len)
            }
            Warp::Planar {
                orientation,
                offset,
            } => orient(orientation, p.x, p.y, offset),
            Warp::Cubic => cubic(p),
        }
    }
}

/// The black hole warp (type 0): inside the radius the point moves towards the (repeated,
/// possibly jittered) centre by `min(((r − d)/r)^falloff·strength, 1)` of its offset.
fn black_hole(b: &BlackHole, p: DVec3) -> DVec3 {
    let mut centre = b.centre;
    if let Some(rv) = b.repeat {
        let block = |c: f64, r: f64| {
            if r >= EPSILON {
                (c / r).floor() as i32
            } else {
                0
            }
        };
        let (bx, by, bz) = (block(p.x, rv.x), block(p.y, rv.y), block(p.z, rv.z));
        if let Some(u) = b.uncertainty {
            let seed = hash3d(bx, by, bz);
            centre.x += rand(seed) * u.x;
            centre.y += rand(seed + 1) * u.y;
            centre.z += rand(seed + 2) * u.z;
        }
        centre.x += rv.x * bx as f64;
        centre.y += rv.y * by as f64;
        centre.z += rv.z * bz as f64;
    }
    let delta = p - centre;
    let length = (delta.x * delta.x + delta.y * delta.y + delta.z * delta.z).sqrt();
    if length >= b.radius || b.kind != 0 {
        return p;
    }
    let length = (b.radius - length) / b.radius;
    let strength = (length.powf(b.falloff) * b.strength).min(1.0);
    let s = if b.inverted { -strength } else { strength };
    p + delta * s
}

/// The cubic warp (`warp_cubic`).
fn cubic(p: DVec3) -> DVec3 {
    let (x, y, z) = (p.x, p.y, p.z);
    let (ax, ay, az) = (x.abs(), y.abs(), z.abs());
    const T: f64 = 1.0 / 3.0;
    if x >= 0.0 && x >= ay && x >= az {
        DVec3::new(
            0.75 - 0.25 * (z / x + 1.0) / 2.0,
            T + T * (y / x + 1.0) / 2.0,
            x,
        )
    } else if y >= 0.0 && y >= ax && y >= az {
        DVec3::new(
            0.25 + 0.25 * (x / y + 1.0) / 2.0,
            1.0 - T * (z / y + 1.0) / 2.0,
            y,
        )
    } else if z >= 0.0 && z >= ax && z >= ay {
        DVec3::new(
            0.25 + 0.25 * (x / z + 1.0) / 2.0,
            T + T * (y / z + 1.0) / 2.0,
            z,
        )
    } else if x < 0.0 && x <= -ay && x <= -az {
        let x = -x;
        DVec3::new(0.25 * (z / x + 1.0) / 2.0, T + T * (y / x + 1.0) / 2.0, x)
    } else if y < 0.0 && y <= -ax && y <= -az {
        let y = -y;
        DVec3::new(
            0.25 + 0.25 * (x / y + 1.0) / 2.0,
            T * (z / y + 1.0) / 2.0,
            y,
        )
    } else {
        let z = -z;
        DVec3::new(
            1.0 - 0.25 * (x / z + 1.0) / 2.0,
            T + T * (y / z + 1.0) / 2.0,
            z,
        )
    }
}
