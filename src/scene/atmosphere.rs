//! What rays meet outside the objects: the sky sphere behind everything, fogs along each
//! ray and rainbows in front of the sky (POV-Ray's `SKYSPHERE`, `FOG` and `RAINBOW` of
//! atmosph.cpp, applied as `Trace::ComputeSky`, `Trace::ComputeFog` and
//! `Trace::ComputeRainbow` in trace.cpp).

use glam::{DVec3, Vec3};

use super::colour::Colour;
use super::geometry::{EPSILON, Ray};
use super::noise::{NoiseGenerator, Turbulence};
use super::pattern::ColourMap;
use super::texture::Pigment;
use super::transform::Transform;

/// Depth of a ray that hits nothing (POV-Ray's `BOUND_HUGE`, an `Intersection`'s
/// initial depth): what fogs and rainbows see for it.
pub const NO_HIT_DEPTH: f64 = 2.0e10;

/// `sky_sphere { }`: layered pigments looked up by the ray direction.
#[derive(Debug, Clone, PartialEq)]
pub struct SkySphere {
    /// The layers, bottom (first written) first.
    pub pigments: Vec<Pigment>,
    /// `emission` (default white).
    pub emission: Vec3,
    /// The sky's transform: directions are taken back through it as points.
    pub transform: Transform,
    /// Composed by the rules of language versions before 3.7.
    pub legacy: bool,
}

impl SkySphere {
    /// The sky seen along unit direction `d` over the background `background`, as
    /// POV-Ray 3.7 composes it (`Trace::ComputeSky`, language version ≥ 3.7): from the
    /// top layer down, each layer adds its colour times its opacity, times the light
    /// its upper layers let through (`C·f + t`), times the emission; the background is
    /// the bottom layer, opaque.
    pub fn colour(&self, d: DVec3, background: Vec3) -> Vec3 {
        let p = self.transform.inverse_point(d);
        if self.legacy {
            return self.legacy_colour(p, background);
        }
        let (col, through) = self.layers(p);
        col + background * through
    }

    /// The layers at sky point `p`, from the top down: the colour they add (each its
    /// colour times its opacity, times the light its upper layers let through, times the
    /// emission) and the light they let through (`Π (C·f + t)`).
    fn layers(&self, p: DVec3) -> (Vec3, Vec3) {
        let mut col = Vec3::ZERO;
        let mut through = Vec3::ONE;
        for pigment in self.pigments.iter().rev() {
            let c = pigment.colour_at(p);
            let opacity = (1.0 - c.filter as f64 - c.transmit as f64) as f32;
            col += c.rgb * opacity * through * self.emission;
            through *= c.filter_colour();
        }
        (col, through)
    }

    /// The sky along unit direction `d` when an alpha channel is written (3.7 rules):
    /// as [`SkySphere::colour`], the background a last layer with its own filter and
    /// transmit; also the transmit of the result, `min(1, |grey(Π (C·f + t))|)` over
    /// every layer and the background (POV-Ray `Trace::ComputeSky`).
    pub fn colour_alpha(&self, d: DVec3, background: &Colour) -> (Vec3, f32) {
        let (col, through) = self.layers(self.transform.inverse_point(d));
        background_layer(col, through, background)
    }

    /// The sky at pattern point `p` by the pre-3.7 rules (`Trace::ComputeSky`, language
    /// version < 3.7): each layer adds its colour times its opacity times what the
    /// layers above let through, `|f| + |t|` of the product of their colours; the
    /// emission scales the sum, and the background shows through by `C·f + t` of that
    /// product.
    fn legacy_colour(&self, p: DVec3, background: Vec3) -> Vec3 {
        let mut col = Vec3::ZERO;
        let mut product = Colour {
            rgb: Vec3::ONE,
            filter: 1.0,
            transmit: 1.0,
        };
        let mut trans = 1.0f64;
        for pigment in self.pigments.iter().rev() {
            let c = pigment.colour_at(p);
            let att = trans * (1.0 - c.filter as f64 - c.transmit as f64);
            col += super::colour::scale(c.rgb, att);
            product.rgb *= c.rgb;
            product.filter *= c.filter;
            product.transmit *= c.transmit;
            trans = product.filter.abs() as f64 + product.transmit.abs() as f64;
        }
        col *= self.emission;
        col + background * (product.rgb * product.filter + Vec3::splat(product.transmit))
    }
}

