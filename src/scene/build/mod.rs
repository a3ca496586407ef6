//! Syntax tree → [`Scene`]: applies defaults, composes transforms, chooses the gamma mode.

use glam::Vec3;

mod atmosphere;
mod files;
mod material;
mod object;

pub use files::FileResolver;

use super::Scene;
use super::camera::{Camera, CameraWarning};
use super::colour::Colour;
use super::light::LightSource;
use super::noise::NoiseGenerator;
use super::pattern::waves::DEFAULT_WAVES;
use super::settings::{GammaMode, GlobalSettings, WorkingGamma};
use super::texture::{Pigment, Texture};
use super::transform::Transform;
use crate::sdl::ast::*;
use crate::sdl::diagnostic::{Locate, SourceFile, SyntaxError, Warning};
use crate::sdl::token::Span;

/// The result of building: the scene and the warnings POV-Ray would print.
#[derive(Debug, Clone)]
pub struct Built {
    /// The resolved scene.
    pub scene: Scene,
    /// Non-fatal messages, parse warnings included.
    pub warnings: Vec<Warning>,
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
    let located: &dyn Locate = &sources;
    let mut warnings: Vec<Warning> = ast
        .warnings
        .iter()
        .map(|w| warning(located, w.span, &w.value))
        .collect();
    let mut camera = Camera::default();
    let mut lights = Vec::new();
    let mut objects = Vec::new();
    let mut background = ColourValue::default();
    let mut background_given = false;
    let mut atmosphere = super::atmosphere::Atmosphere::default();
    let mut assumed_gamma: Option<f64> = None;
    let mut settings = GlobalSettings::default();
    let mut noise_generator = NoiseGenerator::default();
    let mut number_of_waves = DEFAULT_WAVES;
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
        file: located,
        files,
        gamma: gamma_mode,
        geometry_only: false,
        light_groups: Default::default(),
        scene_lights: Default::default(),
    };

    for item in ast.items {
        match item.value {
            Item::Camera(items) => {
                check_look_at(file, &items)?;
                let (mut c, ws) = Camera::from_items(items.iter().map(|i| &i.value));
                // `normal { }` blocks add to the one before, as in a texture.
                for i in &items {
                    match &i.value {
                        CameraItem::Normal(n) => {
                            c.normal = Some(material::build_normal(&ctx, n, c.normal.take())?)
                        }
                        CameraItem::MeshCamera(m) => c.mesh = Some(build_mesh_camera(&ctx, m)?),
                        _ => {}
                    }
                }
                // The last `bokeh` pigment shapes the lens (`FocalBlurData`), read where
                // the scene is built, as POV-Ray reads it before the render.
                let bokeh = items.iter().rev().find_map(|i| match &i.value {
                    CameraItem::Bokeh(p) => Some(p),
                    _ => None,
                });
                if let (Some(Some(node)), Some(lens)) = (bokeh, c.focal_blur.as_mut()) {
                    let mut transform = Transform::IDENTITY;
                    let mut pigment =
                        material::build_pigment(&ctx, node, Pigment::default(), &mut transform)?;
                    resolve_pigment(&mut pigment, noise_generator, number_of_waves);
                    lens.use_bokeh(|u, v| {
                        crate::scene::colour::grey_level(
                            pigment.colour_at(glam::DVec3::new(u, v, 0.0)).rgb,
                        )
                    });
                }
                camera = c;
                for w in ws {
                    match w {
                        CameraWarning::SkyParallelToView => warnings.push(warning(
                            located,
                            item.span,
                            "camera looks along its sky vector; the right vector was kept",
                        )),
                        CameraWarning::NotPerpendicular => warnings.push(warning(
                            located,
                            item.span,
                            "camera vectors are not perpendicular; making look_at the last \
                             statement may help",
                        )),
                    }
                }
            }
            Item::LightSource(l) => {
                if let Some(o) = &l.looks_like {
                    let node = object::looks_like_node(&l, o, item.span);
                    object::build_object(&ctx, node, item.span, &mut objects, &mut warnings)?;
                }
                lights.push(object::build_light(&ctx, &l, item.span, &mut warnings)?);
            }
            Item::Object(o) => {
                object::build_object(&ctx, o, item.span, &mut objects, &mut warnings)?;
                lights.append(&mut ctx.scene_lights.borrow_mut());
            }
            Item::Background(c) => {
                background = c;
                background_given = true;
            }
            Item::SkySphere(node) => {
                if atmosphere.sky_sphere.is_some() {
                    // POV-Ray: "Only one sky-sphere allowed (last one will be used)."
                    warnings.push(warning(
                        located,
                        item.span,
                        "only one sky_sphere is allowed; the last one is used",
                    ));
                }
                atmosphere.sky_sphere = Some(atmosphere::build_sky_sphere(&ctx, &node)?);
            }
            Item::Fog(node) => atmosphere.fogs.push(atmosphere::build_fog(&node)),
            Item::Rainbow(node) => atmosphere.rainbows.push(atmosphere::build_rainbow(&node)),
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
                        GlobalSetting::IridWavelength(c) => {
                            settings.irid_wavelength =
                                Vec3::new(c[0] as f32, c[1] as f32, c[2] as f32)
                        }
                        GlobalSetting::NumberOfWaves(n) => {
                            number_of_waves = n.clamp(1.0, i32::MAX as f64) as u32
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
    settings.noise_generator = noise_generator;
    // Patterns without their own noise_generator use the scene's; ripples and waves the
    // scene's number_of_waves.
    for o in &mut objects {
        o.visit_textures(&mut |t| resolve_scene_settings(t, noise_generator, number_of_waves));
    }
    if let Some(sky) = &mut atmosphere.sky_sphere {
        for p in &mut sky.pigments {
            resolve_pigment(p, noise_generator, number_of_waves);
        }
    }
    if let Some(n) = &mut camera.normal {
        n.noise_generator.get_or_insert(noise_generator);
        n.waves = number_of_waves;
    }

    // Background: in 3.7 mode the colour is composited on black (rgb·(1 − transmit));
    // earlier modes drop filter and transmit.
    // With an alpha channel POV-Ray keeps the colour as given (filter and transmit
    // included); without a `background` it is transparent black.
    let background_alpha = if background_given {
        Colour::from_channels(background.0)
    } else {
        Colour::from_channels([0.0, 0.0, 0.0, 0.0, 1.0])
    };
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
            light_groups: ctx.light_groups.take(),
            objects,
            background: bg,
            background_alpha,
            atmosphere,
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

fn resolve_scene_settings(t: &mut Texture, scene: NoiseGenerator, waves: u32) {
    if let Some(tp) = &mut t.pattern {
        tp.pattern.noise_generator.get_or_insert(scene);
        tp.pattern.waves = waves;
    }
    resolve_pigment(&mut t.pigment, scene, waves);
    if let Some(n) = &mut t.normal {
        resolve_normal(n, scene, waves);
    }
}

/// The scene's noise generator and wave count for a normal and the normals of its map.
fn resolve_normal(n: &mut super::normal::Normal, scene: NoiseGenerator, waves: u32) {
    n.noise_generator.get_or_insert(scene);
    n.waves = waves;
    for (_, sub) in &mut n.map {
        resolve_normal(sub, scene, waves);
    }
}

/// The scene's noise generator and wave count for a pigment and the pigments of its map.
fn resolve_pigment(p: &mut Pigment, scene: NoiseGenerator, waves: u32) {
    if let Pigment::Pattern(pp) = p {
        pp.pattern.noise_generator.get_or_insert(scene);
        pp.pattern.waves = waves;
        if let super::texture::PigmentColours::Pigments(entries) = &mut pp.colours {
            for (_, sub) in entries {
                resolve_pigment(sub, scene, waves);
            }
        }
        if let super::pattern::PatternKind::PigmentPattern(sub) = &mut pp.pattern.kind {
            resolve_pigment(std::sync::Arc::make_mut(sub), scene, waves);
        }
    }
}

/// The global settings a pattern without its own uses: `noise_generator` and
/// `number_of_waves`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PatternSettings {
    /// The scene's noise generator (default 2).
    pub noise_generator: NoiseGenerator,
    /// The scene's `number_of_waves`.
    pub waves: u32,
}

impl Default for PatternSettings {
    fn default() -> Self {
        PatternSettings {
            noise_generator: NoiseGenerator::default(),
            waves: DEFAULT_WAVES,
        }
    }
}

/// What building an object needs besides its node.
struct BuildContext<'a> {
    file: &'a dyn Locate,
    files: &'a FileResolver<'a>,
    gamma: GammaMode,
    /// Build shapes only, leaving textures out (the language's object queries).
    geometry_only: bool,
    /// The lights of the `light_group`s built so far.
    light_groups: std::cell::RefCell<Vec<Vec<LightSource>>>,
    /// Lights written inside CSGs, not yet added to the scene's.
    scene_lights: std::cell::RefCell<Vec<LightSource>>,
}

/// The pigment of a pigment function (`function { pigment { … } }`), built while the scene
/// is parsed, as POV-Ray's `Parse_DeclareFunction` builds it (`Parse_Pigment`,
/// `Post_Pigment`); image files are looked for in the current folder.
pub fn function_pigment(
    node: &PigmentNode,
    sources: &dyn Locate,
    scene: PatternSettings,
) -> Result<Pigment, Box<SyntaxError>> {
    let files = FileResolver::default();
    let ctx = BuildContext {
        file: sources,
        files: &files,
        gamma: GammaMode::Legacy,
        geometry_only: false,
        light_groups: Default::default(),
        scene_lights: Default::default(),
    };
    let mut transform = Transform::IDENTITY;
    let mut p = material::build_pigment(&ctx, node, Pigment::default(), &mut transform)?;
    resolve_pigment(&mut p, scene.noise_generator, scene.waves);
    Ok(p)
}

/// The pattern of a pattern function (`function { pattern { … } }`, POV-Ray's
/// `Parse_PatternFunction`): a pattern with its modifiers and transforms, no colours. `span`
/// is the whole block, for the error when it names no pattern.
pub fn function_pattern(
    node: &PigmentNode,
    span: Span,
    sources: &dyn Locate,
    scene: PatternSettings,
) -> Result<super::texture::PatternPigment, Box<SyntaxError>> {
    let error = |span: Span, message: &str, label: &str| {
        Box::new(SyntaxError::new(sources, span, message.to_string(), label))
    };
    for item in &node.items {
        match &item.value {
            PigmentItem::Colour(_) | PigmentItem::ColourMap(_) => {
                return Err(error(
                    item.span,
                    "a pattern function takes a pattern, its modifiers and transforms, not colours",
                    "not in a pattern function",
                ));
            }
            PigmentItem::Pattern(PatternNode::ImageMap(_)) => {
                return Err(error(
                    item.span,
                    "image_map is a pigment: a pattern function cannot use it",
                    "not in a pattern function",
                ));
            }
            _ => {}
        }
    }
    match function_pigment(node, sources, scene)? {
        Pigment::Pattern(mut pp) => {
            // Block patterns give their raw colour index: POV-Ray sets their frequency
            // to 0 when it reads the pattern keyword.
            if pp.pattern.is_block() && pp.pattern.frequency == 1.0 {
                pp.pattern.frequency = 0.0;
            }
            Ok(*pp)
        }
        Pigment::Solid(_) => Err(error(
            span,
            "a pattern function needs a pattern (such as bozo, gradient y or checker)",
            "no pattern",
        )),
    }
}

/// The geometry of a declared object, as the language's object queries (`inside`,
/// `trace`, `min_extent`, `max_extent`) see it while the scene is parsed: its shapes with
/// every transform, CSG, clipping and bounding objects, no textures; spans are located in
/// `sources`.
pub fn object_geometry(
    node: &ObjectNode,
    sources: &dyn Locate,
) -> Result<super::Object, Box<SyntaxError>> {
    let files = FileResolver::default();
    let ctx = BuildContext {
        file: sources,
        files: &files,
        gamma: GammaMode::Legacy,
        geometry_only: true,
        light_groups: Default::default(),
        scene_lights: Default::default(),
    };
    object::geometry(&ctx, node.clone())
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
        Some((target, span)) if (target - location).length_squared() < 1.0e-10 => Err(Box::new(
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

/// A mesh camera's meshes, each with its transform (POV-Ray keeps them as objects).
fn build_mesh_camera(
    ctx: &BuildContext,
    node: &MeshCameraNode,
) -> Result<super::camera::MeshCamera, Box<SyntaxError>> {
    let mut meshes = Vec::new();
    for m in &node.meshes {
        let object = object::geometry(ctx, m.value.clone())?;
        match object.kind {
            super::object::ObjectKind::Shape(super::shape::Shape::Mesh(mesh)) => meshes.push(*mesh),
            _ => {
                return Err(Box::new(SyntaxError::new(
                    ctx.file,
                    m.span,
                    "a mesh camera needs a mesh or mesh2 here",
                    "not a mesh",
                )));
            }
        }
    }
    Ok(super::camera::MeshCamera {
        rays: node.rays,
        method: node.method,
        max_distance: node.max_distance,
        smooth: node.smooth,
        meshes,
    })
}

fn warning(file: &dyn Locate, span: Span, message: &str) -> Warning {
    Warning::new(file, span, message, "here")
}

pub(super) fn compose(ops: &[TransformOp]) -> Transform {
    ops.iter().fold(Transform::IDENTITY, |acc, op| {
        acc.then(&Transform::from_op(op))
    })
}
