//! `sky_sphere`, `fog` and `rainbow` nodes → the scene's [`Atmosphere`] (the values
//! POV-Ray's `Parse_Skysphere`, `Parse_Fog` and `Parse_Rainbow` leave for the renderer).

use glam::Vec3;

use super::{BuildContext, compose, material};
use crate::scene::atmosphere::{Fog, FogKind, Rainbow, SkySphere};
use crate::scene::colour::Colour;
use crate::scene::noise::Turbulence;
use crate::scene::pattern::{ColourMap, MapEntry};
use crate::scene::texture::Pigment;
use crate::scene::transform::Transform;
use crate::sdl::ast::{FogNode, RainbowNode, SkySphereNode};
use crate::sdl::diagnostic::SyntaxError;

/// The sky sphere: each pigment built on its own, the transforms composed.
pub(super) fn build_sky_sphere(
    ctx: &BuildContext,
    node: &SkySphereNode,
) -> Result<SkySphere, Box<SyntaxError>> {
    let pigments = node
        .pigments
        .iter()
        .map(|p| {
            let mut own = Transform::IDENTITY;
            material::build_pigment(ctx, &p.value, Pigment::default(), &mut own)
        })
        .collect::<Result<Vec<_>, _>>()?;
    let e = node.emission.unwrap_or([1.0; 3]);
    Ok(SkySphere {
        pigments,
        emission: Vec3::new(e[0] as f32, e[1] as f32, e[2] as f32),
        transform: compose(&node.transforms),
        legacy: ctx.gamma.pre_37(),
    })
}

/// A fog with its up vector made unit length (`Parse_Fog`) and its single-precision
/// values (`turb_depth`, `omega`, `lambda`) rounded as POV-Ray stores them.
pub(super) fn build_fog(node: &FogNode) -> Fog {
    Fog {
        kind: if node.fog_type == 2 {
            FogKind::Ground
        } else {
            FogKind::Constant
        },
        distance: node.distance,
        colour: Colour::from_channels(node.colour.0),
        alt: node.alt,
        offset: node.offset,
        turb_depth: node.turb_depth as f32 as f64,
        up: node.up.normalize_or_zero(),
        turbulence: node.turbulence.map(|t| Turbulence {
            amount: t.amount,
            octaves: t.octaves.clamp(1, 10) as u32,
            omega: t.omega as f32 as f64,
            lambda: t.lambda as f32 as f64,
        }),
    }
}

/// A rainbow with POV-Ray's derived vectors and angles (`Parse_Rainbow`): the up vector
/// made perpendicular to the direction, the inner edge at `angle − width/2`, angles in
/// radians. The parser has already rejected zero and parallel vectors.
pub(super) fn build_rainbow(node: &RainbowNode) -> Rainbow {
    let antisolar = node.direction.normalize();
    let up = node.up.normalize();
    let right = up.cross(antisolar);
    let up = antisolar.cross(right).normalize();
    let right = right.normalize();
    let (arc_angle, falloff_angle) = node.arc_and_falloff();
    let degree = std::f64::consts::PI / 180.0;
    Rainbow {
        distance: node.distance,
        jitter: node.jitter,
        angle: (node.angle - 0.5 * node.width) * degree,
        width: node.width * degree,
        arc_angle,
        falloff_angle,
        falloff_width: arc_angle - falloff_angle,
        antisolar,
        up,
        right,
        map: node.colour_map.as_ref().map(|m| {
            ColourMap(
                m.iter()
                    .map(|(v, c)| MapEntry {
                        value: *v as f32,
                        colour: Colour::from_channels(c.0),
                    })
                    .collect(),
            )
        }),
    }
}
