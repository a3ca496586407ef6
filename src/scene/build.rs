//! Syntax tree → [`Scene`]: applies defaults, composes transforms, chooses the gamma mode.

use glam::{DVec3, Vec3};

use super::camera::{Camera, CameraWarning};
use super::colour::Colour;
use super::light::LightSource;
use super::mesh::Mesh;
use super::settings::{GammaMode, GlobalSettings, WorkingGamma};
use super::shape::{Shape, Sphere, TransformKind};
use super::texture::{Finish, Pigment, Texture};
use super::transform::Transform;
use super::triangle::{Degenerate, Triangle};
use super::{Object, Scene};
use crate::sdl::ast::*;
use crate::sdl::diagnostic::{SourceFile, SyntaxError, Warning};
use crate::sdl::token::Span;

/// The result of building: the scene and the warnings POV-Ray would print.
#[derive(Debug, Clone)]
pub struct Built {
    /// The resolved scene.
    pub scene: Scene,
    /// Non-fatal messages, parse warnings included.
    pub warnings: Vec<Warning>,
}

/// Resolves a parsed file into a scene.
pub fn build_scene(file: &SourceFile, ast: SceneFile) -> Result<Built, Box<SyntaxError>> {
    let mut warnings: Vec<Warning> = ast
        .warnings
        .iter()
        .map(|w| warning(file, w.span, &w.value))
        .collect();
    let mut camera = Camera::default();
    let mut lights = Vec::new();
    let mut objects = Vec::new();
    let mut background = ColourValue::default();
    let mut assumed_gamma: Option<f64> = None;
    let mut settings = GlobalSettings::default();

    for item in ast.items {
        match item.value {
            Item::Camera(items) => {
                check_look_at(file, &items)?;
                let (c, ws) = Camera::from_items(items.iter().map(|i| &i.value));
                camera = c;
                for w in ws {
                    match w {
                        CameraWarning::SkyParallelToView => warnings.push(warning(
                            file,
                            item.span,
                            "camera looks along its sky vector; the right vector was kept",
                        )),
                    }
                }
            }
            Item::LightSource(l) => lights.push(build_light(&l)),
            Item::Object(o) => {
                if let Some(obj) = build_object(file, o, item.span, &mut warnings)? {
                    objects.push(obj);
                }
            }
            Item::Background(c) => background = c,
            Item::GlobalSettings(list) => {
                for s in &list {
                    match s.value {
                        GlobalSetting::AssumedGamma(g) => assumed_gamma = Some(g),
                        GlobalSetting::AmbientLight(c) => {
                            settings.ambient_light =
                                Vec3::new(c[0] as f32, c[1] as f32, c[2] as f32)
                        }
                        GlobalSetting::MaxTraceLevel(n) => {
                            settings.max_trace_level = (n as i64).clamp(1, 256) as u32
                        }
                        GlobalSetting::AdcBailout(b) => settings.adc_bailout = b,
                    }
                }
            }
        }
    }

    if objects.is_empty() {
        // POV-Ray: "Parse Warning: No objects in scene."
        let end = file.text.len();
        warnings.push(Warning::new(
            file,
            Span::new(end, end),
            "no objects in scene",
            "the file ends without an object",
        ));
    }

    // Gamma mode (POV-Ray 3.7): without `#version` the effective version is 3.62.
    let version = ast.version.unwrap_or(3.62);
    let working = |g: f64| {
        if g < 0.0 {
            WorkingGamma::Srgb
        } else {
            WorkingGamma::Power(g)
        }
    };
    settings.gamma = match (version >= 3.7, assumed_gamma) {
        (true, g) => {
            if g.is_none() {
                warnings.push(Warning::new(
                    file,
                    ast.version_span,
                    "assumed_gamma is not set in this 3.7 scene; using 1.0",
                    "3.7 scene without assumed_gamma",
                ));
            }
            GammaMode::Assumed37(working(g.unwrap_or(1.0)))
        }
        (false, Some(g)) => GammaMode::Assumed36(working(g)),
        (false, None) => {
            warnings.push(Warning::new(
                file,
                Span::new(0, 0),
                "no assumed_gamma and no `#version 3.7`: gamma correction is off, as \
                 POV-Ray does for scenes older than 3.7",
                "no #version or assumed_gamma in this file",
            ));
            GammaMode::Legacy
        }
    };

    // Background: in 3.7 mode the colour is composited on black (rgb·(1 − transmit));
    // earlier modes drop filter and transmit.
    let mut bg = Colour::from_channels(background.0);
    if !settings.gamma.pre_37() {
        bg.rgb *= 1.0 - bg.transmit;
    }
    bg.filter = 0.0;
    bg.transmit = 0.0;

    Ok(Built {
        scene: Scene {
            camera,
            lights,
            objects,
            background: bg,
            settings,
        },
        warnings,
    })
}

