//! The syntax tree the parser produces: one node per scene statement, with every expression
//! already evaluated (POV-Ray evaluates `#declare` and expressions while it parses) and every
//! node carrying the span it came from, so that the scene builder can point at it.

use glam::DVec3;

use super::token::Span;

/// A value with the source span it was read from.
#[derive(Debug, Clone, PartialEq)]
pub struct Spanned<T> {
    /// The value.
    pub value: T,
    /// Where it was written.
    pub span: Span,
}

impl<T> Spanned<T> {
    /// Pairs a value with its span.
    pub fn new(value: T, span: Span) -> Self {
        Spanned { value, span }
    }
}

/// A five-channel POV-Ray colour as written: red, green, blue, filter, transmit.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct ColourValue(pub [f64; 5]);

impl ColourValue {
    /// An opaque colour from red, green and blue.
    pub fn rgb(r: f64, g: f64, b: f64) -> Self {
        ColourValue([r, g, b, 0.0, 0.0])
    }
}

/// A parsed scene file.
#[derive(Debug, Clone, Default)]
pub struct SceneFile {
    /// Top-level statements in source order.
    pub items: Vec<Spanned<Item>>,
    /// The last `#version` value, if any (POV-Ray's language version).
    pub version: Option<f64>,
    /// Where `#version` was written (the start of the file when it was not).
    pub version_span: Span,
    /// Non-fatal messages produced while parsing (POV-Ray's warnings).
    pub warnings: Vec<Spanned<String>>,
    /// What `#debug` wrote.
    pub debug: String,
    /// Every source text read (the scene file first, then include files), indexed by
    /// the file id of the spans.
    pub sources: Vec<crate::sdl::diagnostic::SourceFile>,
}

/// A top-level statement.
#[derive(Debug, Clone, PartialEq)]
pub enum Item {
    /// `camera { ... }`
    Camera(Vec<Spanned<CameraItem>>),
    /// `light_source { ... }`
    LightSource(LightSourceNode),
    /// A finite or infinite object (`sphere { ... }`, ...).
    Object(ObjectNode),
    /// `global_settings { ... }`
    GlobalSettings(Vec<Spanned<GlobalSetting>>),
    /// `background { colour }`
    Background(ColourValue),
    /// `sky_sphere { }`
    SkySphere(SkySphereNode),
    /// `fog { }`
    Fog(FogNode),
    /// `rainbow { }`
    Rainbow(RainbowNode),
}

/// `sky_sphere { pigment { } … emission C transforms }` (POV-Ray `Parse_Skysphere`).
#[derive(Debug, Clone, PartialEq, Default)]
pub struct SkySphereNode {
    /// The layers, bottom first.
    pub pigments: Vec<Spanned<PigmentNode>>,
    /// `emission C` (red, green, blue), default white.
    pub emission: Option<[f64; 3]>,
    /// Transforms of the whole sky, in order.
    pub transforms: Vec<TransformOp>,
}

/// `fog { }` (POV-Ray `Parse_Fog`), with its defaults filled in (`Create_Fog`).
#[derive(Debug, Clone, PartialEq)]
pub struct FogNode {
    /// `fog_type`: 1 constant, 2 ground fog (anything else behaves as 1).
    pub fog_type: i64,
    /// `distance` (default 0: the fog has no effect).
    pub distance: f64,
    /// `color` with filter and transmit.
    pub colour: ColourValue,
    /// `fog_alt`.
    pub alt: f64,
    /// `fog_offset`.
    pub offset: f64,
    /// `turb_depth` (default 0.5).
    pub turb_depth: f64,
    /// `up`, already transformed (normalised when the fog is built).
    pub up: DVec3,
    /// `turbulence`, `octaves`, `omega`, `lambda`: the turbulence, once any is given.
    pub turbulence: Option<FogTurbulence>,
}

impl Default for FogNode {
    fn default() -> Self {
        FogNode {
            fog_type: 1,
            distance: 0.0,
            colour: ColourValue::default(),
            alt: 0.0,
            offset: 0.0,
            turb_depth: 0.5,
            up: DVec3::Y,
            turbulence: None,
        }
    }
}

/// A fog's turbulence (POV-Ray's classic turbulence warp, defaults 6, 0.5, 2).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FogTurbulence {
    /// `turbulence V`.
    pub amount: DVec3,
    /// `octaves N`, clamped to 1..=10.
    pub octaves: i64,
    /// `omega W`.
    pub omega: f64,
    /// `lambda L`.
    pub lambda: f64,
}

impl Default for FogTurbulence {
    fn default() -> Self {
        FogTurbulence {
            amount: DVec3::ZERO,
            octaves: 6,
            omega: 0.5,
            lambda: 2.0,
        }
    }
}

/// `rainbow { }` (POV-Ray `Parse_Rainbow`), with the values as written: angles in
/// degrees, vectors not yet normalised.
#[derive(Debug, Clone, PartialEq)]
pub struct RainbowNode {
    /// `angle` in degrees.
    pub angle: f64,
    /// `width` in degrees.
    pub width: f64,
    /// `distance` (default 1e7).
    pub distance: f64,
    /// `jitter`.
    pub jitter: f64,
    /// `direction`: the antisolar vector.
    pub direction: DVec3,
    /// `up`.
    pub up: DVec3,
    /// `arc_angle` in degrees (default 180), if given.
    pub arc_angle: Option<f64>,
    /// `falloff_angle` in degrees (default 180), if given.
    pub falloff_angle: Option<f64>,
    /// `color_map`.
    pub colour_map: Option<Vec<(f64, ColourValue)>>,
}

impl RainbowNode {
    /// The arc and falloff angles as POV-Ray stores them (`Parse_Rainbow`): half the
    /// angle in radians; an arc angle not given keeps the raw default 180, a falloff
    /// angle not given is the arc angle (or that default).
    pub fn arc_and_falloff(&self) -> (f64, f64) {
        const HALF_DEGREE: f64 = 0.008_726_646_259_971_648; // M_PI_360
        let arc = self.arc_angle.map_or(180.0, |a| a * HALF_DEGREE);
        let falloff = match (self.falloff_angle, self.arc_angle) {
            (Some(f), _) => f * HALF_DEGREE,
            (None, Some(_)) => arc,
            (None, None) => 180.0,
        };
        (arc, falloff)
    }
}

impl Default for RainbowNode {
    fn default() -> Self {
        RainbowNode {
            angle: 0.0,
            width: 0.0,
            distance: 1.0e7,
            jitter: 0.0,
            direction: DVec3::ZERO,
            up: DVec3::Y,
            arc_angle: None,
            falloff_angle: None,
            colour_map: None,
        }
    }
}

