//! The patterns that look at the surface rather than at the point alone: `slope` (the
//! normal, and the point's altitude), `aoi` (the angle between the normal and the ray)
//! and `object` (inside or outside an object), as `slope_pattern`, `aoi_pattern` and
//! `object_pattern` in pattern.cpp.

use std::sync::Arc;

use glam::DVec3;

use crate::scene::object::Object;

/// POV-Ray's `EPSILON`, by which `slope` keeps a value of exactly 1 below 1.
const EPSILON: f64 = 1.0e-10;

/// What a pattern evaluated on a surface knows of it (the parts of POV-Ray's
/// `Intersection` and `Ray` that reach `Evaluate_TPat`). Patterns evaluated elsewhere
/// (media, functions, the camera's normal) have none, and `slope` and `aoi` give 0 there.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Surface {
    /// The intersection point in world space (`IPoint`).
    pub point: DVec3,
    /// The normal as the surface's normal patterns have left it so far (`PNormal`): the
    /// raw normal facing the ray, then each perturbed normal in turn.
    pub normal: DVec3,
    /// The direction of the ray that hit the surface (`ray->Direction`).
    pub direction: DVec3,
}

/// `slope { … }` after the parser's preparation (`Parse_Pattern`): unit vectors, the
/// shares of slope and altitude, the offsets and ranges, and the axis shortcuts.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Slope {
    /// `point_at`: the slope is taken towards a point rather than along a direction.
    pub point_at: bool,
    /// The slope direction (normalised) or, with `point_at`, the point.
    pub direction: DVec3,
    /// ±(1 + axis) when the direction is a unit axis (`Slope_Base`), else 0.
    pub base: i8,
    /// `low` and `high − low` of the slope (`Slope_Mod`); no range when the second is 0.
    pub range: [f64; 2],
    /// The altitude direction (normalised), zero without `altitude`.
    pub altitude: DVec3,
    /// ±(1 + axis) when the altitude is a unit axis (`Altit_Base`), else 0.
    pub altitude_base: i8,
    /// `low` and `high − low` of the altitude (`Altit_Mod`).
    pub altitude_range: [f64; 2],
    /// The slope's share of the value (`Slope_Len`).
    pub slope_share: f64,
    /// The altitude's share (`Altit_Len`, 0 without `altitude`).
    pub altitude_share: f64,
}

impl Slope {
    /// The prepared slope of `slope { [point_at] direction, lo, hi [altitude a, lo, hi] }`
    /// (the shortcut `slope <v>` has no ranges and no altitude); `None` when both vectors
    /// are zero (POV-Ray: "Zero length for both slope and gradient.").
    pub fn new(
        point_at: bool,
        direction: DVec3,
        range: [f64; 2],
        altitude: DVec3,
        altitude_range: [f64; 2],
    ) -> Option<Slope> {
        let mut s = Slope {
            point_at,
            direction,
            base: 0,
            range: [range[0], range[1] - range[0]],
            altitude,
            altitude_base: 0,
            altitude_range: [altitude_range[0], altitude_range[1] - altitude_range[0]],
            slope_share: 1.0,
            altitude_share: 0.0,
        };
        if !point_at {
            let (sl, al) = (direction.length(), altitude.length());
            if sl != 0.0 {
                s.direction = direction / sl;
            }
            if al != 0.0 {
                s.altitude = altitude / al;
            }
            let total = sl + al;
            if total == 0.0 {
                return None;
            }
            s.slope_share = sl / total;
            s.altitude_share = 1.0 - s.slope_share;
            s.base = axis_base(s.direction);
            s.altitude_base = axis_base(s.altitude);
        }
        Some(s)
    }

    /// `slope_pattern`: the slope `asin(n·d)` of the surface mapped to [0, 1] (0 facing
    /// away from `d`, 1 facing it), rescaled by its range; with an altitude, blended with
    /// the pattern point's height `T·a` rescaled by its own range; wrapped into [0, 1)
    /// except that a value of exactly 1 stays just below it. 0 off a surface.
    pub fn value(&self, t: DVec3, surface: Option<&Surface>) -> f64 {
        let Some(s) = surface else {
            return 0.0;
        };
        let n = s.normal;
        let mut v1 = if self.point_at {
            let d = (self.direction - s.point).normalize();
            n.dot(d)
        } else {
            component(n, self.base).unwrap_or_else(|| n.dot(self.direction))
        };
        v1 = v1.clamp(-1.0, 1.0);
        v1 = v1.asin() / std::f64::consts::PI * 2.0;
        v1 = (v1 + 1.0) * 0.5;
        if self.range[1] != 0.0 {
            v1 = (v1 - self.range[0]) / self.range[1];
        }
        if self.altitude_share == 0.0 {
            return if v1 == 1.0 { v1 - EPSILON } else { wrap(v1) };
        }
        let mut v2 = component(t, self.altitude_base).unwrap_or_else(|| t.dot(self.altitude));
        if self.altitude_range[1] != 0.0 {
            v2 = (v2 - self.altitude_range[0]) / self.altitude_range[1];
        }
        let v = self.slope_share * v1 + self.altitude_share * v2;
        if v - 1.0 < EPSILON && v >= 1.0 {
            v - EPSILON
        } else {
            wrap(v)
        }
    }
}

