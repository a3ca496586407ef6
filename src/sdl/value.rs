//! What an identifier can hold: every kind of value POV-Ray's `#declare` and `#local`
//! accept, macro parameters pass and arrays store.

use std::sync::Arc;

use super::ast::*;
use super::numeric::Numeric;
use super::token::Span;

/// A declared value.
#[derive(Debug, Clone, PartialEq)]
pub enum Value {
    /// A float, vector or colour.
    Num(Numeric),
    /// A string (escapes already resolved).
    Str(String),
    /// An array, possibly multi-dimensional, with unset elements.
    Array(Box<ArrayValue>),
    /// An object (shape with its modifiers), shared between its uses.
    Object(Arc<ObjectNode>),
    /// `texture { }` (a layered texture is several).
    Texture(Vec<TextureNode>),
    /// `pigment { }`
    Pigment(PigmentNode),
    /// `normal { }`
    Normal(NormalNode),
    /// `finish { }`
    Finish(FinishNode),
    /// `interior { }`
    Interior(InteriorNode),
    /// `material { }`
    Material(MaterialNode),
    /// `camera { }`
    Camera(Vec<Spanned<CameraItem>>),
    /// `light_source { }`
    Light(Box<LightSourceNode>),
    /// `sky_sphere { }`
    SkySphere(SkySphereNode),
    /// `fog { }`
    Fog(FogNode),
    /// `rainbow { }`
    Rainbow(RainbowNode),
    /// `transform { }`: the elementary transforms in order.
    Transform(Vec<TransformOp>),
    /// `color_map { }`
    ColourMap(Vec<(f64, ColourValue)>),
    /// A macro.
    Macro(Arc<MacroDef>),
    /// A user function (`function { … }`), compiled.
    Function(Arc<crate::vm::Function>),
    /// `spline { }`
    Spline(Arc<crate::scene::spline::Spline>),
    /// A file opened with `#fopen` (its handle).
    File(usize),
}

/// `array[d1][d2]… [{ … }]`: the sizes of each dimension and the elements in row-major
/// order; `None` where an element was never set.
#[derive(Debug, Clone, PartialEq)]
pub struct ArrayValue {
    /// Size of each dimension.
    pub dims: Vec<usize>,
    /// The elements, row-major.
    pub items: Vec<Option<Value>>,
}

/// A macro: where its body is, and its parameters.
#[derive(Debug, Clone, PartialEq)]
pub struct MacroDef {
    /// Its name.
    pub name: Arc<str>,
    /// Parameter names, and whether each is `optional`.
    pub params: Vec<(Arc<str>, bool)>,
    /// The parameter names' numbers in the symbol tables of the parse that read the
    /// macro ([`crate::sdl::symbols::Sym`]), in the order of `params`.
    pub param_syms: Vec<crate::sdl::symbols::Sym>,
    /// The source text of the body and the byte where it starts (just after `)`).
    pub body: Span,
    /// Where `#macro` was written.
    pub declared_at: Span,
}

impl Value {
    /// A float.
    pub fn float(x: f64) -> Self {
        Value::Num(Numeric::float(x))
    }

    /// A short name of the kind of value, for messages ("a float", "an object", …).
    pub fn kind_name(&self) -> &'static str {
        match self {
            Value::Num(n) => n.kind_name(),
            Value::Str(_) => "a string",
            Value::Array(_) => "an array",
            Value::Object(_) => "an object",
            Value::Texture(_) => "a texture",
            Value::Pigment(_) => "a pigment",
            Value::Normal(_) => "a normal",
            Value::Finish(_) => "a finish",
            Value::Interior(_) => "an interior",
            Value::Material(_) => "a material",
            Value::Camera(_) => "a camera",
            Value::Light(_) => "a light source",
            Value::SkySphere(_) => "a sky_sphere",
            Value::Fog(_) => "a fog",
            Value::Rainbow(_) => "a rainbow",
            Value::Transform(_) => "a transform",
            Value::ColourMap(_) => "a color_map",
            Value::Macro(_) => "a macro",
            Value::Function(_) => "a function",
            Value::Spline(_) => "a spline",
            Value::File(_) => "a file",
        }
    }

    /// The numeric value, if this is one.
    pub fn as_num(&self) -> Option<Numeric> {
        match self {
            Value::Num(n) => Some(*n),
            _ => None,
        }
    }
}

impl ArrayValue {
    /// An array of the given sizes with every element unset.
    /// The row-major position of the element at `indices` (truncated), if in range.
    pub fn flat_index(&self, indices: &[f64]) -> Option<usize> {
        if indices.len() != self.dims.len() {
            return None;
        }
        let mut flat = 0usize;
        for (&i, &d) in indices.iter().zip(&self.dims) {
            let i = i.trunc();
            if i < 0.0 || i >= d as f64 {
                return None;
            }
            flat = flat * d + i as usize;
        }
        Some(flat)
    }

    /// An array of the given sizes with every element unset.
    pub fn new(dims: Vec<usize>) -> Self {
        let n = dims.iter().product();
        ArrayValue {
            dims,
            items: vec![None; n],
        }
    }
}