/// A camera's projection (POV-Ray's camera types).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum CameraType {
    /// `perspective` (the default).
    Perspective,
    /// `orthographic`
    Orthographic,
    /// `fisheye`
    Fisheye,
    /// `ultra_wide_angle`
    UltraWideAngle,
    /// `omnimax`
    Omnimax,
    /// `panoramic`
    Panoramic,
    /// `cylinder N` with N in 1..=4.
    Cylinder(u8),
    /// `spherical`
    Spherical,
    /// `mesh_camera { }`
    Mesh,
}

impl CameraType {
    /// The keyword that selects this type.
    pub fn keyword(self) -> &'static str {
        match self {
            CameraType::Perspective => "perspective",
            CameraType::Orthographic => "orthographic",
            CameraType::Fisheye => "fisheye",
            CameraType::UltraWideAngle => "ultra_wide_angle",
            CameraType::Omnimax => "omnimax",
            CameraType::Panoramic => "panoramic",
            CameraType::Cylinder(_) => "cylinder",
            CameraType::Spherical => "spherical",
            CameraType::Mesh => "mesh_camera",
        }
    }
}

/// `mesh_camera { rays distribution [max_distance] mesh { } … [smooth] }`.
#[derive(Debug, Clone, PartialEq)]
pub struct MeshCameraNode {
    /// Rays per pixel (at least 1).
    pub rays: u32,
    /// Distribution method 0 to 3.
    pub method: u32,
    /// Longest distance a ray looks along (0: no limit).
    pub max_distance: f64,
    /// The `mesh` and `mesh2` objects, with their spans.
    pub meshes: Vec<Spanned<ObjectNode>>,
    /// `smooth`: interpolated normals (method 3 only).
    pub smooth: bool,
}

/// One statement inside `camera { }`.
#[derive(Debug, Clone, PartialEq)]
pub enum CameraItem {
    /// The camera type (only as the first item).
    Type(CameraType),
    /// `location <v>`
    Location(DVec3),
    /// `look_at <v>`
    LookAt(DVec3),
    /// `direction <v>`
    Direction(DVec3),
    /// `up <v>`
    Up(DVec3),
    /// `right <v>`
    Right(DVec3),
    /// `sky <v>`
    Sky(DVec3),
    /// `angle F` (the field of view in degrees; `angle` alone in an orthographic camera
    /// is 0).
    Angle(f64),
    /// A spherical camera's `angle H [, V]` (V defaults to H/2).
    SphericalAngle(f64, f64),
    /// `normal { ... }`: perturbs the ray directions.
    Normal(NormalNode),
    /// The block of `mesh_camera { }` (after the `Type(Mesh)` item).
    MeshCamera(MeshCameraNode),
    /// `aperture F` (focal blur when not 0).
    Aperture(f64),
    /// `blur_samples [MIN,] MAX`: `(min, max)`, min 0 when only one number is given.
    BlurSamples(i32, i32),
    /// `focal_point <v>`
    FocalPoint(DVec3),
    /// `bokeh { [pigment { … }] }`: the lens's shape for focal blur, the pigment read on
    /// the unit square of the aperture (the last pigment given; none keeps the round lens).
    Bokeh(Option<Box<PigmentNode>>),
    /// `confidence F` (ignored with a warning outside `(0, 1)`).
    Confidence(f64),
    /// `variance F` (ignored with a warning outside `[0, 1]`).
    Variance(f64),
    /// `scale`, `rotate`, `translate` applied to the finished camera.
    Transform(TransformOp),
}

/// An elementary transformation, in POV-Ray's terms.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum TransformOp {
    /// `scale <v>` (a float is uniform).
    Scale(DVec3),
    /// `rotate <degrees about x, y, z>`, applied x then y then z.
    Rotate(DVec3),
    /// `translate <v>`
    Translate(DVec3),
    /// `matrix <…>` or a whole `transform { }`: POV-Ray's 12 values of an affine
    /// matrix for row vectors (`p' = p · M`), the translation last. Always invertible.
    Matrix([f64; 12]),
}

/// `light_source { <location> colour [modifiers] }`, with POV-Ray's defaults filled in
/// (`LightSource::LightSource` and `Parse_Light_Source` in point.cpp and parse.cpp).
#[derive(Debug, Clone, PartialEq)]
pub struct LightSourceNode {
    /// Position of the light.
    pub location: DVec3,
    /// Light colour (filter and transmit are ignored by POV-Ray).
    pub colour: ColourValue,
    /// Point, spot or cylinder light.
    pub kind: LightKind,
    /// `parallel` (set by `cylinder` too): rays parallel to `point_at − location`.
    pub parallel: bool,
    /// `point_at <v>` (`<0, 0, 1>` unless given).
    pub point_at: DVec3,
    /// `radius`: for a spotlight the cosine of the angle, for a cylinder the radius.
    pub radius: f64,
    /// `falloff`: for a spotlight the cosine of the angle, for a cylinder the radius.
    pub falloff: f64,
    /// `tightness`.
    pub tightness: f64,
    /// `area_light <axis1>, <axis2>, size1, size2`.
    pub area: Option<AreaLightNode>,
    /// `jitter`.
    pub jitter: bool,
    /// `adaptive N` (100 unless given).
    pub adaptive: i32,
    /// `circular`.
    pub circular: bool,
    /// `orient`.
    pub orient: bool,
    /// `area_illumination [on]`.
    pub area_illumination: bool,
    /// `media_interaction [on]` (on unless given).
    pub media_interaction: bool,
    /// `media_attenuation [on]`.
    pub media_attenuation: bool,
    /// `fade_distance F`
    pub fade_distance: Option<f64>,
    /// `fade_power F`
    pub fade_power: Option<f64>,
    /// `shadowless`
    pub shadowless: bool,
    /// `looks_like { object }`: moved to the location as it was when the block was
    /// read, and then by the light's later transforms.
    pub looks_like: Option<LightObject>,
    /// `projected_through { object }`, moved by the light's later transforms.
    pub projected_through: Option<LightObject>,
    /// Transforms applied to the light, in order.
    pub transforms: Vec<TransformOp>,
}

/// The object of a light's `looks_like { }` or `projected_through { }`.
#[derive(Debug, Clone, PartialEq)]
pub struct LightObject {
    /// The object, with the modifiers written after it in the block.
    pub object: Box<ObjectNode>,
    /// How many of the object's modifiers were written inside the object itself.
    pub own_modifiers: usize,
    /// How many of the light's transforms came before the block.
    pub after_transforms: usize,
}

/// The kinds of light source.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum LightKind {
    /// A point light (POV-Ray `POINT_SOURCE`).
    Point,
    /// `spotlight`
    Spot,
    /// `cylinder`
    Cylinder,
}

/// `area_light <axis1>, <axis2>, size1, size2`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AreaLightNode {
    /// The first axis.
    pub axis1: DVec3,
    /// The second axis.
    pub axis2: DVec3,
    /// Lights along the first axis (at least 1).
    pub size1: i32,
    /// Lights along the second axis (at least 1).
    pub size2: i32,
}