/// POV-Ray refuses a camera whose `look_at` point is its location (there is no view
/// direction); the location that counts is the last one given.
fn check_look_at(file: &SourceFile, items: &[Spanned<CameraItem>]) -> Result<(), Box<SyntaxError>> {
    let mut location = Camera::default().location;
    let mut look_at = None;
    for item in items {
        match item.value {
            CameraItem::Location(v) => location = v,
            CameraItem::LookAt(v) => look_at = Some((v, item.span)),
            _ => {}
        }
    }
    match look_at {
        Some((target, span)) if target == location => Err(Box::new(
            SyntaxError::new(
                file,
                span,
                "camera location and look_at point must be different",
                "same point as the camera location",
            )
            .with_help("POV-Ray stops with the same parse error"),
        )),
        _ => Ok(()),
    }
}

fn warning(file: &SourceFile, span: Span, message: &str) -> Warning {
    Warning::new(file, span, message, "here")
}

fn build_light(l: &LightSourceNode) -> LightSource {
    let t = compose(&l.transforms);
    let c = l.colour.0;
    LightSource {
        location: t.point(l.location),
        colour: Vec3::new(c[0] as f32, c[1] as f32, c[2] as f32),
        fade_distance: l.fade_distance.unwrap_or(0.0),
        fade_power: l.fade_power.unwrap_or(0.0),
        shadowless: l.shadowless,
    }
}

fn compose(ops: &[TransformOp]) -> Transform {
    ops.iter().fold(Transform::IDENTITY, |acc, op| {
        acc.then(&Transform::from_op(op))
    })
}

fn transform_kind(op: &TransformOp) -> TransformKind {
    match *op {
        TransformOp::Translate(_) => TransformKind::Translate,
        TransformOp::Rotate(_) => TransformKind::Rotate,
        TransformOp::Scale(s) if s.x == s.y && s.y == s.z => TransformKind::UniformScale(s.x),
        TransformOp::Scale(_) => TransformKind::Other,
    }
}

/// The geometry of an object while its modifiers are applied.
enum PendingShape {
    Sphere(Sphere),
    Triangle {
        points: [DVec3; 3],
        normals: Option<[DVec3; 3]>,
    },
    Mesh(Box<Mesh>),
}

