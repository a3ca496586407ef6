//! The one table of POV-Ray 3.7's reserved words: for each, whether povrs implements it
//! and where it stands in the grammar. The parser's lists derive from it: which words
//! are reserved (cannot be declared), which start a statement (where error recovery
//! resumes), which are directives, which POV-Ray keywords povrs does not support yet
//! (named as such in errors), and the "expected …" lists of its messages.
//!
//! The words are those of POV-Ray 3.7.0.10's reserved-word table; `image_width` and
//! `image_height` are identifiers POV-Ray declares before parsing, not keywords.

/// Where a keyword can stand, for the "expected …" lists of messages.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Role {
    /// Begins a top-level statement.
    Statement,
    /// Begins an object (a shape, a CSG or `object { }`), at the top level or inside a
    /// CSG.
    Shape,
    /// Inside an object, after its shape's parameters.
    ObjectModifier,
    /// Inside `texture { }`.
    TextureItem,
    /// Inside `pigment { }`.
    PigmentItem,
    /// Inside `normal { }`.
    NormalItem,
    /// Inside `finish { }`.
    FinishItem,
    /// Inside `interior { }`.
    InteriorItem,
    /// Inside `camera { }`.
    CameraItem,
    /// Inside `light_source { }` after the location.
    LightItem,
    /// Inside `global_settings { }`.
    GlobalSetting,
    /// Inside `sky_sphere { }`.
    SkySphereItem,
    /// Inside `fog { }`.
    FogItem,
    /// Inside `rainbow { }`.
    RainbowItem,
    /// After `#`.
    Directive,
}

impl Role {
    /// How messages name an item of this role.
    fn noun(self) -> &'static str {
        match self {
            Role::Statement => "a scene statement",
            Role::Shape => "an object",
            Role::ObjectModifier => "an object modifier",
            Role::TextureItem => "a texture item",
            Role::PigmentItem => "a pigment item",
            Role::NormalItem => "a normal item",
            Role::FinishItem => "a finish item",
            Role::InteriorItem => "an interior item",
            Role::CameraItem => "a camera item",
            Role::LightItem => "a light modifier",
            Role::GlobalSetting => "a global setting",
            Role::SkySphereItem => "a sky_sphere item",
            Role::FogItem => "a fog item",
            Role::RainbowItem => "a rainbow item",
            Role::Directive => "a directive",
        }
    }
}

/// One reserved word.
#[derive(Debug, Clone, Copy)]
pub struct Keyword {
    /// The word.
    pub word: &'static str,
    /// Whether povrs implements it.
    pub supported: bool,
    /// Where it stands (for the words povrs implements).
    pub roles: &'static [Role],
}

const fn kw(word: &'static str, supported: bool, roles: &'static [Role]) -> Keyword {
    Keyword {
        word,
        supported,
        roles,
    }
}

