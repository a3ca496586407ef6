//! Syntax tree → [`Scene`]: applies defaults, composes transforms, chooses the gamma mode.

use std::path::{Path, PathBuf};
use std::sync::Arc;

use glam::{DVec3, Vec3};

use super::camera::{Camera, CameraWarning};
use super::colour::Colour;
use super::image_map::{ImageOptions, Interpolation, MapType, decode_image};
use super::light::LightSource;
use super::mesh::Mesh;
use super::noise::{NoiseGenerator, Turbulence};
use super::normal::{Normal, NormalKind};
use super::pattern::{ColourMap, MapEntry, Pattern, PatternKind, Wave};
use super::settings::{GammaMode, GlobalSettings, WorkingGamma};
use super::shape::{Shape, Sphere, TransformKind};
use super::texture::{Finish, PatternPigment, Pigment, PigmentColours, Texture};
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

/// Where the files a scene names (image maps) are looked for: the scene's folder, the
/// current folder, the library paths, then a table of embedded files (matched by file
/// name), in that order. Absolute names are only read as they are.
#[derive(Debug, Clone, Copy, Default)]
pub struct FileResolver<'a> {
    /// Folder of the scene file, if it came from a file.
    pub base_dir: Option<&'a Path>,
    /// `+L` / `-L` folders.
    pub library_paths: &'a [PathBuf],
    /// Files compiled into the binary: (file name, contents).
    pub embedded: &'a [(&'a str, &'a [u8])],
    /// The rules a file must pass before it is read (`None`: any file).
    pub access: Option<&'a crate::file_access::FileAccess>,
}

impl FileResolver<'_> {
    /// The contents of the file `name`, or why it could not be read.
    pub fn read(&self, name: &str) -> Result<Vec<u8>, String> {
        let path = Path::new(name);
        let mut candidates: Vec<PathBuf> = Vec::new();
        if path.is_absolute() {
            candidates.push(path.to_path_buf());
        } else {
            if let Some(b) = self.base_dir {
                candidates.push(b.join(path));
            }
            candidates.push(path.to_path_buf());
            candidates.extend(self.library_paths.iter().map(|l| l.join(path)));
        }
        // The scene's own folder may be the current one: look there once.
        let mut seen = std::collections::HashSet::new();
        candidates.retain(|c| seen.insert(c.clone()));
        let mut first_error = None;
        for c in &candidates {
            if let Some(access) = self.access
                && c.is_file()
                && let Err(refusal) = access.check(c, crate::file_access::Access::Read)
            {
                first_error.get_or_insert_with(|| refusal.to_string());
                continue;
            }
            match std::fs::read(c) {
                Ok(b) => return Ok(b),
                Err(e) if e.kind() == std::io::ErrorKind::NotFound => {}
                Err(e) => {
                    first_error.get_or_insert_with(|| format!("{}: {e}", c.display()));
                }
            }
        }
        let base = path.file_name().and_then(|f| f.to_str()).unwrap_or(name);
        if let Some((_, bytes)) = self.embedded.iter().find(|(n, _)| *n == base || *n == name) {
            return Ok(bytes.to_vec());
        }
        Err(first_error.unwrap_or_else(|| {
            let places: Vec<String> = candidates.iter().map(|c| c.display().to_string()).collect();
            format!("file not found (looked for {})", places.join(", "))
        }))
    }
}

/// Resolves a parsed file into a scene; image files are looked for in the current folder.
pub fn build_scene(file: &SourceFile, ast: SceneFile) -> Result<Built, Box<SyntaxError>> {
    build_scene_with(file, ast, &FileResolver::default())
}

/// The source texts a parse read, for locating spans: the parse's own list, or the
/// scene file alone when the tree was made without one.
fn sources_of(file: &SourceFile, ast: &mut SceneFile) -> Vec<SourceFile> {
    let mut sources = std::mem::take(&mut ast.sources);
    if sources.is_empty() {
        sources.push(file.clone());
    }
    sources
}