/// How a fog's density varies.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum FogKind {
    /// `fog_type 1` (and any unknown type): the same everywhere.
    Constant,
    /// `fog_type 2`: dense below `fog_offset`, thinning above as `1 / (1 + y²)` with
    /// `y = (height − offset) / alt`.
    Ground,
}

/// `fog { }`.
#[derive(Debug, Clone, PartialEq)]
pub struct Fog {
    /// Constant or ground fog.
    pub kind: FogKind,
    /// `distance`: the depth at which the fog lets `1/e` through.
    pub distance: f64,
    /// `color`, with filter and transmit (the least the fog lets through).
    pub colour: Colour,
    /// `fog_alt`.
    pub alt: f64,
    /// `fog_offset`.
    pub offset: f64,
    /// `turb_depth`, single precision as POV-Ray keeps it.
    pub turb_depth: f64,
    /// `up`, unit length.
    pub up: DVec3,
    /// `turbulence`, `octaves`, `omega`, `lambda`.
    pub turbulence: Option<Turbulence>,
}

impl Fog {
    /// How much of the light the fog lets through along `width` of `ray` from its origin
    /// (POV-Ray `ComputeConstantFogColour` and `ComputeGroundFogColour`).
    fn transmittance(&self, ray: &Ray, width: f64, noise: NoiseGenerator) -> f64 {
        let (o, d) = (ray.origin, ray.direction);
        let mut width = width;
        match self.kind {
            FogKind::Constant => {
                if let Some(turb) = &self.turbulence {
                    let p = (o + d * (width / 2.0)) * turb.amount;
                    width *= self.turbulence_thinning(turb, p, width, noise);
                }
                (-width / self.distance).exp()
            }
            FogKind::Ground => {
                let p1 = o;
                let p2 = p1 + d * width;
                let start = (p1.dot(self.up) - self.offset) / self.alt;
                let end = (p2.dot(self.up) - self.offset) / self.alt;
                // The mean density between the two heights: the integral of the
                // density (atan above 0, linear below) over the height difference.
                let density = if start <= 0.0 {
                    if end <= 0.0 {
                        1.0
                    } else {
                        (end.atan() - start) / (end - start)
                    }
                } else if end <= 0.0 {
                    (start.atan() - end) / (start - end)
                } else {
                    let delta = start - end;
                    if delta.abs() > EPSILON {
                        (start.atan() - end.atan()) / delta
                    } else {
                        1.0 / (start * start + 1.0)
                    }
                };
                if let Some(turb) = &self.turbulence {
                    let p = (p1 + p2) * 0.5 * turb.amount;
                    width *= self.turbulence_thinning(turb, p, width, noise);
                }
                (-width * density / self.distance).exp()
            }
        }
    }

    /// The factor turbulence scales a fog's depth by: `1 − k·min(1, turb·turb_depth)`
    /// with `k = exp(−width / distance)`, so far fog is less turbulent.
    fn turbulence_thinning(
        &self,
        turb: &Turbulence,
        p: DVec3,
        width: f64,
        noise: NoiseGenerator,
    ) -> f64 {
        let k = (-width / self.distance).exp();
        1.0 - k * (turb.scalar(p, noise) * self.turb_depth).min(1.0)
    }
}