/// Every reserved word of POV-Ray 3.7, sorted for binary search.
pub const KEYWORDS: &[Keyword] = &[
    kw("!", false, &[]),
    kw("!=", false, &[]),
    kw("#", false, &[]),
    kw("$", false, &[]),
    kw("%", false, &[]),
    kw("&", false, &[]),
    kw("'", false, &[]),
    kw("(", false, &[]),
    kw("(period)", false, &[]),
    kw(")", false, &[]),
    kw("*", false, &[]),
    kw("+", false, &[]),
    kw(",", false, &[]),
    kw("-", false, &[]),
    kw(".", false, &[]),
    kw("/", false, &[]),
    kw("4d-vector", false, &[]),
    kw(":", false, &[]),
    kw(";", false, &[]),
    kw("<", false, &[]),
    kw("<=", false, &[]),
    kw("=", false, &[]),
    kw(">", false, &[]),
    kw(">=", false, &[]),
    kw("?", false, &[]),
    kw("@", false, &[]),
    kw("End", false, &[]),
    kw("File", false, &[]),
    kw("[", false, &[]),
    kw("\\", false, &[]),
    kw("]", false, &[]),
    kw("^", false, &[]),
    kw("`", false, &[]),
    kw("aa_level", false, &[]),
    kw("aa_threshold", false, &[]),
    kw("abs", true, &[]),
    kw("absorption", false, &[]),
    kw("accuracy", true, &[Role::NormalItem]),
    kw("acos", true, &[]),
    kw("acosh", true, &[]),
    kw("adaptive", true, &[Role::LightItem]),
    kw("adc_bailout", true, &[Role::GlobalSetting]),
    kw("agate", true, &[Role::PigmentItem, Role::NormalItem]),
    kw("agate_turb", true, &[Role::PigmentItem, Role::NormalItem]),
    kw("albedo", false, &[]),
    kw("all", true, &[]),
    kw("all_intersections", true, &[]),
    kw("alpha", false, &[]),
    kw("altitude", true, &[]),
    kw("always_sample", false, &[]),
    kw("ambient", true, &[Role::FinishItem]),
    kw("ambient_light", true, &[Role::GlobalSetting]),
    kw("angle", true, &[Role::CameraItem, Role::RainbowItem]),
    kw("anisotropy", false, &[]),
    kw("aoi", true, &[Role::PigmentItem, Role::NormalItem]),
    kw("aperture", true, &[Role::CameraItem]),
    kw("append", true, &[Role::Directive]),
    kw("arc_angle", true, &[Role::RainbowItem]),
    kw("area_illumination", true, &[Role::LightItem]),
    kw("area_light", true, &[Role::LightItem]),
    kw("array", true, &[]),
    kw("asc", true, &[]),
    kw("ascii", true, &[]),
    kw("asin", true, &[]),
    kw("asinh", true, &[]),
    kw("assumed_gamma", true, &[Role::GlobalSetting]),
    kw("atan", true, &[]),
    kw("atan2", true, &[]),
    kw("atanh", true, &[]),
    kw("autostop", false, &[]),
    kw("average", true, &[Role::PigmentItem]),
    kw("b_spline", true, &[]),
    kw("background", true, &[Role::Statement]),
    kw("bezier_spline", true, &[]),
    kw("bicubic_patch", true, &[Role::Statement, Role::Shape]),
    kw("bitwise_and", true, &[]),
    kw("bitwise_or", true, &[]),
    kw("bitwise_xor", true, &[]),
    kw("black_hole", true, &[]),
    kw("blob", true, &[Role::Statement, Role::Shape]),
    kw("blue", true, &[]),
    kw("blur_samples", true, &[Role::CameraItem]),
    kw("bmp", false, &[]),
    kw("bokeh", true, &[Role::CameraItem]),
    kw("bounded_by", true, &[Role::ObjectModifier]),
    kw("box", true, &[Role::Statement, Role::Shape]),
    kw("boxed", true, &[Role::PigmentItem, Role::NormalItem]),
    kw("bozo", true, &[Role::PigmentItem, Role::NormalItem]),
    kw("break", true, &[Role::Directive]),
    kw("brick", true, &[Role::PigmentItem, Role::NormalItem]),
    kw("brick_size", true, &[Role::PigmentItem, Role::NormalItem]),
    kw("brightness", false, &[]),
    kw("brilliance", true, &[Role::FinishItem]),
    kw("bump_map", true, &[Role::NormalItem]),
    kw("bump_size", true, &[Role::NormalItem]),
    kw("bumps", true, &[Role::PigmentItem, Role::NormalItem]),
    kw("camera", true, &[Role::Statement]),
    kw("case", true, &[Role::Directive]),
    kw("caustics", true, &[Role::FinishItem, Role::InteriorItem]),
    kw("ceil", true, &[]),
    kw("cells", true, &[Role::PigmentItem, Role::NormalItem]),
    kw("charset", true, &[Role::GlobalSetting]),
    kw("checker", true, &[Role::PigmentItem, Role::NormalItem]),
    kw("chr", true, &[]),
    kw("circular", true, &[Role::LightItem]),
    kw("clipped_by", true, &[Role::ObjectModifier]),
    kw("clock", true, &[]),
    kw("clock_on", true, &[]),
    kw("collect", false, &[]),
    kw(
        "color",
        true,
        &[Role::PigmentItem, Role::LightItem, Role::FogItem],
    ),
    kw("color_map", true, &[Role::PigmentItem, Role::RainbowItem]),
    kw(
        "colour",
        true,
        &[Role::PigmentItem, Role::LightItem, Role::FogItem],
    ),
    kw("colour_map", true, &[Role::PigmentItem, Role::RainbowItem]),
    kw("component", true, &[]),
    kw("composite", false, &[]),
    kw("concat", true, &[]),
    kw("cone", true, &[Role::Statement, Role::Shape]),
    kw("confidence", true, &[Role::CameraItem]),
    kw("conic_sweep", true, &[]),
    kw("conserve_energy", true, &[Role::FinishItem]),
    kw("constant", false, &[]),
    kw("contained_by", true, &[]),
    kw("control0", true, &[Role::PigmentItem, Role::NormalItem]),
    kw("control1", true, &[Role::PigmentItem, Role::NormalItem]),
    kw("coords", true, &[Role::NormalItem]),
    kw("cos", true, &[]),
    kw("cosh", true, &[]),
    kw("count", false, &[]),
    kw("crackle", true, &[Role::PigmentItem, Role::NormalItem]),
    kw("crand", true, &[Role::FinishItem]),
    kw("cube", true, &[]),
    kw(
        "cubic",
        true,
        &[
            Role::Statement,
            Role::Shape,
            Role::PigmentItem,
            Role::NormalItem,
        ],
    ),
    kw("cubic_spline", true, &[]),
    kw("cubic_wave", true, &[Role::PigmentItem, Role::NormalItem]),
    kw("cutaway_textures", false, &[]),
    kw(
        "cylinder",
        true,
        &[
            Role::Statement,
            Role::Shape,
            Role::CameraItem,
            Role::LightItem,
        ],
    ),
    kw("cylindrical", true, &[Role::PigmentItem, Role::NormalItem]),
    kw("datetime", false, &[]),
    kw("debug", true, &[Role::Directive]),
    kw("declaration", false, &[]),
    kw("declare", true, &[Role::Directive]),
    kw("default", true, &[Role::Directive]),
    kw("defined", true, &[]),
    kw("degrees", true, &[]),
    kw("density", false, &[]),
    kw("density_file", true, &[Role::PigmentItem, Role::NormalItem]),
    kw("density_map", false, &[]),
    kw("dents", true, &[Role::PigmentItem, Role::NormalItem]),
    kw("deprecated", true, &[]),
    kw("df3", true, &[]),
    kw("difference", true, &[Role::Statement, Role::Shape]),
    kw("diffuse", true, &[Role::FinishItem]),
    kw("dimension_size", true, &[]),
    kw("dimensions", true, &[]),
    kw("direction", true, &[Role::CameraItem, Role::RainbowItem]),
    kw("disc", true, &[Role::Statement, Role::Shape]),
    kw("dispersion", true, &[Role::InteriorItem]),
    kw("dispersion_samples", true, &[Role::InteriorItem]),
    kw("dist_exp", true, &[]),
    kw("distance", true, &[Role::FogItem, Role::RainbowItem]),
    kw("distance_maximum", false, &[]),
    kw("div", true, &[]),
    kw("double_illuminate", true, &[Role::ObjectModifier]),
    kw("dtag", false, &[]),
    kw("eccentricity", false, &[]),
    kw("else", true, &[Role::Directive]),
    kw("elseif", true, &[Role::Directive]),
    kw("emission", true, &[Role::FinishItem, Role::SkySphereItem]),
    kw("empty", false, &[]),
    kw("end", true, &[Role::Directive]),
    kw("error", true, &[Role::Directive]),
    kw("error_bound", false, &[]),
    kw("evaluate", true, &[]),
    kw("exp", true, &[]),
    kw("expand_thresholds", false, &[]),
    kw("exponent", true, &[Role::PigmentItem, Role::NormalItem]),
    kw("exr", false, &[]),
    kw("exterior", true, &[Role::PigmentItem, Role::NormalItem]),
    kw("extinction", false, &[]),
    kw("face_indices", true, &[]),
    kw("facets", true, &[Role::NormalItem]),
    kw("fade_color", true, &[Role::InteriorItem]),
    kw("fade_colour", true, &[Role::InteriorItem]),
    kw(
        "fade_distance",
        true,
        &[Role::LightItem, Role::InteriorItem],
    ),
    kw("fade_power", true, &[Role::LightItem, Role::InteriorItem]),
    kw("falloff", true, &[Role::LightItem]),
    kw("falloff_angle", true, &[Role::RainbowItem]),
    kw("false", true, &[]),
    kw("fclose", true, &[Role::Directive]),
    kw("file", false, &[]),
    kw("file_exists", true, &[]),
    kw("filter", true, &[]),
    kw("finish", true, &[Role::ObjectModifier, Role::TextureItem]),
    kw("fisheye", true, &[Role::CameraItem]),
    kw("flatness", true, &[]),
    kw("flip", true, &[]),
    kw("float", false, &[]),
    kw("floor", true, &[]),
    kw("focal_point", true, &[Role::CameraItem]),
    kw("fog", true, &[Role::Statement]),
    kw("fog_alt", true, &[Role::FogItem]),
    kw("fog_offset", true, &[Role::FogItem]),
    kw("fog_type", true, &[Role::FogItem]),
    kw("fopen", true, &[Role::Directive]),
    kw("for", true, &[Role::Directive]),
    kw("form", true, &[Role::PigmentItem, Role::NormalItem]),
    kw("frequency", true, &[Role::PigmentItem, Role::NormalItem]),
    kw("fresnel", true, &[]),
    kw("function", true, &[Role::PigmentItem, Role::NormalItem]),
    kw("gamma", true, &[]),
    kw("gather", false, &[]),
    kw("gif", true, &[]),
    kw("global", false, &[]),
    kw("global_lights", true, &[]),
    kw("global_settings", true, &[Role::Statement]),
    kw("gradient", true, &[Role::PigmentItem]),
    kw("granite", true, &[Role::PigmentItem, Role::NormalItem]),
    kw("gray", true, &[]),
    kw("gray_threshold", false, &[]),
    kw("green", true, &[]),
    kw("hdr", false, &[]),
    kw("height_field", true, &[Role::Statement, Role::Shape]),
    kw("hexagon", true, &[Role::PigmentItem, Role::NormalItem]),
    kw("hf_gray_16", true, &[Role::GlobalSetting]),
    kw("hierarchy", true, &[Role::ObjectModifier]),
    kw("hollow", true, &[Role::ObjectModifier]),
    kw("hypercomplex", true, &[]),
    kw("identifier", false, &[]),
    kw("if", true, &[Role::Directive]),
    kw("ifdef", true, &[Role::Directive]),
    kw("iff", false, &[]),
    kw("ifndef", true, &[Role::Directive]),
    kw("image_map", true, &[Role::PigmentItem]),
    kw(
        "image_pattern",
        true,
        &[Role::PigmentItem, Role::NormalItem],
    ),
    kw("importance", false, &[]),
    kw("include", true, &[Role::Directive]),
    kw("inside", true, &[]),
    kw("inside_vector", true, &[]),
    kw("int", true, &[]),
    kw("interior", true, &[Role::ObjectModifier]),
    kw("interior_texture", true, &[Role::ObjectModifier]),
    kw("internal", true, &[]),
    kw("interpolate", true, &[]),
    kw("intersection", true, &[Role::Statement, Role::Shape]),
    kw("intervals", false, &[]),
    kw("inverse", true, &[Role::ObjectModifier]),
    kw("ior", true, &[Role::FinishItem, Role::InteriorItem]),
    kw("irid", true, &[Role::FinishItem]),
    kw("irid_wavelength", true, &[Role::GlobalSetting]),
    kw("isosurface", true, &[Role::Statement, Role::Shape]),
    kw("jitter", true, &[Role::RainbowItem, Role::LightItem]),
    kw("jpeg", true, &[]),
    kw("julia", true, &[Role::PigmentItem, Role::NormalItem]),
    kw("julia_fractal", true, &[Role::Statement, Role::Shape]),
    kw("keyword", false, &[]),
    kw(
        "lambda",
        true,
        &[Role::PigmentItem, Role::NormalItem, Role::FogItem],
    ),
    kw("lathe", true, &[Role::Statement, Role::Shape]),
    kw("leopard", true, &[Role::PigmentItem, Role::NormalItem]),
    kw("light_group", true, &[Role::Shape]),
    kw("light_source", true, &[Role::Statement]),
    kw("linear_spline", true, &[]),
    kw("linear_sweep", true, &[]),
    kw("literal", false, &[]),
    kw("ln", true, &[]),
    kw("load_file", false, &[]),
    kw("local", true, &[Role::Directive]),
    kw("location", true, &[Role::CameraItem]),
    kw("log", true, &[]),
    kw("look_at", true, &[Role::CameraItem]),
    kw("looks_like", true, &[Role::LightItem]),
    kw("low_error_factor", false, &[]),
    kw("macro", true, &[Role::Directive]),
    kw("magnet", true, &[Role::PigmentItem, Role::NormalItem]),
    kw("major_radius", true, &[]),
    kw("mandel", true, &[Role::PigmentItem, Role::NormalItem]),
    kw("map", false, &[]),
    kw("map_type", true, &[]),
    kw("marble", true, &[Role::PigmentItem, Role::NormalItem]),
    kw("material", true, &[Role::ObjectModifier]),
    kw("material_map", true, &[Role::TextureItem]),
    kw(
        "matrix",
        true,
        &[
            Role::ObjectModifier,
            Role::TextureItem,
            Role::PigmentItem,
            Role::NormalItem,
            Role::CameraItem,
            Role::LightItem,
            Role::SkySphereItem,
            Role::FogItem,
        ],
    ),
    kw("max", true, &[]),
    kw("max_extent", true, &[]),
    kw("max_gradient", true, &[]),
    kw("max_intersections", false, &[]),
    kw("max_iteration", true, &[]),
    kw("max_sample", false, &[]),
    kw("max_trace", true, &[]),
    kw("max_trace_level", true, &[Role::GlobalSetting]),
    kw("maximum_reuse", false, &[]),
    kw("media", false, &[]),
    kw("media_attenuation", true, &[Role::LightItem]),
    kw("media_interaction", true, &[Role::LightItem]),
    kw("merge", true, &[Role::Statement, Role::Shape]),
    kw("mesh", true, &[Role::Statement, Role::Shape]),
    kw("mesh2", true, &[Role::Statement, Role::Shape]),
    kw("mesh_camera", true, &[Role::CameraItem]),
    kw("metallic", true, &[Role::FinishItem]),
    kw("method", false, &[]),
    kw("metric", true, &[Role::PigmentItem, Role::NormalItem]),
    kw("min", true, &[]),
    kw("min_extent", true, &[]),
    kw("minimum_reuse", false, &[]),
    kw("mm_per_unit", false, &[]),
    kw("mod", true, &[]),
    kw("mortar", true, &[Role::PigmentItem, Role::NormalItem]),
    kw("natural_spline", true, &[]),
    kw("nearest_count", false, &[]),
    kw("no", true, &[]),
    kw("no_bump_scale", true, &[Role::NormalItem]),
    kw("no_image", true, &[Role::ObjectModifier]),
    kw("no_radiosity", false, &[]),
    kw("no_reflection", true, &[Role::ObjectModifier]),
    kw("no_shadow", true, &[Role::ObjectModifier]),
    kw(
        "noise_generator",
        true,
        &[Role::PigmentItem, Role::NormalItem, Role::GlobalSetting],
    ),
    kw(
        "normal",
        true,
        &[Role::ObjectModifier, Role::TextureItem, Role::CameraItem],
    ),
    kw("normal_indices", true, &[]),
    kw("normal_map", true, &[Role::NormalItem]),
    kw("normal_vectors", true, &[]),
    kw("now", false, &[]),
    kw(
        "number_of_sides",
        true,
        &[Role::PigmentItem, Role::NormalItem],
    ),
    kw(
        "number_of_tiles",
        true,
        &[Role::PigmentItem, Role::NormalItem],
    ),
    kw("number_of_waves", true, &[Role::GlobalSetting]),
    kw("object", true, &[Role::Statement, Role::Shape]),
    kw(
        "octaves",
        true,
        &[Role::PigmentItem, Role::NormalItem, Role::FogItem],
    ),
    kw("of", false, &[]),
    kw("off", true, &[]),
    kw("offset", true, &[Role::PigmentItem, Role::NormalItem]),
    kw(
        "omega",
        true,
        &[Role::PigmentItem, Role::NormalItem, Role::FogItem],
    ),
    kw("omnimax", true, &[Role::CameraItem]),
    kw("on", true, &[]),
    kw("once", true, &[]),
    kw("onion", true, &[Role::PigmentItem, Role::NormalItem]),
    kw("open", true, &[]),
    kw("orient", true, &[Role::LightItem]),
    kw("orientation", true, &[]),
    kw("orthographic", true, &[Role::CameraItem]),
    kw("ovus", true, &[Role::Statement, Role::Shape]),
    kw("panoramic", true, &[Role::CameraItem]),
    kw("parallel", true, &[Role::LightItem]),
    kw("parameter", false, &[]),
    kw("parametric", true, &[Role::Statement, Role::Shape]),
    kw("pass_through", false, &[]),
    kw("pattern", true, &[Role::PigmentItem, Role::NormalItem]),
    kw("pavement", true, &[Role::PigmentItem, Role::NormalItem]),
    kw("perspective", true, &[Role::CameraItem]),
    kw("pgm", true, &[]),
    kw("phase", true, &[Role::PigmentItem, Role::NormalItem]),
    kw("phong", true, &[Role::FinishItem]),
    kw("phong_size", true, &[Role::FinishItem]),
    kw("photons", false, &[]),
    kw("pi", true, &[]),
    kw(
        "pigment",
        true,
        &[Role::ObjectModifier, Role::TextureItem, Role::SkySphereItem],
    ),
    kw("pigment_map", true, &[Role::PigmentItem]),
    kw(
        "pigment_pattern",
        true,
        &[Role::PigmentItem, Role::NormalItem],
    ),
    kw("planar", true, &[Role::PigmentItem, Role::NormalItem]),
    kw("plane", true, &[Role::Statement, Role::Shape]),
    kw("png", true, &[]),
    kw("point_at", true, &[Role::LightItem]),
    kw("poly", true, &[Role::Statement, Role::Shape]),
    kw("poly_wave", true, &[Role::PigmentItem, Role::NormalItem]),
    kw("polygon", true, &[Role::Statement, Role::Shape]),
    kw("polynomial", true, &[Role::Statement, Role::Shape]),
    kw("pot", false, &[]),
    kw("pow", true, &[]),
    kw("ppm", true, &[]),
    kw("precision", true, &[]),
    kw("precompute", true, &[]),
    kw("premultiplied", false, &[]),
    kw("pretrace_end", false, &[]),
    kw("pretrace_start", false, &[]),
    kw("prism", true, &[Role::Statement, Role::Shape]),
    kw("prod", false, &[]),
    kw("projected_through", true, &[Role::LightItem]),
    kw("pwr", true, &[]),
    kw("quadratic_spline", true, &[]),
    kw("quadric", true, &[Role::Statement, Role::Shape]),
    kw("quartic", true, &[Role::Statement, Role::Shape]),
    kw("quaternion", true, &[]),
    kw("quick_color", true, &[Role::PigmentItem]),
    kw("quick_colour", true, &[Role::PigmentItem]),
    kw("quilted", true, &[Role::PigmentItem, Role::NormalItem]),
    kw("radial", true, &[Role::PigmentItem, Role::NormalItem]),
    kw("radians", true, &[]),
    kw("radiosity", false, &[]),
    kw("radius", true, &[Role::LightItem]),
    kw("rainbow", true, &[Role::Statement]),
    kw("ramp_wave", true, &[Role::PigmentItem, Role::NormalItem]),
    kw("rand", true, &[]),
    kw("range", true, &[Role::Directive]),
    kw("ratio", false, &[]),
    kw("read", true, &[Role::Directive]),
    kw("reciprocal", true, &[]),
    kw("recursion_limit", false, &[]),
    kw("red", true, &[]),
    kw("reflection", true, &[Role::FinishItem]),
    kw("reflection_exponent", true, &[Role::FinishItem]),
    kw("refraction", true, &[Role::FinishItem, Role::InteriorItem]),
    kw("render", true, &[Role::Directive]),
    kw("repeat", true, &[]),
    kw(
        "rgb",
        true,
        &[Role::PigmentItem, Role::LightItem, Role::FogItem],
    ),
    kw(
        "rgbf",
        true,
        &[Role::PigmentItem, Role::LightItem, Role::FogItem],
    ),
    kw(
        "rgbft",
        true,
        &[Role::PigmentItem, Role::LightItem, Role::FogItem],
    ),
    kw(
        "rgbt",
        true,
        &[Role::PigmentItem, Role::LightItem, Role::FogItem],
    ),
    kw("right", true, &[Role::CameraItem]),
    kw("ripples", true, &[Role::PigmentItem, Role::NormalItem]),
    kw(
        "rotate",
        true,
        &[
            Role::ObjectModifier,
            Role::TextureItem,
            Role::PigmentItem,
            Role::NormalItem,
            Role::CameraItem,
            Role::LightItem,
            Role::SkySphereItem,
            Role::FogItem,
        ],
    ),
    kw("roughness", true, &[Role::FinishItem]),
    kw("samples", false, &[]),
    kw("save_file", false, &[]),
    kw("sblue", false, &[]),
    kw(
        "scale",
        true,
        &[
            Role::ObjectModifier,
            Role::TextureItem,
            Role::PigmentItem,
            Role::NormalItem,
            Role::CameraItem,
            Role::LightItem,
            Role::SkySphereItem,
            Role::FogItem,
        ],
    ),
    kw("scallop_wave", true, &[Role::PigmentItem, Role::NormalItem]),
    kw("scattering", false, &[]),
    kw("seed", true, &[]),
    kw("select", true, &[]),
    kw("sgreen", false, &[]),
    kw("shadowless", true, &[Role::LightItem]),
    kw("sin", true, &[]),
    kw("sine_wave", true, &[Role::PigmentItem, Role::NormalItem]),
    kw("sinh", true, &[]),
    kw("sint16be", true, &[]),
    kw("sint16le", true, &[]),
    kw("sint32be", true, &[]),
    kw("sint32le", true, &[]),
    kw("sint8", true, &[]),
    kw("size", true, &[Role::NormalItem]),
    kw("sky", true, &[Role::CameraItem]),
    kw("sky_sphere", true, &[Role::Statement]),
    kw("slice", true, &[]),
    kw("slope", true, &[Role::PigmentItem, Role::NormalItem]),
    kw("slope_map", true, &[Role::NormalItem]),
    kw("smooth", true, &[]),
    kw("smooth_triangle", true, &[Role::Statement, Role::Shape]),
    kw("solid", true, &[Role::PigmentItem, Role::NormalItem]),
    kw("sor", true, &[Role::Statement, Role::Shape]),
    kw("spacing", false, &[]),
    kw("specular", true, &[Role::FinishItem]),
    kw("sphere", true, &[Role::Statement, Role::Shape]),
    kw("sphere_sweep", true, &[Role::Statement, Role::Shape]),
    kw(
        "spherical",
        true,
        &[Role::PigmentItem, Role::NormalItem, Role::CameraItem],
    ),
    kw("spiral1", true, &[Role::PigmentItem, Role::NormalItem]),
    kw("spiral2", true, &[Role::PigmentItem, Role::NormalItem]),
    kw("spline", true, &[]),
    kw("split_union", true, &[Role::ObjectModifier]),
    kw("spotlight", true, &[Role::LightItem]),
    kw("spotted", true, &[Role::PigmentItem, Role::NormalItem]),
    kw("sqr", true, &[]),
    kw("sqrt", true, &[]),
    kw("square", true, &[Role::PigmentItem, Role::NormalItem]),
    kw("sred", false, &[]),
    kw("srgb", true, &[]),
    kw("srgbf", false, &[]),
    kw("srgbft", false, &[]),
    kw("srgbt", false, &[]),
    kw("statistics", true, &[Role::Directive]),
    kw("steps", false, &[]),
    kw("str", true, &[]),
    kw("strcmp", true, &[]),
    kw("strength", true, &[]),
    kw("string", false, &[]),
    kw("strlen", true, &[]),
    kw("strlwr", true, &[]),
    kw("strupr", true, &[]),
    kw("sturm", true, &[Role::ObjectModifier]),
    kw("substr", true, &[]),
    kw("subsurface", false, &[]),
    kw("sum", false, &[]),
    kw("superellipsoid", true, &[Role::Statement, Role::Shape]),
    kw("switch", true, &[Role::Directive]),
    kw("sys", true, &[]),
    kw("t", true, &[]),
    kw("tan", true, &[]),
    kw("tanh", true, &[]),
    kw("target", false, &[]),
    kw("text", true, &[Role::Statement, Role::Shape]),
    kw("texture", true, &[Role::ObjectModifier]),
    kw("texture_list", true, &[]),
    kw("texture_map", true, &[Role::TextureItem]),
    kw("tga", true, &[]),
    kw("thickness", true, &[]),
    kw("threshold", true, &[]),
    kw("tiff", false, &[]),
    kw("tightness", true, &[Role::LightItem]),
    kw("tile2", true, &[]),
    kw("tiles", true, &[Role::TextureItem]),
    kw("tiling", true, &[Role::PigmentItem, Role::NormalItem]),
    kw("tolerance", true, &[]),
    kw("toroidal", true, &[]),
    kw("torus", true, &[Role::Statement, Role::Shape]),
    kw("trace", true, &[]),
    kw(
        "transform",
        true,
        &[
            Role::ObjectModifier,
            Role::TextureItem,
            Role::PigmentItem,
            Role::NormalItem,
            Role::CameraItem,
            Role::LightItem,
            Role::SkySphereItem,
            Role::FogItem,
        ],
    ),
    kw(
        "translate",
        true,
        &[
            Role::ObjectModifier,
            Role::TextureItem,
            Role::PigmentItem,
            Role::NormalItem,
            Role::CameraItem,
            Role::LightItem,
            Role::SkySphereItem,
            Role::FogItem,
        ],
    ),
    kw("translucency", false, &[]),
    kw("transmit", true, &[]),
    kw("triangle", true, &[Role::Statement, Role::Shape]),
    kw(
        "triangle_wave",
        true,
        &[Role::PigmentItem, Role::NormalItem],
    ),
    kw("triangular", true, &[Role::PigmentItem, Role::NormalItem]),
    kw("true", true, &[]),
    kw("ttf", true, &[]),
    kw("turb_depth", true, &[Role::FogItem]),
    kw(
        "turbulence",
        true,
        &[Role::PigmentItem, Role::NormalItem, Role::FogItem],
    ),
    kw("type", true, &[]),
    kw("u", true, &[]),
    kw("u_steps", true, &[]),
    kw("uint16be", true, &[]),
    kw("uint16le", true, &[]),
    kw("uint8", true, &[]),
    kw("ultra_wide_angle", true, &[Role::CameraItem]),
    kw("undeclared", false, &[]),
    kw("undef", true, &[Role::Directive]),
    kw("unfinished", false, &[]),
    kw("union", true, &[Role::Statement, Role::Shape]),
    kw(
        "up",
        true,
        &[Role::CameraItem, Role::FogItem, Role::RainbowItem],
    ),
    kw("use_alpha", true, &[]),
    kw("use_color", true, &[]),
    kw("use_colour", true, &[]),
    kw("use_index", true, &[]),
    kw("utf8", true, &[]),
    kw("uv", false, &[]),
    kw("uv_indices", true, &[]),
    kw("uv_mapping", true, &[Role::TextureItem, Role::PigmentItem]),
    kw("uv_vectors", true, &[]),
    kw("v", true, &[]),
    kw("v_steps", true, &[]),
    kw("val", true, &[]),
    kw("variance", true, &[Role::CameraItem]),
    kw("vaxis_rotate", true, &[]),
    kw("vcross", true, &[]),
    kw("vdot", true, &[]),
    kw("vector", false, &[]),
    kw("version", true, &[Role::Directive]),
    kw("vertex_vectors", true, &[]),
    kw("vlength", true, &[]),
    kw("vnormalize", true, &[]),
    kw("vrotate", true, &[]),
    kw("vstr", true, &[]),
    kw("vturbulence", true, &[]),
    kw("warning", true, &[Role::Directive]),
    kw("warp", true, &[Role::PigmentItem, Role::NormalItem]),
    kw("water_level", true, &[]),
    kw("waves", true, &[Role::PigmentItem, Role::NormalItem]),
    kw("while", true, &[Role::Directive]),
    kw("width", true, &[Role::RainbowItem]),
    kw("wood", true, &[Role::PigmentItem, Role::NormalItem]),
    kw("wrinkles", true, &[Role::PigmentItem, Role::NormalItem]),
    kw("write", true, &[Role::Directive]),
    kw("x", true, &[]),
    kw("xyz", true, &[]),
    kw("y", true, &[]),
    kw("yes", true, &[]),
    kw("z", true, &[]),
    kw("{", false, &[]),
    kw("|", false, &[]),
    kw("}", false, &[]),
    kw("~", false, &[]),
];