/// `light_group { objects and lights… [global_lights] }`.
#[derive(Debug, Clone, PartialEq)]
pub struct LightGroupNode {
    /// The objects lit by the group's lights.
    pub children: Vec<ObjectNode>,
    /// The lights, which light only the group's objects.
    pub lights: Vec<LightSourceNode>,
    /// `global_lights [on]`: the scene's lights light the objects too.
    pub global_lights: bool,
}

/// The geometric primitive of an object.
#[derive(Debug, Clone, PartialEq)]
pub enum ShapeNode {
    /// `sphere { <center>, radius }`
    Sphere {
        /// Centre.
        center: DVec3,
        /// Radius.
        radius: f64,
    },
    /// `triangle { <a>, <b>, <c> }`
    Triangle {
        /// Corners.
        points: [DVec3; 3],
    },
    /// `smooth_triangle { <a>, <na>, <b>, <nb>, <c>, <nc> }`
    SmoothTriangle {
        /// Corners.
        points: [DVec3; 3],
        /// Vertex normals (as written).
        normals: [DVec3; 3],
    },
    /// `mesh { triangle { } smooth_triangle { } ... }`
    Mesh(std::sync::Arc<MeshNode>),
    /// `mesh2 { vertex_vectors { } ... face_indices { } ... }`
    Mesh2(std::sync::Arc<Mesh2Node>),
    /// `plane { <normal>, distance }`
    Plane {
        /// Normal as written (not zero).
        normal: DVec3,
        /// Distance along the unit normal.
        distance: f64,
    },
    /// `box { <corner1>, <corner2> }`
    Box {
        /// Opposite corners as written.
        corners: [DVec3; 2],
    },
    /// `cylinder { <base>, <cap>, radius [open] }`
    Cylinder {
        /// Centre of the base.
        base: DVec3,
        /// Centre of the cap.
        cap: DVec3,
        /// Radius.
        radius: f64,
        /// `open`: no end caps.
        open: bool,
    },
    /// `cone { <base>, base radius, <cap>, cap radius [open] }`
    Cone {
        /// Centre of the base.
        base: DVec3,
        /// Radius at the base.
        base_radius: f64,
        /// Centre of the cap.
        cap: DVec3,
        /// Radius at the cap.
        cap_radius: f64,
        /// `open`: no end caps.
        open: bool,
    },
    /// `disc { <centre>, <normal>, radius [, hole radius] }`
    Disc {
        /// Centre.
        center: DVec3,
        /// Normal as written.
        normal: DVec3,
        /// Outer radius.
        radius: f64,
        /// Radius of the hole (0 for none).
        hole: f64,
    },
    /// `isosurface { function { … } … }` (POV-Ray's defaults filled in)
    Isosurface {
        /// The function of `x, y, z`.
        function: std::sync::Arc<crate::vm::Function>,
        /// `contained_by { sphere { centre, radius } }`, else the box of `corners`.
        sphere: Option<(DVec3, f64)>,
        /// The container box's corners, ordered per axis.
        corners: (DVec3, DVec3),
        /// `threshold`.
        threshold: f64,
        /// `accuracy`.
        accuracy: f64,
        /// `max_gradient`.
        max_gradient: f64,
        /// `evaluate P0, P1, P2`.
        evaluate: Option<[f64; 3]>,
        /// `open`.
        open: bool,
        /// `max_trace` (or 10 for `all_intersections`), within 1 ..= 10.
        max_trace: i32,
    },
    /// `torus { major radius, minor radius }`
    Torus {
        /// Radius of the centre circle.
        major: f64,
        /// Radius of the tube.
        minor: f64,
    },
    /// `ovus { bottom radius, top radius }` (the parser makes a sphere of a top radius of
    /// twice the bottom one or more, as POV-Ray does)
    Ovus {
        /// Radius of the sphere at the origin.
        bottom: f64,
        /// Radius of the sphere on top of it.
        top: f64,
    },
    /// `bicubic_patch { type T … <16 control points> }`
    BicubicPatch(std::sync::Arc<BicubicPatchNode>),
    /// `julia_fractal { <c> … }`
    JuliaFractal(std::sync::Arc<JuliaNode>),
    /// `quadric { <A, E, H>, <B, C, F>, <D, G, I>, J }`
    Quadric {
        /// `<A, E, H>`: the x², y², z² coefficients.
        square: DVec3,
        /// `<B, C, F>`: the xy, xz, yz coefficients.
        mixed: DVec3,
        /// `<D, G, I>`: the x, y, z coefficients.
        linear: DVec3,
        /// `J`.
        constant: f64,
    },
    /// `poly { order, <coefficients> }`, `cubic { <20> }` or `quartic { <35> }`
    Poly {
        /// Degree, 2 to 35.
        order: usize,
        /// Every term's coefficient, in POV-Ray's order.
        coeffs: Vec<f64>,
    },
    /// `superellipsoid { <e, n> }`
    Superellipsoid {
        /// East-west exponent `e`.
        e: f64,
        /// North-south exponent `n`.
        n: f64,
    },
    /// `sor { count, <r, h>… [open] [sturm] }`
    Sor(std::sync::Arc<SweptNode>),
    /// `lathe { [spline] count, <r, h>… [sturm] }`
    Lathe(std::sync::Arc<SweptNode>),
    /// `prism { [spline] [sweep] h1, h2, count, <x, z>… [open] [sturm] }`
    Prism(std::sync::Arc<SweptNode>),
    /// `blob { [threshold T] components… }`
    Blob(std::sync::Arc<BlobNode>),
    /// `sphere_sweep { spline count, <centre>, radius… [tolerance T] }`
    SphereSweep(std::sync::Arc<SphereSweepNode>),
    /// `parametric { fx, fy, fz <u1, v1>, <u2, v2> … }`
    Parametric(std::sync::Arc<ParametricNode>),
    /// `polygon { n, <p1>, … }`: the points as parsed, closed (a repeated first point ends
    /// each sub-polygon).
    Polygon(std::sync::Arc<Vec<DVec3>>),
    /// `height_field { [type] "file" | function W, H { … } [smooth] [water_level W] [hierarchy B] }`
    HeightField(std::sync::Arc<HeightFieldNode>),
    /// `text { ttf "font" "string" thickness, <offset> }`
    Text(std::sync::Arc<TextNode>),
    /// `union`, `merge`, `intersection` or `difference { objects… }`
    Csg {
        /// Which operation.
        op: CsgOp,
        /// The objects in the order written.
        children: Vec<ObjectNode>,
    },
    /// `light_group { … }`: a union whose lights light only its objects.
    LightGroup(std::sync::Arc<LightGroupNode>),
    /// A `light_source` inside a CSG: it lights the scene and moves with the CSG.
    Light(Box<LightSourceNode>),
}