fn build_object(
    file: &SourceFile,
    o: ObjectNode,
    span: Span,
    warnings: &mut Vec<Warning>,
) -> Result<Option<Object>, Box<SyntaxError>> {
    let mut texture_list = Vec::new();
    let mut shape = match o.shape {
        ShapeNode::Sphere { center, radius } => PendingShape::Sphere(Sphere::new(center, radius)),
        ShapeNode::Triangle { points } => PendingShape::Triangle {
            points,
            normals: None,
        },
        ShapeNode::SmoothTriangle { points, normals } => {
            // Vertex normals are normalised when parsed; a zero one makes the triangle
            // degenerate.
            if normals.iter().any(|n| n.length() == 0.0) {
                warnings.push(warning(
                    file,
                    span,
                    "smooth_triangle with a zero normal is skipped",
                ));
                return Ok(None);
            }
            PendingShape::Triangle {
                points,
                normals: Some(normals.map(|n| n.normalize())),
            }
        }
        ShapeNode::Mesh(m) => {
            let (mesh, report) = Mesh::from_triangles(&m.triangles, m.inside_vector);
            if report.degenerate > 0 {
                warnings.push(warning(
                    file,
                    span,
                    &format!(
                        "{} degenerate triangle(s) in mesh skipped",
                        report.degenerate
                    ),
                ));
            }
            if mesh.triangles.is_empty() {
                return Err(Box::new(SyntaxError::new(
                    file,
                    span,
                    "this mesh has no triangle with a non-zero area",
                    "empty mesh",
                )));
            }
            PendingShape::Mesh(Box::new(mesh))
        }
        ShapeNode::Mesh2(m) => {
            texture_list = m
                .textures
                .iter()
                .map(|t| build_texture(t, Texture::default()))
                .collect();
            let (mesh, report) = Mesh::from_mesh2(*m);
            if report.degenerate > 0 {
                warnings.push(warning(
                    file,
                    span,
                    &format!("{} degenerate face(s) in mesh2 skipped", report.degenerate),
                ));
            }
            if mesh.triangles.is_empty() {
                return Err(Box::new(SyntaxError::new(
                    file,
                    span,
                    "this mesh2 has no face with a non-zero area",
                    "empty mesh",
                )));
            }
            PendingShape::Mesh(Box::new(mesh))
        }
    };
    let mut texture = Texture::default();
    let mut has_texture = false;
    let mut no_shadow = false;
    for m in &o.modifiers {
        match &m.value {
            ObjectModifier::Texture(t) => {
                if has_texture {
                    return Err(Box::new(SyntaxError::new(
                        file,
                        m.span,
                        "layered textures (a second `texture` in one object) are not supported yet",
                        "second texture",
                    )));
                }
                texture = build_texture(t, Texture::default());
                has_texture = true;
            }
            ObjectModifier::Pigment(p) => {
                texture.pigment = build_pigment(p, texture.pigment);
                has_texture = true;
            }
            ObjectModifier::Finish(f) => {
                texture.finish = build_finish(f, texture.finish);
                has_texture = true;
            }
            ObjectModifier::Transform(op) => {
                let t = Transform::from_op(op);
                match &mut shape {
                    PendingShape::Sphere(s) => s.transform(&t, transform_kind(op)),
                    PendingShape::Triangle { points, normals } => {
                        let scale = match op {
                            TransformOp::Scale(s) => Some(*s),
                            _ => None,
                        };
                        Triangle::transform_vertices(points, normals, &t, scale);
                    }
                    PendingShape::Mesh(mesh) => mesh.transform(&t),
                }
                // Object transforms also move the textures already attached.
                if has_texture {
                    texture.transform = texture.transform.then(&t);
                }
                for tex in &mut texture_list {
                    tex.transform = tex.transform.then(&t);
                }
            }
            ObjectModifier::NoShadow => no_shadow = true,
        }
    }
    let shape = match shape {
        PendingShape::Sphere(s) => Shape::Sphere(s),
        PendingShape::Mesh(m) => Shape::Mesh(m),
        PendingShape::Triangle { points, normals } => match Triangle::new(points, normals) {
            Ok(t) => Shape::Triangle(t),
            Err(Degenerate::ZeroArea) => {
                warnings.push(warning(
                    file,
                    span,
                    "degenerate triangle (zero area) skipped",
                ));
                return Ok(None);
            }
            // POV-Ray never hits such a smooth_triangle; it is kept out silently there too.
            Err(Degenerate::NormalsDisagree) => {
                warnings.push(warning(
                    file,
                    span,
                    "smooth_triangle whose normals point to both sides of it is invisible (as in POV-Ray)",
                ));
                return Ok(None);
            }
        },
    };
    Ok(Some(Object {
        shape,
        texture,
        texture_list,
        no_shadow,
    }))
}

fn build_texture(t: &TextureNode, mut tex: Texture) -> Texture {
    for item in &t.items {
        match &item.value {
            TextureItem::Pigment(p) => tex.pigment = build_pigment(p, tex.pigment),
            TextureItem::Finish(f) => tex.finish = build_finish(f, tex.finish),
            TextureItem::Transform(op) => {
                tex.transform = tex.transform.then(&Transform::from_op(op))
            }
        }
    }
    tex
}

fn build_pigment(p: &PigmentNode, mut pig: Pigment) -> Pigment {
    for item in &p.items {
        match &item.value {
            PigmentItem::Colour(c) => pig = Pigment::Solid(Colour::from_channels(c.0)),
            // A solid colour looks the same however it is moved.
            PigmentItem::Transform(_) => {}
        }
    }
    pig
}

fn rgb32(c: [f64; 3]) -> Vec3 {
    Vec3::new(c[0] as f32, c[1] as f32, c[2] as f32)
}

fn build_finish(f: &FinishNode, mut fin: Finish) -> Finish {
    for item in &f.items {
        match item.value {
            FinishItem::Ambient(c) => fin.ambient = rgb32(c),
            FinishItem::Emission(c) => fin.emission = rgb32(c),
            FinishItem::Diffuse(v) => fin.diffuse = v as f32,
            FinishItem::Brilliance(v) => fin.brilliance = v as f32,
            FinishItem::Phong(v) => fin.phong = v as f32,
            FinishItem::PhongSize(v) => fin.phong_size = v as f32,
            FinishItem::Specular(v) => fin.specular = v as f32,
            FinishItem::Roughness(v) => fin.specular_exponent = (1.0 / v) as f32,
            FinishItem::Metallic(v) => fin.metallic = v as f32,
        }
    }
    fin
}