/// Every fog over the `depth` of `ray`, applied to the colour `c` seen at its end
/// (POV-Ray `Trace::ComputeFog`): each fog lets through `max(exp(−depth/distance),
/// transmit)` of the light, filtered by its colour by `filter`, and adds its colour for
/// what it holds back, except on a shadow ray (`shadow`), which it only dims. `fogs` are
/// in scene order; POV-Ray sums them last first.
pub fn apply_fogs(
    fogs: &[Fog],
    ray: &Ray,
    depth: f64,
    c: Vec3,
    noise: NoiseGenerator,
    shadow: bool,
) -> Vec3 {
    let (sum_col, sum_att) = fog_terms(fogs, ray, depth, noise, shadow);
    sum_col + sum_att * c
}

/// What the fogs add to a ray of length `depth` and what they let through of the light
/// behind, per channel, as [`apply_fogs`] combines them (`sum_col + sum_att·c`); the
/// transmit of the ray is scaled by the grey level of the second (POV-Ray `ComputeFog`).
pub fn fog_terms(
    fogs: &[Fog],
    ray: &Ray,
    depth: f64,
    noise: NoiseGenerator,
    shadow: bool,
) -> (Vec3, Vec3) {
    let mut sum_att = Vec3::ONE;
    let mut sum_col = Vec3::ZERO;
    for fog in fogs.iter().rev() {
        if fog.distance.abs() <= EPSILON {
            continue;
        }
        let mut att = fog.transmittance(ray, depth, noise);
        let fc = fog.colour;
        if att < fc.transmit as f64 {
            att = fc.transmit as f64;
        }
        let f = fc.filter as f64;
        let scale = |a: f32, c: f32| (a as f64 * (att * ((1.0 - f) + f * c as f64))) as f32;
        sum_att = Vec3::new(
            scale(sum_att.x, fc.rgb.x),
            scale(sum_att.y, fc.rgb.y),
            scale(sum_att.z, fc.rgb.z),
        );
        if !shadow {
            sum_col += super::colour::scale(fc.rgb, 1.0 - att);
        }
    }
    (sum_col, sum_att)
}

/// The background as the last layer of the sky with an alpha channel: `col` so far plus
/// the background's colour times its opacity and what the layers above let through
/// (`through`), and the transmit left, `min(1, |grey(through·(C·f + t))|)`.
pub fn background_layer(col: Vec3, through: Vec3, background: &Colour) -> (Vec3, f32) {
    let opacity = (1.0 - background.filter as f64 - background.transmit as f64) as f32;
    let col = col + background.rgb * opacity * through;
    let through = through * background.filter_colour();
    let transmit = super::colour::grey_level(through).abs().min(1.0) as f32;
    (col, transmit)
}

/// `rainbow { }`, with POV-Ray's derived values (`Parse_Rainbow`).
#[derive(Debug, Clone, PartialEq)]
pub struct Rainbow {
    /// `distance`.
    pub distance: f64,
    /// `jitter`.
    pub jitter: f64,
    /// Angle of the bow's inner edge in radians (`angle − width/2`).
    pub angle: f64,
    /// `width` in radians.
    pub width: f64,
    /// Half the `arc_angle` in radians (or the raw default 180).
    pub arc_angle: f64,
    /// Half the `falloff_angle` in radians (or as the arc angle).
    pub falloff_angle: f64,
    /// `arc_angle − falloff_angle`.
    pub falloff_width: f64,
    /// The unit antisolar vector (`direction`).
    pub antisolar: DVec3,
    /// The unit up vector, made perpendicular to the antisolar one.
    pub up: DVec3,
    /// `up × antisolar`, unit.
    pub right: DVec3,
    /// The colours across the bow, inner edge at 0 (a gradient along x in POV-Ray).
    pub map: Option<ColourMap>,
}