/// Resolves a parsed file into a scene, reading image files through `files`.
pub fn build_scene_with(
    file: &SourceFile,
    mut ast: SceneFile,
    files: &FileResolver,
) -> Result<Built, Box<SyntaxError>> {
    let sources = sources_of(file, &mut ast);
    let file: &[SourceFile] = &sources;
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
    let mut noise_generator = NoiseGenerator::default();
    // Image maps are decoded for the gamma mode, which global_settings may set anywhere.
    for item in &ast.items {
        if let Item::GlobalSettings(list) = &item.value {
            for s in list {
                if let GlobalSetting::AssumedGamma(g) = s.value {
                    assumed_gamma = Some(g);
                }
            }
        }
    }
    let gamma_mode = gamma_mode(
        ast.version,
        ast.version_span,
        assumed_gamma,
        &mut warnings,
        file,
    );
    let ctx = BuildContext {
        file,
        files,
        gamma: gamma_mode,
    };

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
                if let Some(obj) = build_object(&ctx, o, item.span, &mut warnings)? {
                    objects.push(obj);
                }
            }
            Item::Background(c) => background = c,
            Item::GlobalSettings(list) => {
                for s in &list {
                    match s.value {
                        GlobalSetting::AssumedGamma(_) => {}
                        GlobalSetting::AmbientLight(c) => {
                            settings.ambient_light =
                                Vec3::new(c[0] as f32, c[1] as f32, c[2] as f32)
                        }
                        GlobalSetting::MaxTraceLevel(n) => {
                            settings.max_trace_level = (n as i64).clamp(1, 256) as u32
                        }
                        GlobalSetting::AdcBailout(b) => settings.adc_bailout = b,
                        GlobalSetting::NoiseGenerator(n) => {
                            noise_generator =
                                NoiseGenerator::from_number(n as i64).unwrap_or_default()
                        }
                    }
                }
            }
        }
    }

    if objects.is_empty() {
        // POV-Ray: "Parse Warning: No objects in scene."
        let end = file[0].text.len();
        warnings.push(Warning::new(
            file,
            Span::new(end, end),
            "no objects in scene",
            "the file ends without an object",
        ));
    }

    settings.gamma = gamma_mode;
    // Patterns without their own noise_generator use the scene's.
    for o in &mut objects {
        resolve_noise(&mut o.texture, noise_generator);
    }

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