/// The table indexed by word, made once.
static INDEX: std::sync::LazyLock<rustc_hash::FxHashMap<&'static str, &'static Keyword>> =
    std::sync::LazyLock::new(|| KEYWORDS.iter().map(|k| (k.word, k)).collect());

/// The table entry of `word`.
pub fn lookup(word: &str) -> Option<&'static Keyword> {
    INDEX.get(word).copied()
}

/// True when `word` is reserved by POV-Ray 3.7 and so cannot be declared.
pub fn is_reserved(word: &str) -> bool {
    lookup(word).is_some()
}

/// True when `word` is a POV-Ray 3.7 keyword that povrs does not implement yet.
pub fn is_unsupported_keyword(word: &str) -> bool {
    lookup(word).is_some_and(|k| !k.supported)
}

/// True when `word` has `role` (and povrs implements it).
pub fn has_role(word: &str, role: Role) -> bool {
    lookup(word).is_some_and(|k| k.supported && k.roles.contains(&role))
}

/// True when `#word` is a POV-Ray directive.
pub fn is_directive(word: &str) -> bool {
    lookup(word).is_some_and(|k| k.roles.contains(&Role::Directive))
}

/// True when `#word` is a POV-Ray directive that povrs does not implement yet (none is
/// left; kept for the directives of later POV-Ray versions).
pub fn is_unsupported_directive(word: &str) -> bool {
    lookup(word).is_some_and(|k| !k.supported && k.roles.contains(&Role::Directive))
}