/// The parameters of a `bicubic_patch`, POV-Ray's defaults filled in.
#[derive(Debug, Clone, PartialEq)]
pub struct BicubicPatchNode {
    /// `type`: 0 (subdivided for each ray) or 1 (subdivided once).
    pub patch_type: i32,
    /// `flatness` (0 unless given).
    pub flatness: f64,
    /// `u_steps` (0 unless given).
    pub u_steps: i32,
    /// `v_steps` (0 unless given).
    pub v_steps: i32,
    /// `uv_vectors`: the texture coordinates of the patch's corners `(0,0)`, `(1,0)`,
    /// `(1,1)` and `(0,1)`.
    pub uv: [glam::DVec2; 4],
    /// The control points, four rows of four.
    pub points: [[DVec3; 4]; 4],
}

/// The parameters of a `julia_fractal`, POV-Ray's defaults filled in.
#[derive(Debug, Clone, PartialEq)]
pub struct JuliaNode {
    /// The 4-D constant of the iteration.
    pub c: [f64; 4],
    /// `quaternion` (the default) or `hypercomplex`.
    pub algebra: crate::scene::shape::julia::Algebra,
    /// `sqr` (the default), `cube`, `reciprocal`, `pwr(a, b)`, `exp`, `sin`, ….
    pub function: crate::scene::shape::julia::JuliaFunction,
    /// `max_iteration` (20 unless given, at least 1).
    pub iterations: usize,
    /// 1 / `precision` (1/20 unless given; `precision` is at least 1).
    pub precision: f64,
    /// `slice <s>, d`: the unit 4-D normal of the slicing hyperplane (`<0, 0, 0, 1>`
    /// unless given).
    pub slice: [f64; 4],
    /// The hyperplane's distance (0 unless given).
    pub slice_dist: f64,
}

/// The parameters of a `height_field`.
#[derive(Debug, Clone, PartialEq)]
pub struct HeightFieldNode {
    /// Where the heights come from.
    pub source: HeightSource,
    /// Where the file name or the function was written.
    pub file_span: Span,
    /// `smooth`: normals blended across the cells.
    pub smooth: bool,
    /// `water_level W`, 0 to 1 (0 when absent).
    pub water_level: f64,
    /// `hierarchy`: cells walked block by block (on unless turned off).
    pub hierarchy: bool,
}

/// The heights of a `height_field`: an image file, or a function sampled on a grid
/// (POV-Ray `Parse_Image` with `function W, H { … }`).
#[derive(Debug, Clone, PartialEq)]
pub enum HeightSource {
    /// `[type] "file"`.
    Image {
        /// File type keyword (`gif`, `pot`, `png`, `pgm`, `ppm`, `tga`, `jpeg`, `sys`), or the
        /// one the name's extension implies.
        format: String,
        /// File name as written.
        file: String,
    },
    /// `function W, H { expr }`: the function at `x = i/(W−1)`, `y = j/(H−1)`, `z = 0`.
    Function {
        /// Grid points across (`W`, rounded).
        width: usize,
        /// Grid points down (`H`, rounded).
        height: usize,
        /// The function.
        function: std::sync::Arc<crate::vm::Function>,
    },
}

/// The CSG operations.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum CsgOp {
    /// `union`
    Union,
    /// `merge`
    Merge,
    /// `intersection`
    Intersection,
    /// `difference`
    Difference,
}

/// One `triangle` or `smooth_triangle` inside a `mesh`.
#[derive(Debug, Clone, PartialEq)]
pub struct MeshTriangleNode {
    /// Corners.
    pub points: [DVec3; 3],
    /// Vertex normals for a `smooth_triangle`.
    pub normals: Option<[DVec3; 3]>,
    /// `uv_vectors <a>, <b>, <c>`
    pub uvs: Option<[glam::DVec2; 3]>,
    /// Where it was written (for warnings about it).
    pub span: super::token::Span,
}

/// `mesh { ... }`
#[derive(Debug, Clone, PartialEq, Default)]
pub struct MeshNode {
    /// The triangles in source order.
    pub triangles: Vec<MeshTriangleNode>,
    /// `inside_vector <v>`
    pub inside_vector: Option<DVec3>,
}

/// `mesh2 { ... }`: indexed vertex data. Vertices, normals and uv vectors are stored in
/// single precision as POV-Ray does.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Mesh2Node {
    /// `vertex_vectors`
    pub vertices: Vec<glam::Vec3>,
    /// `normal_vectors` (normalised; a zero normal became `<1,0,0>`).
    pub normals: Vec<glam::Vec3>,
    /// `uv_vectors`
    pub uvs: Vec<glam::Vec2>,
    /// `texture_list`
    pub textures: Vec<TextureNode>,
    /// `face_indices`: vertex indices per face.
    pub faces: Vec<[u32; 3]>,
    /// Optional texture index per face (`-1` = none); empty when no face has one.
    pub face_textures: Vec<i32>,
    /// `normal_indices` (may cover only the first faces).
    pub normal_indices: Option<Vec<[u32; 3]>>,
    /// `uv_indices`
    pub uv_indices: Option<Vec<[u32; 3]>>,
    /// `inside_vector <v>`
    pub inside_vector: Option<DVec3>,
}

/// An object statement: a shape and its modifiers in source order.
#[derive(Debug, Clone, PartialEq)]
pub struct ObjectNode {
    /// The primitive.
    pub shape: ShapeNode,
    /// Modifiers (textures, transforms, flags) in the order written.
    pub modifiers: Vec<Spanned<ObjectModifier>>,
    /// The `#default` texture in effect where the object was written, if one was set:
    /// what its textures start from instead of POV-Ray's built-in default.
    pub default_texture: Option<std::sync::Arc<TextureNode>>,
    /// For a top-level object, the `#default` texture in effect where its statement
    /// ended: what its parts without a texture get when it is linked to the scene
    /// (POV-Ray `Post_Process`).
    pub linked_default: Option<std::sync::Arc<TextureNode>>,
}

/// Something written inside an object after its shape parameters.
#[derive(Debug, Clone, PartialEq)]
pub enum ObjectModifier {
    /// `texture { ... }`
    Texture(TextureNode),
    /// `pigment { ... }` directly in the object.
    Pigment(PigmentNode),
    /// `finish { ... }` directly in the object.
    Finish(FinishNode),
    /// `normal { ... }` directly in the object.
    Normal(NormalNode),
    /// `scale`, `rotate`, `translate`.
    Transform(TransformOp),
    /// `no_shadow`: the object casts no shadow.
    NoShadow,
    /// `no_image [on]`
    NoImage(bool),
    /// `no_reflection [on]`
    NoReflection(bool),
    /// `double_illuminate [on]`
    DoubleIlluminate(bool),
    /// `hollow [on]`
    Hollow(bool),
    /// `inverse`
    Inverse,
    /// `split_union on|off`
    SplitUnion(bool),
    /// `clipped_by { objects… }`, or `clipped_by { bounded_by }` (empty list, `true`).
    ClippedBy(Vec<ObjectNode>, bool),
    /// `bounded_by { objects… }`, or `bounded_by { clipped_by }` (empty list, `true`).
    BoundedBy(Vec<ObjectNode>, bool),
    /// `interior_texture { }`
    InteriorTexture(TextureNode),
    /// `interior { }`
    Interior(InteriorNode),
    /// `material { }`
    Material(MaterialNode),
    /// `sturm [on]`: roots by Sturm sequences (torus, poly, cubic, quartic).
    Sturm(bool),
    /// `hierarchy [on]`: a blob's or mesh's bounding hierarchy (accepted, no effect).
    Hierarchy(bool),
}

