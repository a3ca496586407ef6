//! What is inside an object: its index of refraction and how light fades through it
//! (POV-Ray's `Interior`, interior.cpp). Every object has one; the children of a CSG
//! without their own share the CSG's.

use std::sync::atomic::{AtomicU32, Ordering};

use glam::Vec3;

/// An object's interior. Values are single precision, as POV-Ray stores them.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Interior {
    /// Identity: objects that share an interior (the children of a CSG) have the same
    /// id, which is what rays compare when they enter and leave objects.
    pub id: u32,
    /// Index of refraction; 0 until the object is finished, then the atmosphere's (1)
    /// if none was given.
    pub ior: f32,
    /// `dispersion`: the ratio of the index of refraction at violet to that at red
    /// (default 1, none).
    pub dispersion: f32,
    /// `dispersion_samples`: how many bands a dispersing ray is split into (default 7).
    pub dispersion_samples: u32,
    /// `caustics` times 45 (default 0).
    pub caustics: f32,
    /// `refraction` (default 1): scales what is seen through the object.
    pub old_refract: f32,
    /// `fade_distance` (default 0: no fading).
    pub fade_distance: f32,
    /// `fade_power` (default 0).
    pub fade_power: f32,
    /// `fade_colour` (default black).
    pub fade_colour: Vec3,
    /// Whether the object is `hollow`: fog and rainbows are seen inside it.
    pub hollow: bool,
}

static NEXT_ID: AtomicU32 = AtomicU32::new(1);

/// An interior with POV-Ray's defaults (`Interior::Interior`), id `id` and index `ior`.
const fn with_defaults(id: u32, ior: f32) -> Interior {
    Interior {
        id,
        ior,
        dispersion: 1.0,
        dispersion_samples: 7,
        caustics: 0.0,
        old_refract: 1.0,
        fade_distance: 0.0,
        fade_power: 0.0,
        fade_colour: Vec3::ZERO,
        hollow: false,
    }
}

/// The interior of no object (id 0): the atmosphere's index of refraction, no fading.
pub static OUTSIDE: Interior = with_defaults(0, 1.0);

impl Default for Interior {
    /// A new interior with POV-Ray's defaults (`Interior::Interior`: no index of its own
    /// yet) and an id of its own.
    fn default() -> Self {
        with_defaults(NEXT_ID.fetch_add(1, Ordering::Relaxed), 0.0)
    }
}

impl Interior {
    /// A copy with an id of its own (POV-Ray copies an object's interior with it).
    pub fn copied(&self) -> Interior {
        Interior {
            id: NEXT_ID.fetch_add(1, Ordering::Relaxed),
            ..*self
        }
    }

    /// Filter colour for light that has gone `depth` through the interior:
    /// `exp(−(1 − fade_colour)·depth/fade_distance)` when `fade_power` ≥ 1000, otherwise
    /// `fade_colour + (1 − fade_colour)/(1 + (depth/fade_distance)^fade_power)`
    /// (POV-Ray `ComputeLightedTexture`); white when `fade_distance` is 0.
    pub fn fade(&self, depth: f64) -> Vec3 {
        if (self.fade_distance as f64).abs() <= crate::scene::geometry::EPSILON {
            return Vec3::ONE;
        }
        let fc = self.fade_colour;
        let d = self.fade_distance as f64;
        if self.fade_power >= 1000.0 {
            let k = depth / d;
            // `exp(RGBColour · double)`: the product is rounded to single precision first.
            let e = |c: f32| ((-(1.0 - c) as f64 * k) as f32 as f64).exp() as f32;
            Vec3::new(e(fc.x), e(fc.y), e(fc.z))
        } else {
            let att = 1.0 + (depth / d).powf(self.fade_power as f64);
            let f = |c: f32| c + ((1.0 - c) as f64 / att) as f32;
            Vec3::new(f(fc.x), f(fc.y), f(fc.z))
        }
    }
}