/// Every rainbow seen along unit direction `d` of a ray of `depth`, over the colour `c`
/// (POV-Ray `Trace::ComputeRainbow`): the rainbows the direction falls in are averaged.
/// `jitter` draws the next number in [0, 1) of the sequence that jitters a bow's colour
/// index, once for each jittered rainbow the direction falls in.
pub fn apply_rainbows(
    rainbows: &[Rainbow],
    d: DVec3,
    depth: f64,
    c: Vec3,
    jitter: impl FnMut() -> f64,
) -> Vec3 {
    rainbows_with_transmit(rainbows, d, depth, c, jitter).0
}

/// [`apply_rainbows`], with the factor the rainbows scale the ray's transmit by: the
/// product of `k·t` over the bows the ray falls in (`k` the attenuation, `t` the
/// colour's transmit), 1 when it falls in none (POV-Ray `ComputeRainbow`).
pub fn rainbows_with_transmit(
    rainbows: &[Rainbow],
    d: DVec3,
    depth: f64,
    c: Vec3,
    mut jitter: impl FnMut() -> f64,
) -> (Vec3, f32) {
    let mut sum = Vec3::ZERO;
    let mut transmit = 1.0f32;
    let mut n = 0u32;
    for r in rainbows.iter().rev() {
        let Some(map) = &r.map else { continue };
        if r.distance == 0.0 || r.width == 0.0 {
            continue;
        }
        let Some((angle, index)) = bow_position(r, d, &mut jitter) else {
            continue;
        };
        let cr = map.lookup(index);
        let fade = if r.falloff_width > 0.0 && angle > r.falloff_angle {
            let f = (angle - r.falloff_angle) / r.falloff_width;
            (3.0 - 2.0 * f) * f * f
        } else {
            0.0
        };
        let t = cr.transmit as f64;
        let k = (-depth / r.distance).exp().max(fade * (1.0 - t) + t);
        let ki = 1.0 - k;
        let f = cr.filter as f64 * ki;
        let add = |s: f32, c: f32, r: f32| {
            (s as f64 + (k * c as f64 * ((1.0 - f) + f * r as f64) + ki * r as f64)) as f32
        };
        sum = Vec3::new(
            add(sum.x, c.x, cr.rgb.x),
            add(sum.y, c.y, cr.rgb.y),
            add(sum.z, c.z, cr.rgb.z),
        );
        transmit = (f64::from(transmit) * (k * t)) as f32;
        n += 1;
    }
    if n == 0 {
        return (c, 1.0);
    }
    (sum * (1.0 / n as f32), transmit)
}

/// Where unit direction `d` falls in rainbow `r`: its angle from the bow's up vector
/// about the antisolar one, and its index across the bow (jittered), when it is inside
/// the arc, in front, and in the bow.
fn bow_position(r: &Rainbow, d: DVec3, jitter: &mut impl FnMut() -> f64) -> Option<(f64, f64)> {
    let x = d.dot(r.right);
    let mut y = d.dot(r.up);
    let l = x * x + y * y;
    if l > 0.0 {
        y /= l.sqrt();
    }
    let angle = y.acos().abs();
    if angle <= r.arc_angle {
        let dot = d.dot(r.antisolar);
        if dot >= 0.0 {
            let mut index = (dot.acos() - r.angle) / r.width;
            if r.jitter > 0.0 {
                index += (2.0 * jitter() - 1.0) * r.jitter;
            }
            if (0.0..=1.0 - EPSILON).contains(&index) {
                return Some((angle, index));
            }
        }
    }
    None
}

/// Everything outside the objects.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Atmosphere {
    /// The last `sky_sphere`, if any.
    pub sky_sphere: Option<SkySphere>,
    /// Fogs in scene order.
    pub fogs: Vec<Fog>,
    /// Rainbows in scene order.
    pub rainbows: Vec<Rainbow>,
}

impl Atmosphere {
    /// Whether a rainbow draws random numbers: then POV-Ray's image depends on the order
    /// rays are traced in, and blocks are rendered one after the other.
    pub fn draws_random_numbers(&self) -> bool {
        self.rainbows.iter().any(|r| r.jitter > 0.0)
    }
}