/// `texture { pigment finish transforms }`
#[derive(Debug, Clone, PartialEq, Default)]
pub struct TextureNode {
    /// Contents in source order.
    pub items: Vec<Spanned<TextureItem>>,
    /// The layers under this one when it starts from a layered texture identifier, from
    /// the one just below down to the bottom (each may have layers of its own). Each
    /// holds a copy of the transforms written in this block after the identifier.
    pub under: Vec<TextureNode>,
    /// The `#default` texture in effect where the block was written, which it starts
    /// from (POV-Ray copies `Default_Texture` then); none for POV-Ray's built-in default.
    pub default: Option<std::sync::Arc<TextureNode>>,
}

/// One statement inside `texture { }`.
#[derive(Debug, Clone, PartialEq)]
pub enum TextureItem {
    /// `pigment { ... }`
    Pigment(PigmentNode),
    /// `finish { ... }`
    Finish(FinishNode),
    /// `normal { ... }`
    Normal(NormalNode),
    /// `uv_mapping`: patterns use the surface's (u, v) instead of the point in space.
    UvMapping,
    /// A transform of the texture.
    Transform(TransformOp),
    /// A pattern that makes it a patterned texture (`checker`, `gradient`, `average`, …).
    Pattern(PatternNode),
    /// A modifier of that pattern (`turbulence`, `frequency`, a warp, …).
    Modifier(PatternModifier),
    /// `texture_map { [v TEXTURE_BODY] … }`.
    TextureMap(Vec<(f64, TextureNode)>),
    /// The textures after a block pattern (`checker texture { … } texture { … }`).
    TextureList(Vec<TextureNode>),
    /// `tiles { TEXTURES tile2 TEXTURES }`: the first tiles and the second (`tile2`).
    Tiles(Box<(TextureNode, TextureNode)>),
    /// `material_map { TYPE "file" … texture { … } … }`: the image and its textures,
    /// picked by palette index (or red level).
    MaterialMap(Box<(ImageMapNode, Vec<TextureNode>)>),
}

/// `pigment { ... }`
#[derive(Debug, Clone, PartialEq, Default)]
pub struct PigmentNode {
    /// Contents in source order.
    pub items: Vec<Spanned<PigmentItem>>,
}

/// One statement inside `pigment { }`.
#[derive(Debug, Clone, PartialEq)]
pub enum PigmentItem {
    /// A solid colour.
    Colour(ColourValue),
    /// A pattern (`checker`, `bozo`, `image_map { }`, ...).
    Pattern(PatternNode),
    /// `color_map { [v colour] ... }` (also `colour_map`).
    ColourMap(Vec<(f64, ColourValue)>),
    /// `pigment_map { [v PIGMENT_BODY] ... }`.
    PigmentMap(Vec<(f64, PigmentNode)>),
    /// The pigments after a block pattern (`checker pigment { … }, pigment { … }`).
    PigmentList(Vec<PigmentNode>),
    /// A pattern modifier (`turbulence`, `frequency`, ...).
    Modifier(PatternModifier),
    /// `uv_mapping`: the pattern uses the surface's (u, v) instead of the point in space.
    UvMapping,
    /// A transform of the pigment.
    Transform(TransformOp),
}

/// `finish { ... }`
#[derive(Debug, Clone, PartialEq, Default)]
pub struct FinishNode {
    /// Contents in source order.
    pub items: Vec<Spanned<FinishItem>>,
}

/// One statement inside `finish { }`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum FinishItem {
    /// `ambient C` (a float is grey).
    Ambient([f64; 3]),
    /// `emission C`
    Emission([f64; 3]),
    /// `diffuse F [, B]`: the front amount and the backside one (0 when not given).
    Diffuse(f64, f64),
    /// `brilliance F`
    Brilliance(f64),
    /// `crand`: the amount of random graininess taken off each light's diffuse term.
    Crand(f64),
    /// `phong F`
    Phong(f64),
    /// `phong_size F`
    PhongSize(f64),
    /// `specular F`
    Specular(f64),
    /// `roughness F`
    Roughness(f64),
    /// `metallic [F]` (alone: 1)
    Metallic(f64),
    /// `reflection C`: the old form, one colour (a float is grey) for every angle.
    Reflection([f64; 3]),
    /// `reflection { C1 [, C2] modifiers }`.
    ReflectionBlock(ReflectionBlock),
    /// `reflection_exponent F`
    ReflectionExponent(f64),
    /// `conserve_energy`
    ConserveEnergy,
    /// `ior F` (old form; promoted to the object's interior)
    Ior(f64),
    /// `caustics F` (old form; promoted to the object's interior)
    Caustics(f64),
    /// `refraction F` (old form; scales what is seen through the object)
    Refraction(f64),
    /// `irid { amount [thickness F] [turbulence V] }` (the x of the turbulence vector)
    Irid {
        /// The amount.
        amount: f64,
        /// `thickness`, if given.
        thickness: Option<f64>,
        /// `turbulence`, if given.
        turbulence: Option<f64>,
    },
}

/// `reflection { C1 [, C2] [fresnel [B]] [falloff F] [exponent F] [metallic [F]] }`:
/// the first colour is the minimum, the second (default: the first) the maximum.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ReflectionBlock {
    /// The first colour.
    pub min: [f64; 3],
    /// The second colour, if given.
    pub max: Option<[f64; 3]>,
    /// `fresnel [B]`: the last value written (0 or 1).
    pub fresnel: Option<bool>,
    /// Whether a `fresnel on` without a second colour set the minimum to black.
    pub clears_min: bool,
    /// `falloff F`
    pub falloff: Option<f64>,
    /// `exponent F`
    pub exponent: Option<f64>,
    /// `metallic [F]`
    pub metallic: Option<f64>,
}

/// `material { [MATERIAL_ID] items }`
#[derive(Debug, Clone, PartialEq, Default)]
pub struct MaterialNode {
    /// Whether it starts with a declared material, whose interior replaces the object's.
    pub declared: bool,
    /// Contents in source order (a leading identifier's items first).
    pub items: Vec<Spanned<MaterialItem>>,
}