/// The words of a role, in table order.
pub fn words(role: Role) -> impl Iterator<Item = &'static str> {
    KEYWORDS
        .iter()
        .filter(move |k| k.supported && k.roles.contains(&role))
        .map(|k| k.word)
}

/// "a finish item (ambient, brilliance, …)": what a message says was expected.
pub fn expected(role: Role) -> String {
    let list: Vec<&str> = words(role).collect();
    let tail = if role == Role::Statement {
        ", or a directive"
    } else {
        ""
    };
    format!("{} ({}{tail})", role.noun(), list.join(", "))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn table_is_sorted_for_binary_search() {
        assert!(KEYWORDS.windows(2).all(|w| w[0].word < w[1].word));
    }

    #[test]
    fn lookups() {
        assert!(is_unsupported_keyword("photons"));
        assert!(!is_unsupported_keyword("sphere"));
        assert!(is_reserved("sphere") && is_reserved("photons"));
        assert!(!is_reserved("Sphere"));
        assert!(!is_unsupported_directive("include"));
        assert!(is_directive("while") && !is_directive("sphere"));
        assert!(has_role("object", Role::Statement));
        assert!(has_role("plane", Role::Shape) && !has_role("photons", Role::Shape));
    }

    #[test]
    fn expected_lists_come_from_the_table() {
        let e = expected(Role::FinishItem);
        assert!(
            e.starts_with(
                "a finish item (ambient, brilliance, caustics, conserve_energy, crand, diffuse"
            ),
            "{e}"
        );
        assert!(e.contains("reflection"), "{e}");
        assert!(!e.contains("sphere") && !e.contains("fade_power"), "{e}");
    }

    #[test]
    fn every_role_word_is_implemented() {
        for k in KEYWORDS {
            assert!(
                k.supported || k.roles.iter().all(|r| *r == Role::Directive),
                "{}",
                k.word
            );
        }
    }
}