/// The gamma mode (POV-Ray 3.7): without `#version` the effective version is 3.62.
fn gamma_mode(
    version: Option<f64>,
    version_span: Span,
    assumed_gamma: Option<f64>,
    warnings: &mut Vec<Warning>,
    file: &[SourceFile],
) -> GammaMode {
    let version = version.unwrap_or(3.62);
    let working = |g: f64| {
        if g < 0.0 {
            WorkingGamma::Srgb
        } else {
            WorkingGamma::Power(g)
        }
    };
    match (version >= 3.7, assumed_gamma) {
        (true, g) => {
            if g.is_none() {
                warnings.push(Warning::new(
                    file,
                    version_span,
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
    }
}

fn resolve_noise(t: &mut Texture, scene: NoiseGenerator) {
    if let Pigment::Pattern(pp) = &mut t.pigment {
        pp.pattern.noise_generator.get_or_insert(scene);
    }
    if let Some(n) = &mut t.normal {
        n.noise_generator.get_or_insert(scene);
    }
}

/// What building an object needs besides its node.
struct BuildContext<'a> {
    file: &'a [SourceFile],
    files: &'a FileResolver<'a>,
    gamma: GammaMode,
}

/// POV-Ray refuses a camera whose `look_at` point is its location (there is no view
/// direction); the location that counts is the last one given.
fn check_look_at(
    file: &[SourceFile],
    items: &[Spanned<CameraItem>],
) -> Result<(), Box<SyntaxError>> {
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

fn warning(file: &[SourceFile], span: Span, message: &str) -> Warning {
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
        TransformOp::Scale(_) | TransformOp::Matrix(_) => TransformKind::Other,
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
    ctx: &BuildContext,
    o: ObjectNode,
    span: Span,
    warnings: &mut Vec<Warning>,
) -> Result<Option<Object>, Box<SyntaxError>> {
    let file = ctx.file;
    let mut texture_list = Vec::new();
    // What textures start from: the `#default` in effect where the object was written.
    let base = match &o.default_texture {
        Some(d) => build_texture(ctx, d, Texture::default())?,
        None => Texture::default(),
    };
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
                .map(|t| {
                    build_texture(ctx, t, base.clone()).map(|mut tex| {
                        tex.finalize();
                        tex
                    })
                })
                .collect::<Result<Vec<_>, _>>()?;
            let (mesh, report) = Mesh::from_mesh2(std::sync::Arc::unwrap_or_clone(m));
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
    let mut texture = base.clone();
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
                texture = build_texture(ctx, t, base.clone())?;
                has_texture = true;
            }
            ObjectModifier::Pigment(p) => {
                texture.uv_mapping |= uses_uv_mapping(p);
                texture.pigment =
                    build_pigment(ctx, p, texture.pigment, &mut texture.pigment_transform)?;
                has_texture = true;
            }
            ObjectModifier::Normal(n) => {
                texture.normal = Some(build_normal(n, texture.normal));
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
                // Object transforms also move the textures already attached, except those
                // mapped by the surface's (u, v), which move with it by construction.
                if has_texture && !texture.uv_mapping {
                    texture.apply_transform(&t);
                }
                for tex in texture_list.iter_mut().filter(|t| !t.uv_mapping) {
                    tex.apply_transform(&t);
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
    if !matches!(shape, Shape::Mesh(_))
        && (texture.uv_mapping || texture_list.iter().any(|t| t.uv_mapping))
    {
        return Err(Box::new(SyntaxError::new(
            file,
            span,
            "`uv_mapping` is supported on meshes (their uv_vectors) only so far",
            "uv_mapping on a shape without uv coordinates",
        )));
    }
    texture.finalize();
    Ok(Some(Object {
        shape,
        texture,
        texture_list,
        no_shadow,
    }))
}

/// True when a pigment block says `uv_mapping`.
fn uses_uv_mapping(p: &PigmentNode) -> bool {
    p.items.iter().any(|i| i.value == PigmentItem::UvMapping)
}

fn build_texture(
    ctx: &BuildContext,
    t: &TextureNode,
    mut tex: Texture,
) -> Result<Texture, Box<SyntaxError>> {
    for item in &t.items {
        match &item.value {
            TextureItem::Pigment(p) => {
                tex.uv_mapping |= uses_uv_mapping(p);
                tex.pigment = build_pigment(ctx, p, tex.pigment, &mut tex.pigment_transform)?
            }
            TextureItem::Normal(n) => tex.normal = Some(build_normal(n, tex.normal)),
            TextureItem::Finish(f) => tex.finish = build_finish(f, tex.finish),
            TextureItem::Transform(op) => tex.apply_transform(&Transform::from_op(op)),
            TextureItem::UvMapping => tex.uv_mapping = true,
        }
    }
    Ok(tex)
}

/// A parsed number kept in single precision, as POV-Ray 3.7 stores it (`SNGL` fields:
/// a pattern's `frequency`, `phase`, `agate_turb` and brick `mortar`, turbulence `omega`
/// and `lambda`, a normal's amount); the value is then used in double-precision
/// arithmetic like any other.
fn single(v: f64) -> f64 {
    v as f32 as f64
}

/// Pattern modifiers shared by pigments and normals.
#[derive(Default)]
struct Modifiers {
    turbulence: Option<Turbulence>,
    frequency: Option<f64>,
    phase: Option<f64>,
    wave: Option<Wave>,
    noise_generator: Option<NoiseGenerator>,
    brick_size: Option<DVec3>,
    mortar: Option<f64>,
    agate_turb: Option<f64>,
}

impl Modifiers {
    fn apply(&mut self, m: &PatternModifier) {
        let turb = || Turbulence::default();
        match *m {
            PatternModifier::Turbulence(v) => self.turbulence.get_or_insert_with(turb).amount = v,
            PatternModifier::Octaves(v) => {
                self.turbulence.get_or_insert_with(turb).octaves = (v as i64).clamp(1, 10) as u32
            }
            PatternModifier::Omega(v) => self.turbulence.get_or_insert_with(turb).omega = single(v),
            PatternModifier::Lambda(v) => {
                self.turbulence.get_or_insert_with(turb).lambda = single(v)
            }
            PatternModifier::Frequency(v) => self.frequency = Some(single(v)),
            PatternModifier::Phase(v) => self.phase = Some(single(v)),
            PatternModifier::NoiseGenerator(n) => {
                self.noise_generator = NoiseGenerator::from_number(n as i64)
            }
            PatternModifier::Wave(w) => {
                self.wave = Some(match w {
                    WaveNode::Ramp => Wave::Ramp,
                    WaveNode::Triangle => Wave::Triangle,
                    WaveNode::Sine => Wave::Sine,
                    WaveNode::Scallop => Wave::Scallop,
                    WaveNode::Cubic => Wave::Cubic,
                })
            }
            PatternModifier::BrickSize(v) => self.brick_size = Some(v),
            PatternModifier::Mortar(v) => self.mortar = Some(single(v)),
            PatternModifier::AgateTurb(v) => self.agate_turb = Some(single(v)),
        }
    }

    fn pattern(&self, mut kind: PatternKind) -> Pattern {
        match &mut kind {
            PatternKind::Brick { size, mortar } => {
                *size = self.brick_size.unwrap_or(*size);
                *mortar = self.mortar.unwrap_or(*mortar);
            }
            PatternKind::Agate { turb } => *turb = self.agate_turb.unwrap_or(*turb),
            _ => {}
        }
        let mut p = Pattern::new(kind);
        p.turbulence = self.turbulence;
        p.frequency = self.frequency.unwrap_or(1.0);
        p.phase = self.phase.unwrap_or(0.0);
        if let Some(w) = self.wave {
            p.wave = w;
        }
        p.noise_generator = self.noise_generator;
        p
    }
}

fn syntax(ctx: &BuildContext, span: Span, message: String, label: &str) -> Box<SyntaxError> {
    Box::new(SyntaxError::new(ctx.file, span, message, label))
}

/// Builds `pigment { }` over the current pigment `pig`, whose accumulated transform is
/// `transform`: POV-Ray changes the pigment in place, so the block's transforms come after
/// the ones already applied.
fn build_pigment(
    ctx: &BuildContext,
    p: &PigmentNode,
    pig: Pigment,
    transform: &mut Transform,
) -> Result<Pigment, Box<SyntaxError>> {
    let mut solid = match &pig {
        Pigment::Solid(c) => Some(*c),
        Pigment::Pattern(_) => None,
    };
    let mut pattern: Option<&PatternNode> = None;
    let mut map: Option<(&Vec<(f64, ColourValue)>, Span)> = None;
    let mut mods = Modifiers::default();
    let mut own = Transform::IDENTITY;
    for item in &p.items {
        match &item.value {
            PigmentItem::Colour(c) => {
                solid = Some(Colour::from_channels(c.0));
                pattern = None;
            }
            PigmentItem::Pattern(n) => pattern = Some(n),
            PigmentItem::ColourMap(m) => map = Some((m, item.span)),
            PigmentItem::Modifier(m) => mods.apply(m),
            // Recorded on the texture by the callers (`uses_uv_mapping`).
            PigmentItem::UvMapping => {}
            PigmentItem::Transform(op) => own = own.then(&Transform::from_op(op)),
        }
    }
    *transform = transform.then(&own);
    let Some(node) = pattern else {
        if let Some((_, span)) = map {
            return Err(syntax(
                ctx,
                span,
                "a color_map needs a pattern such as gradient, bozo or marble".into(),
                "no pattern",
            ));
        }
        // A solid colour looks the same however it is moved or warped.
        return Ok(match solid {
            Some(c) => Pigment::Solid(c),
            None => pig,
        });
    };
    let list = |given: &Vec<ColourValue>, defaults: &[[f32; 3]]| -> Vec<Colour> {
        defaults
            .iter()
            .enumerate()
            .map(|(i, d)| match given.get(i) {
                Some(c) => Colour::from_channels(c.0),
                None => Colour::rgb(d[0], d[1], d[2]),
            })
            .collect()
    };
    let (kind, colours) = match node {
        PatternNode::Checker(c) => (
            PatternKind::Checker,
            PigmentColours::List(list(c, &[[0.0, 0.0, 1.0], [0.0, 1.0, 0.0]])),
        ),
        PatternNode::Hexagon(c) => (
            PatternKind::Hexagon,
            PigmentColours::List(list(
                c,
                &[[0.0, 0.0, 1.0], [0.0, 1.0, 0.0], [1.0, 0.0, 0.0]],
            )),
        ),
        PatternNode::Brick(c) => (
            PatternKind::Brick {
                size: DVec3::new(8.0, 3.0, 4.5),
                mortar: 0.5,
            },
            PigmentColours::List(list(c, &[[0.5, 0.5, 0.5], [0.6, 0.15, 0.15]])),
        ),
        PatternNode::ImageMap(im) => {
            let bytes = ctx.files.read(&im.file).map_err(|e| {
                syntax(
                    ctx,
                    im.file_span,
                    format!("cannot read image file \"{}\": {e}", im.file),
                    "image file",
                )
            })?;
            let options = ImageOptions {
                map_type: match im.map_type.map(|v| v as i64) {
                    Some(1) => MapType::Spherical,
                    Some(2) => MapType::Cylindrical,
                    Some(5) => MapType::Torus,
                    _ => MapType::Planar,
                },
                interpolation: match im.interpolate.map(|v| v as i64) {
                    Some(2) => Interpolation::Bilinear,
                    Some(4) => Interpolation::NormalisedDistance,
                    _ => Interpolation::Nearest,
                },
                once: im.once,
                filter_all: im.filter_all.map(|v| v as f32),
                transmit_all: im.transmit_all.map(|v| v as f32),
            };
            let img = decode_image(&bytes, &im.format, ctx.gamma, options).map_err(|e| {
                syntax(
                    ctx,
                    im.file_span,
                    format!(
                        "cannot decode image file \"{}\" as {}: {e}",
                        im.file, im.format
                    ),
                    "image file",
                )
            })?;
            (PatternKind::Image, PigmentColours::Image(Arc::new(img)))
        }
        other => {
            let kind = match other {
                PatternNode::Bozo => PatternKind::Bozo,
                PatternNode::Spotted => PatternKind::Spotted,
                PatternNode::Granite => PatternKind::Granite,
                PatternNode::Marble => PatternKind::Marble,
                PatternNode::Agate => PatternKind::Agate { turb: 1.0 },
                // POV-Ray normalises the gradient vector.
                PatternNode::Gradient(v) => PatternKind::Gradient(*v / v.length()),
                _ => unreachable!("block patterns and image maps are handled above"),
            };
            let m = match map {
                Some((entries, _)) => ColourMap(
                    entries
                        .iter()
                        .map(|(v, c)| MapEntry {
                            value: *v as f32,
                            colour: Colour::from_channels(c.0),
                        })
                        .collect(),
                ),
                None => ColourMap::default_for(kind),
            };
            (kind, PigmentColours::Map(m))
        }
    };
    if let (Some((_, mspan)), PigmentColours::List(_) | PigmentColours::Image(_)) = (map, &colours)
    {
        return Err(syntax(
            ctx,
            mspan,
            "a color_map cannot be used with checker, hexagon, brick or image_map".into(),
            "not allowed here",
        ));
    }
    Ok(Pigment::Pattern(Box::new(PatternPigment {
        pattern: mods.pattern(kind),
        colours,
        transform: *transform,
    })))
}

fn build_normal(n: &NormalNode, prev: Option<Normal>) -> Normal {
    let mut normal = prev.unwrap_or_else(|| Normal::new(NormalKind::Bumps));
    let mut mods = Modifiers::default();
    let mut own = Transform::IDENTITY;
    for item in &n.items {
        match &item.value {
            NormalItem::Pattern(k, amount) => {
                normal.kind = match k {
                    NormalPatternNode::Bumps => NormalKind::Bumps,
                    NormalPatternNode::Dents => NormalKind::Dents,
                    NormalPatternNode::Wrinkles => NormalKind::Wrinkles,
                    NormalPatternNode::Ripples => NormalKind::Ripples,
                    NormalPatternNode::Waves => NormalKind::Waves,
                    NormalPatternNode::Value(v) => NormalKind::Pattern(match v {
                        PatternNode::Bozo => PatternKind::Bozo,
                        PatternNode::Spotted => PatternKind::Spotted,
                        PatternNode::Granite => PatternKind::Granite,
                        PatternNode::Marble => PatternKind::Marble,
                        _ => PatternKind::Agate { turb: 1.0 },
                    }),
                };
                if let Some(a) = amount {
                    normal.amount = single(*a);
                }
            }
            NormalItem::BumpSize(a) => normal.amount = single(*a),
            NormalItem::NoBumpScale => normal.no_bump_scale = true,
            NormalItem::Modifier(m) => mods.apply(m),
            NormalItem::Transform(op) => own = own.then(&Transform::from_op(op)),
        }
    }
    if mods.turbulence.is_some() {
        normal.turbulence = mods.turbulence;
    }
    if let Some(f) = mods.frequency {
        normal.frequency = f;
    }
    if let Some(p) = mods.phase {
        normal.phase = p;
    }
    if mods.noise_generator.is_some() {
        normal.noise_generator = mods.noise_generator;
    }
    normal.transform = normal.transform.then(&own);
    normal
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