/// `1 + fmod(v, 1)` below 0, else `fmod(v, 1)`.
fn wrap(v: f64) -> f64 {
    if v < 0.0 { 1.0 + v % 1.0 } else { v % 1.0 }
}

/// The axis shortcut of a unit vector: the first component that is exactly ±1.
fn axis_base(v: DVec3) -> i8 {
    for (i, c) in v.to_array().into_iter().enumerate() {
        if c == 1.0 {
            return i as i8 + 1;
        }
        if c == -1.0 {
            return -(i as i8 + 1);
        }
    }
    0
}

/// The component (or its negation) a shortcut names, `None` without one.
fn component(v: DVec3, base: i8) -> Option<f64> {
    match base {
        0 => None,
        b if b > 0 => Some(v[(b - 1) as usize]),
        b => Some(-v[(-b - 1) as usize]),
    }
}

/// `aoi_pattern`: the angle between the normal and the ray, `acos(n̂·d̂)/π`; 0 off a
/// surface.
pub fn aoi(surface: Option<&Surface>) -> f64 {
    let Some(s) = surface else {
        return 0.0;
    };
    let c = s.normal.normalize().dot(s.direction.normalize());
    c.clamp(-1.0, 1.0).acos() / std::f64::consts::PI
}

/// The object of an `object { … }` pattern: 1 inside it, 0 outside (`object_pattern`,
/// POV-Ray's `Inside_Object` at the pattern point).
#[derive(Debug, Clone)]
pub struct ObjectPattern(pub Arc<Object>);

impl ObjectPattern {
    /// 1 when pattern point `t` is inside the object, else 0.
    pub fn value(&self, t: DVec3) -> f64 {
        if self.0.inside(t) { 1.0 } else { 0.0 }
    }
}

impl PartialEq for ObjectPattern {
    /// The same object (patterns are compared to find shared ones, never for geometry).
    fn eq(&self, other: &Self) -> bool {
        Arc::ptr_eq(&self.0, &other.0)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn at(normal: DVec3) -> Surface {
        Surface {
            point: DVec3::ZERO,
            normal,
            direction: DVec3::NEG_Z,
        }
    }

    #[test]
    fn slope_values() {
        let s = Slope::new(false, DVec3::Y, [0.0, 0.0], DVec3::ZERO, [0.0, 0.0]).unwrap();
        assert_eq!(s.base, 2);
        // Facing up: just below 1; sideways: 0.5; facing down: 0.
        assert_eq!(s.value(DVec3::ZERO, Some(&at(DVec3::Y))), 1.0 - EPSILON);
        assert!((s.value(DVec3::ZERO, Some(&at(DVec3::X))) - 0.5).abs() < 1e-12);
        assert_eq!(s.value(DVec3::ZERO, Some(&at(DVec3::NEG_Y))), 0.0);
        assert_eq!(s.value(DVec3::ZERO, None), 0.0);
        assert!(Slope::new(false, DVec3::ZERO, [0.0; 2], DVec3::ZERO, [0.0; 2]).is_none());
        // Altitude alone past its range wraps.
        let a = Slope::new(false, DVec3::Y, [0.0; 2], DVec3::Y * 3.0, [0.0, 2.0]).unwrap();
        assert_eq!(a.slope_share, 0.25);
        let v = a.value(DVec3::new(0.0, 1.0, 0.0), Some(&at(DVec3::X)));
        assert!((v - (0.25 * 0.5 + 0.75 * 0.5)).abs() < 1e-12);
    }

    #[test]
    fn aoi_values() {
        assert!((aoi(Some(&at(DVec3::Z))) - 1.0).abs() < 1e-12);
        assert!((aoi(Some(&at(DVec3::X))) - 0.5).abs() < 1e-12);
        assert_eq!(aoi(None), 0.0);
    }
}