/// One statement inside `material { }`.
#[derive(Debug, Clone, PartialEq)]
pub enum MaterialItem {
    /// `texture { }`
    Texture(TextureNode),
    /// `interior_texture { }`
    InteriorTexture(TextureNode),
    /// `interior { }`
    Interior(InteriorNode),
    /// A transform: of the texture (and the interior) so far.
    Transform(TransformOp),
}

/// `interior { [INTERIOR_ID] items }`
#[derive(Debug, Clone, PartialEq, Default)]
pub struct InteriorNode {
    /// Whether it starts with a declared interior, which replaces the object's.
    pub declared: bool,
    /// Contents in source order (a leading identifier's items first).
    pub items: Vec<Spanned<InteriorItem>>,
}

/// One statement inside `interior { }`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum InteriorItem {
    /// `ior F`
    Ior(f64),
    /// `dispersion F`
    Dispersion(f64),
    /// `dispersion_samples N` (at least 2)
    DispersionSamples(f64),
    /// `caustics F`
    Caustics(f64),
    /// `fade_colour C`
    FadeColour([f64; 3]),
    /// `fade_distance F`
    FadeDistance(f64),
    /// `fade_power F`
    FadePower(f64),
    /// `refraction F`
    Refraction(f64),
}

/// One statement inside `global_settings { }`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum GlobalSetting {
    /// `assumed_gamma F`; `srgb` is stored as a negative value.
    AssumedGamma(f64),
    /// `ambient_light C`
    AmbientLight([f64; 3]),
    /// `max_trace_level N`
    MaxTraceLevel(f64),
    /// `adc_bailout F`
    AdcBailout(f64),
    /// `noise_generator N` (1, 2 or 3)
    NoiseGenerator(f64),
    /// `irid_wavelength C`
    IridWavelength([f64; 3]),
    /// `number_of_waves N` (at least 1)
    NumberOfWaves(f64),
}

/// A pigment pattern as written.
#[derive(Debug, Clone, PartialEq)]
pub enum PatternNode {
    /// `checker [C1 [, C2]]`
    Checker(Vec<ColourValue>),
    /// `hexagon [C1 [, C2 [, C3]]]`
    Hexagon(Vec<ColourValue>),
    /// `brick [C1 [, C2]]` (mortar, brick)
    Brick(Vec<ColourValue>),
    /// `square [C1 … C4]`
    Square(Vec<ColourValue>),
    /// `triangular [C1 … C6]`
    Triangular(Vec<ColourValue>),
    /// `cubic [C1 … C6]`
    Cubic(Vec<ColourValue>),
    /// `bozo`
    Bozo,
    /// `spotted`
    Spotted,
    /// `granite`
    Granite,
    /// `marble`
    Marble,
    /// `agate`
    Agate,
    /// `gradient <v>`
    Gradient(DVec3),
    /// `bumps` (as a value pattern)
    Bumps,
    /// `dents`
    Dents,
    /// `wrinkles`
    Wrinkles,
    /// `wood`
    Wood,
    /// `spiral1 N`
    Spiral1(f64),
    /// `spiral2 N`
    Spiral2(f64),
    /// `onion`
    Onion,
    /// `leopard`
    Leopard,
    /// `radial`
    Radial,
    /// `planar`
    Planar,
    /// `spherical`
    Spherical,
    /// `cylindrical`
    Cylindrical,
    /// `boxed`
    Boxed,
    /// `quilted`
    Quilted,
    /// `crackle`
    Crackle,
    /// `cells`
    Cells,
    /// `ripples`
    Ripples,
    /// `waves`
    Waves,
    /// `tiling N`: the tiling's number, 1 to 27 (checked by the parser).
    Tiling(u8),
    /// `pavement` (its options are modifiers)
    Pavement,
    /// `facets` (normals only)
    Facets,
    /// `average` (with a `pigment_map`)
    Average,
    /// `function { … }`: the function's value at the pattern point.
    Function(std::sync::Arc<crate::vm::Function>),
    /// `pigment_pattern { PIGMENT_BODY }`: the grey of a pigment.
    PigmentPattern(Box<PigmentNode>),
    /// `mandel N`: the iteration count.
    Mandel(f64),
    /// `julia <c>, N`
    Julia([f64; 2], f64),
    /// `magnet 1|2 mandel N` or `magnet 1|2 julia <c>, N`
    Magnet {
        /// 1 or 2.
        kind: f64,
        /// The julia constant, for `julia`.
        julia: Option<[f64; 2]>,
        /// The iteration count.
        iterations: f64,
    },
    /// `image_map { ... }`
    ImageMap(ImageMapNode),
    /// `image_pattern { ... }`
    ImagePattern(ImageMapNode),
    /// `slope …`, prepared (unit vectors, shares, ranges).
    Slope(crate::scene::pattern::Slope),
    /// `aoi`
    Aoi,
    /// `object { OBJECT LIST }`: inside or outside the object.
    Object {
        /// The object.
        object: Box<ObjectNode>,
        /// The two colours, pigments, normals or textures (outside, inside).
        list: BlendList,
    },
    /// `density_file df3 "file"`
    DensityFile {
        /// File name as written.
        file: String,
        /// Where the file name was written.
        file_span: Span,
    },
}

/// The list of a pattern that takes one (`Parse_Blend_List`), as written.
#[derive(Debug, Clone, PartialEq)]
pub enum BlendList {
    /// Colours.
    Colours(Vec<ColourValue>),
    /// `pigment { }` blocks.
    Pigments(Vec<PigmentNode>),
    /// `normal { }` blocks.
    Normals(Vec<NormalNode>),
    /// `texture { }` blocks.
    Textures(Vec<TextureNode>),
}

impl PatternNode {
    /// Whether a block pattern was given colours after its keyword (`checker rgb 1 …`).
    pub fn has_colour_list(&self) -> bool {
        match self {
            PatternNode::Checker(c)
            | PatternNode::Brick(c)
            | PatternNode::Hexagon(c)
            | PatternNode::Square(c)
            | PatternNode::Triangular(c)
            | PatternNode::Cubic(c) => !c.is_empty(),
            _ => false,
        }
    }

    /// How many pigments, normals or textures a block pattern takes in a list (0 for a
    /// pattern that takes a map).
    pub fn list_len(&self) -> usize {
        match self {
            PatternNode::Checker(_) | PatternNode::Brick(_) => 2,
            PatternNode::Hexagon(_) => 3,
            PatternNode::Square(_) => 4,
            PatternNode::Triangular(_) | PatternNode::Cubic(_) => 6,
            _ => 0,
        }
    }
}

/// `filter N, F` or `transmit N, T` in an `image_map`: one palette entry's channel.
#[derive(Debug, Clone, PartialEq)]
pub struct PaletteOp {
    /// `transmit` (else `filter`).
    pub transmit: bool,
    /// The palette index, `(int)(N + 0.01)` as POV-Ray reads it.
    pub index: i64,
    /// The value.
    pub value: f64,
    /// Where the item was written.
    pub span: Span,
}

