//! Light sources: point, spot and cylinder lights, parallel or not, single or area
//! lights, as POV-Ray keeps them (`LightSource` in point.cpp).

use glam::{DVec3, Vec3};

use super::Object;
use super::geometry::EPSILON;

/// The kinds of light source.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum LightKind {
    /// A point light.
    Point,
    /// `spotlight`: dimmed outside a cone.
    Spot,
    /// `cylinder`: dimmed outside a cylinder.
    Cylinder,
}

/// `area_light`: a grid of lights spread along two axes, with its sampling options.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AreaLight {
    /// The first axis (after the light's transforms).
    pub axis1: DVec3,
    /// The second axis.
    pub axis2: DVec3,
    /// Lights along the first axis.
    pub size1: usize,
    /// Lights along the second axis.
    pub size2: usize,
    /// `jitter`: each sample moved at random within its cell.
    pub jitter: bool,
    /// `adaptive N`: the grid is subdivided fully down to level `N`, further only
    /// where the corners differ.
    pub adaptive: i32,
    /// `circular`: the grid is bent into a disc.
    pub circular: bool,
    /// `orient`: the grid is turned to face each lit point.
    pub orient: bool,
    /// `area_illumination`: each grid light lights the surface from its own direction.
    pub full: bool,
}

/// `light_source { … }`.
#[derive(Debug, Clone, PartialEq)]
pub struct LightSource {
    /// World position (after the light's transforms).
    pub location: DVec3,
    /// Colour (single precision as in POV-Ray).
    pub colour: Vec3,
    /// Point, spot or cylinder.
    pub kind: LightKind,
    /// `parallel`: light rays parallel to `point_at − location`.
    pub parallel: bool,
    /// `point_at` (after the transforms).
    pub point_at: DVec3,
    /// The unit vector from the location to `point_at` (zero when they coincide).
    pub direction: DVec3,
    /// Spotlight: cosine of the `radius` angle; cylinder: the radius.
    pub radius: f64,
    /// Spotlight: cosine of the `falloff` angle; cylinder: the falloff radius.
    pub falloff: f64,
    /// `tightness`.
    pub tightness: f64,
    /// `area_light`, when given.
    pub area: Option<AreaLight>,
    /// `fade_distance` (0 = no fading).
    pub fade_distance: f64,
    /// `fade_power` (0 = no fading).
    pub fade_power: f64,
    /// `shadowless`: no shadow test and no highlights.
    pub shadowless: bool,
    /// `media_interaction` (stored for media).
    pub media_interaction: bool,
    /// `media_attenuation` (stored for media).
    pub media_attenuation: bool,
    /// `projected_through { }`: light reaches only points seen from the light through
    /// this object.
    pub projected_through: Option<Box<Object>>,
}

impl LightSource {
    /// A white point light at `location` with no options.
    pub fn point(location: DVec3, colour: Vec3) -> LightSource {
        LightSource {
            location,
            colour,
            kind: LightKind::Point,
            parallel: false,
            point_at: DVec3::Z,
            direction: DVec3::ZERO,
            radius: 0.0,
            falloff: 0.0,
            tightness: 0.0,
            area: None,
            fade_distance: 0.0,
            fade_power: 0.0,
            shadowless: false,
            media_interaction: true,
            media_attenuation: false,
            projected_through: None,
        }
    }

    /// Distance attenuation factor at distance `d`:
    /// `2 / (1 + (d / fade_distance)^fade_power)` when both are set, else 1.
    pub fn fade(&self, d: f64) -> f64 {
        if self.fade_power > 0.0 && self.fade_distance.abs() > EPSILON {
            2.0 / (1.0 + (d / self.fade_distance).powf(self.fade_power))
        } else {
            1.0
        }
    }

    /// The attenuation of the light reaching `origin` along unit `direction` (towards
    /// the light) from distance `dist`: the spotlight's cone or the cylinder's radius,
    /// then the distance fading (POV-Ray `Attenuate_Light` in point.cpp).
    #[inline]
    pub fn attenuation(&self, origin: DVec3, direction: DVec3, dist: f64) -> f64 {
        let mut a = 1.0;
        match self.kind {
            LightKind::Point => {}
            LightKind::Spot => {
                let mut cos = direction.dot(self.direction);
                if dist > 0.0 {
                    cos = -cos;
                }
                if cos <= 0.0 {
                    return 0.0;
                }
                a = cos.powf(self.tightness);
                if self.radius > 0.0 && cos < self.radius {
                    a *= cubic_spline(self.falloff, self.radius, cos);
                }
            }
            LightKind::Cylinder => {
                let v = origin - self.location;
                let k = v.dot(self.direction);
                if k <= 0.0 {
                    return 0.0;
                }
                let len = (v - k * self.direction).length();
                if len >= self.falloff {
                    return 0.0;
                }
                let d = 1.0 - len / self.falloff;
                a = d.powf(self.tightness);
                if self.radius > 0.0 && len > self.radius {
                    a *= cubic_spline(0.0, 1.0 - self.radius / self.falloff, d);
                }
            }
        }
        if a > 0.0 {
            a *= self.fade(dist);
        }
        a
    }
}

/// The smooth step from 0 at `low` to 1 at `high` (POV-Ray `cubic_spline` in point.cpp).
fn cubic_spline(low: f64, high: f64, pos: f64) -> f64 {
    if pos < low {
        return 0.0;
    }
    if pos >= high {
        return 1.0;
    }
    let p = (pos - low) / (high - low);
    (3.0 - 2.0 * p) * p * p
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fade_is_one_at_half_distance_power_law() {
        let l = LightSource {
            fade_distance: 2.0,
            fade_power: 2.0,
            ..LightSource::point(DVec3::ZERO, Vec3::ONE)
        };
        // At d = fade_distance the factor is exactly 1; at 2·fade_distance 2/(1+4) = 0.4.
        assert_eq!(l.fade(2.0), 1.0);
        assert!((l.fade(4.0) - 0.4).abs() < 1e-15);
        let unfaded = LightSource {
            fade_power: 0.0,
            ..l
        };
        assert_eq!(unfaded.fade(100.0), 1.0);
    }

    #[test]
    fn spotlight_cone_is_full_inside_radius_and_dark_outside_falloff() {
        let l = LightSource {
            kind: LightKind::Spot,
            direction: -DVec3::Y,
            radius: (30f64).to_radians().cos(),
            falloff: (45f64).to_radians().cos(),
            ..LightSource::point(DVec3::new(0.0, 10.0, 0.0), Vec3::ONE)
        };
        // Straight below: the ray towards the light is +y.
        assert_eq!(l.attenuation(DVec3::ZERO, DVec3::Y, 10.0), 1.0);
        let far = DVec3::new(20.0, 0.0, 0.0);
        let d = (l.location - far).normalize();
        assert_eq!(l.attenuation(far, d, 22.0), 0.0);
    }
}