/// `image_map { TYPE "file" [map_type N] [interpolate N] [once] [filter all F] [transmit all T] }`
#[derive(Debug, Clone, PartialEq)]
pub struct ImageMapNode {
    /// File type keyword: `gif`, `png`, `jpeg`, `tga`, `ppm`, `sys`.
    pub format: String,
    /// File name as written.
    pub file: String,
    /// Where the file name was written.
    pub file_span: Span,
    /// `map_type N` (0, 1, 2 or 5).
    pub map_type: Option<f64>,
    /// `interpolate N` (2 or 4).
    pub interpolate: Option<f64>,
    /// `once`
    pub once: bool,
    /// `filter all F`
    pub filter_all: Option<f64>,
    /// `transmit all T`
    pub transmit_all: Option<f64>,
    /// `filter N, F` and `transmit N, T` on palette entries, in order, those after the
    /// last `filter all` or `transmit all` of their channel (which override the ones
    /// before).
    pub palette_ops: Vec<PaletteOp>,
    /// `gamma G` or `gamma srgb` after the file name (`None` inside for `srgb`).
    pub gamma: Option<Option<f64>>,
    /// `use_index` (a bump map's heights from palette indices), else `use_colour`.
    pub use_index: bool,
    /// `use_alpha` (an image pattern's value from the alpha channel).
    pub use_alpha: bool,
    /// `bump_size F` inside a `bump_map`.
    pub bump_size: Option<f64>,
    /// `repeat <u, v>` (both above 0).
    pub repeat: Option<[f64; 2]>,
    /// `offset <u, v>`.
    pub offset: Option<[f64; 2]>,
}

/// A modifier of a pattern (pigment or normal).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum PatternModifier {
    /// `turbulence V` (a float is uniform)
    Turbulence(DVec3),
    /// `octaves N`
    Octaves(f64),
    /// `omega F`
    Omega(f64),
    /// `lambda F`
    Lambda(f64),
    /// `frequency F`
    Frequency(f64),
    /// `phase F`
    Phase(f64),
    /// `noise_generator N`
    NoiseGenerator(f64),
    /// `ramp_wave`, `triangle_wave`, `sine_wave`, `scallop_wave`, `cubic_wave`
    Wave(WaveNode),
    /// `brick_size V`
    BrickSize(DVec3),
    /// `mortar F`
    Mortar(f64),
    /// `agate_turb F`
    AgateTurb(f64),
    /// `form <a, b, c>` (crackle)
    Form(DVec3),
    /// `metric V` (crackle, facets; only x is used)
    Metric(f64),
    /// `offset F` (crackle)
    Offset(f64),
    /// `solid` (crackle)
    Solid,
    /// `control0 F` (quilted)
    Control0(f64),
    /// `control1 F` (quilted)
    Control1(f64),
    /// `size F` (facets)
    Size(f64),
    /// `coords F` (facets)
    Coords(f64),
    /// `accuracy F` (normals)
    Accuracy(f64),
    /// `warp { … }`
    Warp(WarpNode),
    /// `exterior TYPE, FACTOR` (fractals)
    Exterior(f64, f64),
    /// `interior TYPE, FACTOR` (fractals)
    Interior(f64, f64),
    /// `exterior TYPE` without a factor (pavement)
    PavementExterior(f64),
    /// `interior TYPE` without a factor (pavement)
    PavementInterior(f64),
    /// `number_of_sides N` (pavement)
    NumberOfSides(f64),
    /// `number_of_tiles N` (pavement)
    NumberOfTiles(f64),
    /// `pattern N` (pavement)
    PavementPattern(f64),
    /// `exponent N` (fractals)
    Exponent(f64),
    /// `interpolate N` of a `density_file`
    Interpolate(f64),
}

/// The mapping warps.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum MappingWarp {
    /// `cylindrical`
    Cylindrical,
    /// `spherical`
    Spherical,
    /// `toroidal`
    Toroidal,
}

/// `warp { … }` as written.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum WarpNode {
    /// `turbulence V [octaves N] [omega F] [lambda F]`
    Turbulence {
        /// The amount.
        amount: DVec3,
        /// `octaves`
        octaves: Option<f64>,
        /// `omega`
        omega: Option<f64>,
        /// `lambda`
        lambda: Option<f64>,
    },
    /// `repeat V [offset V] [flip V]`
    Repeat {
        /// The repeat vector (one non-zero component).
        vector: DVec3,
        /// `offset`
        offset: DVec3,
        /// `flip`
        flip: DVec3,
    },
    /// `black_hole C, R [strength F] [falloff F] [inverse] [type N] [repeat V]
    /// [turbulence V]`
    BlackHole {
        /// The centre.
        centre: DVec3,
        /// The radius.
        radius: f64,
        /// `strength`
        strength: f64,
        /// `falloff`
        falloff: f64,
        /// `inverse`
        inverse: bool,
        /// `type`
        kind: f64,
        /// `repeat`
        repeat: Option<DVec3>,
        /// `turbulence`
        turbulence: Option<DVec3>,
    },
    /// `cylindrical`, `spherical` or `toroidal` with `orientation`, `dist_exp` and (toroidal)
    /// `major_radius`.
    Mapping {
        /// `cylindrical`, `spherical` or `toroidal`.
        kind: MappingWarp,
        /// `orientation` (normalised)
        orientation: DVec3,
        /// `dist_exp`
        dist_exp: f64,
        /// `major_radius`
        major_radius: f64,
    },
    /// `planar [V, F]`
    Planar {
        /// The orientation (normalised).
        orientation: DVec3,
        /// The offset.
        offset: f64,
    },
    /// `cubic`
    Cubic,
}

/// A wave form keyword.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum WaveNode {
    /// `ramp_wave`
    Ramp,
    /// `triangle_wave`
    Triangle,
    /// `sine_wave`
    Sine,
    /// `scallop_wave`
    Scallop,
    /// `cubic_wave`
    Cubic,
    /// `poly_wave [E]` (the exponent, else the pattern's current one, initially 1)
    Poly(Option<f64>),
}

/// `normal { ... }`
#[derive(Debug, Clone, PartialEq, Default)]
pub struct NormalNode {
    /// Contents in source order.
    pub items: Vec<Spanned<NormalItem>>,
    /// The `#default` texture in effect where the block was written when it does not
    /// start from a declared normal: a normal of a map or list starts from its normal
    /// (POV-Ray copies `Default_Texture->Tnormal`).
    pub default: Option<std::sync::Arc<TextureNode>>,
}

/// A normal pattern keyword.
#[derive(Debug, Clone, PartialEq)]
pub enum NormalPatternNode {
    /// `bumps`
    Bumps,
    /// `dents`
    Dents,
    /// `wrinkles`
    Wrinkles,
    /// `ripples`
    Ripples,
    /// `waves`
    Waves,
    /// `quilted`
    Quilted,
    /// `facets`
    Facets,
    /// `bump_map { … }`
    BumpMap(ImageMapNode),
    /// Any other pattern, used as a height field (`bozo`, `granite`, `wood`, `crackle`, …).
    Value(PatternNode),
}

/// One statement inside `normal { }`.
#[derive(Debug, Clone, PartialEq)]
pub enum NormalItem {
    /// A pattern with its optional amount (`bumps 0.3`).
    Pattern(NormalPatternNode, Option<f64>),
    /// `bump_size F`
    BumpSize(f64),
    /// `no_bump_scale`: the bump amount is not scaled with the normal's transforms.
    NoBumpScale,
    /// `slope_map { [v <height, slope>] … }`
    SlopeMap(Vec<(f64, [f64; 2])>),
    /// `normal_map { [v NORMAL_BODY] … }` (in an `average` the weight defaults to 1).
    NormalMap(Vec<(f64, NormalNode)>),
    /// The normals of a block pattern (`checker normal { … }, normal { … }`).
    NormalList(Vec<NormalNode>),
    /// A pattern modifier.
    Modifier(PatternModifier),
    /// A transform of the normal.
    Transform(TransformOp),
}

/// The spline kind of a `lathe` or `prism`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum SplineKind {
    /// `linear_spline` (the default)
    #[default]
    Linear,
    /// `quadratic_spline`
    Quadratic,
    /// `cubic_spline`
    Cubic,
    /// `bezier_spline`
    Bezier,
}

/// The points and options of a `sor`, `lathe` or `prism`.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct SweptNode {
    /// The spline kind (`Cubic` for a `sor`, whose curve always is one).
    pub spline: SplineKind,
    /// `conic_sweep` (prisms only; `linear_sweep` is the default).
    pub conic: bool,
    /// The prism's two heights, in order (unused by the others).
    pub heights: [f64; 2],
    /// The points as written (`<radius, height>`, or a prism's `<x, z>`).
    pub points: Vec<glam::DVec2>,
    /// `open`: no end caps.
    pub open: bool,
    /// `sturm`: the Sturm-sequence root solver.
    pub sturm: bool,
    /// A prism whose curve does not close: kept for its inside test but never hit (POV-Ray's
    /// `DEGENERATE_FLAG`).
    pub unclosed: bool,
}

/// The spline kind of a `sphere_sweep`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum SweepSpline {
    /// `linear_spline`: straight segments between the spheres.
    Linear,
    /// `cubic_spline`: a Catmull-Rom spline through the inner spheres.
    CatmullRom,
    /// `b_spline`: a uniform cubic B-spline near the spheres.
    BSpline,
}

/// `sphere_sweep { spline count, <centre>, radius… [tolerance T] }` as written.
#[derive(Debug, Clone, PartialEq)]
pub struct SphereSweepNode {
    /// The spline kind.
    pub spline: SweepSpline,
    /// The modeling spheres: centre and radius, in order.
    pub spheres: Vec<(DVec3, f64)>,
    /// `tolerance` (POV-Ray's default 10⁻⁶).
    pub tolerance: f64,
}

/// `parametric { fx, fy, fz <u1, v1>, <u2, v2> [settings] }` with POV-Ray's defaults.
#[derive(Debug, Clone, PartialEq)]
pub struct ParametricNode {
    /// The x, y and z functions of `u, v`.
    pub functions: [std::sync::Arc<crate::vm::Function>; 3],
    /// Lower corner of the parameter rectangle (each coordinate the smaller one).
    pub uv_min: glam::DVec2,
    /// Upper corner of the parameter rectangle.
    pub uv_max: glam::DVec2,
    /// `contained_by { sphere { centre, radius } }`, else the box of `corners`.
    pub sphere: Option<(DVec3, f64)>,
    /// The container box's corners, ordered per axis (`<-1,-1,-1>, <1,1,1>` unless given).
    pub corners: (DVec3, DVec3),
    /// `accuracy` (0.001 unless given).
    pub accuracy: f64,
    /// `max_gradient` (1 unless given).
    pub max_gradient: f64,
    /// `precompute depth, [x], [y], [z]`: the depth (1 to 20) and the functions named.
    pub precompute: Option<(u32, [bool; 3])>,
}

/// `blob { [threshold T] components… }` as written.
#[derive(Debug, Clone, PartialEq)]
pub struct BlobNode {
    /// `threshold` (1 unless given).
    pub threshold: f64,
    /// The components in the order written.
    pub components: Vec<BlobComponentNode>,
}

/// The shape of one blob component.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum BlobComponentShape {
    /// `sphere { <centre>, radius, … }` or `component strength, radius, <centre>`.
    Sphere {
        /// Centre.
        center: DVec3,
        /// Radius of influence.
        radius: f64,
    },
    /// `cylinder { <base>, <apex>, radius, … }`.
    Cylinder {
        /// Centre of the base.
        base: DVec3,
        /// Centre of the apex.
        apex: DVec3,
        /// Radius of influence.
        radius: f64,
    },
}

/// One blob component: its shape, strength and own modifiers.
#[derive(Debug, Clone, PartialEq)]
pub struct BlobComponentNode {
    /// Sphere or cylinder.
    pub shape: BlobComponentShape,
    /// `[strength] S` (negative to subtract).
    pub strength: f64,
    /// The component's own transforms and textures, in order.
    pub modifiers: Vec<Spanned<BlobComponentModifier>>,
}

/// A modifier inside a blob component.
#[derive(Debug, Clone, PartialEq)]
pub enum BlobComponentModifier {
    /// `translate`, `rotate`, `scale`, `transform` or `matrix`.
    Transform(TransformOp),
    /// `texture { }`
    Texture(TextureNode),
    /// `pigment { }`
    Pigment(PigmentNode),
    /// `normal { }`
    Normal(NormalNode),
    /// `finish { }`
    Finish(FinishNode),
}

/// The parameters of a `text` object.
#[derive(Debug, Clone, PartialEq)]
pub struct TextNode {
    /// The font file name as written, or for a built-in font (`internal N`) the name of
    /// the file POV-Ray's include folder ships with the same font.
    pub font: String,
    /// Where the font file name (or the built-in font's number) was written.
    pub font_span: Span,
    /// The number of a built-in font (`internal N`), or `None` for `ttf "file"`.
    pub builtin: Option<i32>,
    /// The characters, decoded as the `charset` in effect says.
    pub chars: Vec<u32>,
    /// Whether they were decoded as UTF-8 (`charset utf8` or `sys`), which orders the
    /// font's character maps.
    pub utf8: bool,
    /// The extrusion thickness along z.
    pub thickness: f64,
    /// Added to the position after each character.
    pub offset: DVec3,
}
