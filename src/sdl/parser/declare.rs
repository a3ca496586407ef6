//! Values of every kind, as `#declare`, `#local`, macro arguments and array initialisers
//! read them (POV-Ray's `Parse_RValue`); identifiers with array indices; `object { }`;
//! include files found and read.

use std::path::{Path, PathBuf};
use std::sync::Arc;

use super::*;
use crate::sdl::value::ArrayValue;

impl<'a> Parser<'a> {
    /// A value of any kind: a string, an array, an object, a texture, pigment, normal,
    /// finish, camera, light source, transform or colour map, a declared identifier of
    /// any kind, or a float/vector/colour expression.
    pub(super) fn parse_rvalue(&mut self) -> PResult<Value> {
        let t = *self.peek()?;
        if matches!(
            t.kind,
            TokenKind::Number(_) | TokenKind::Ident(_) | TokenKind::Punct('(' | '-' | '+' | '!')
        ) && let Some(v) = self.try_compiled(super::compiled::Level::Sum)
        {
            return Ok(Value::Num(v));
        }
        let TokenKind::Ident(w) = t.kind else {
            if let TokenKind::Str(_) = t.kind {
                return Ok(Value::Str(self.parse_string()?));
            }
            return Ok(Value::Num(self.parse_expr()?));
        };
        /// What a declared name holds, as far as reading a value needs to know.
        enum Held {
            Num(Numeric, Span),
            Str,
            Callable,
            Other,
        }
        let held = self.symbols.lookup(w).map(|e| {
            let e = e.borrow();
            match &e.value {
                Value::Num(n) => Held::Num(*n, e.declared_at),
                Value::Str(_) => Held::Str,
                Value::Function(_) | Value::Spline(_) => Held::Callable,
                _ => Held::Other,
            }
        });
        match held {
            Some(Held::Str) => return Ok(Value::Str(self.parse_string()?)),
            None if super::strings::STRING_FUNCTIONS.contains(&w) => {
                return Ok(Value::Str(self.parse_string()?));
            }
            Some(Held::Num(n, at)) => {
                // A number starts an expression, with the name's value as its first
                // operand (what the expression would read for it).
                self.next()?;
                self.used_symbol = Some((w, at));
                self.primed = Some(n);
                return Ok(Value::Num(self.parse_expr()?));
            }
            // A function or spline called starts an expression.
            Some(Held::Callable)
                if self
                    .raw_after(t)
                    .is_some_and(|a| a.kind == TokenKind::Punct('(')) =>
            {
                return Ok(Value::Num(self.parse_expr()?));
            }
            Some(_) => {
                self.next()?;
                let v = self.identifier_value(w)?.expect("declared");
                if let Value::Num(n) = v {
                    // An array element that is a number starts an expression.
                    self.primed = Some(n);
                    return Ok(Value::Num(self.parse_expr()?));
                }
                return Ok(v);
            }
            None => {}
        }
        Ok(match w {
            "array" => {
                self.next()?;
                Value::Array(Box::new(self.parse_array(t)?))
            }
            "function" => {
                self.next()?;
                self.parse_function_value(t)?
            }
            "spline" => {
                self.next()?;
                Value::Spline(Arc::new(self.parse_spline()?))
            }
            w if object_word(w) => {
                self.next()?;
                Value::Object(Arc::new(self.parse_object_after(t)?))
            }
            "texture" => {
                self.next()?;
                let mut layers = vec![self.parse_texture()?];
                // More `texture { }` right after are layers of the same texture.
                while self.without_directives(|p| p.peek().copied())?.kind
                    == TokenKind::Ident("texture")
                {
                    self.next()?;
                    layers.push(self.parse_texture()?);
                }
                Value::Texture(layers)
            }
            "pigment" => {
                self.next()?;
                Value::Pigment(self.parse_pigment()?)
            }
            "normal" => {
                self.next()?;
                Value::Normal(self.parse_normal()?)
            }
            "finish" => {
                self.next()?;
                Value::Finish(self.parse_finish()?)
            }
            "interior" => {
                self.next()?;
                Value::Interior(self.parse_interior()?)
            }
            "material" => {
                self.next()?;
                Value::Material(self.parse_material()?)
            }
            "camera" => {
                self.next()?;
                Value::Camera(self.parse_camera()?)
            }
            "light_source" => {
                self.next()?;
                Value::Light(Box::new(self.parse_light()?))
            }
            "transform" => {
                self.next()?;
                Value::Transform(self.parse_transform_block()?)
            }
            "sky_sphere" => {
                self.next()?;
                Value::SkySphere(self.parse_sky_sphere(t.span)?)
            }
            "fog" => {
                self.next()?;
                Value::Fog(self.parse_fog()?)
            }
            "rainbow" => {
                self.next()?;
                Value::Rainbow(self.parse_rainbow(t.span)?)
            }
            "color_map" | "colour_map" => {
                self.next()?;
                Value::ColourMap(self.parse_colour_map()?)
            }
            w if COLOUR_WORDS.contains(&w) => {
                Value::Num(Numeric::from_colour(self.parse_colour()?))
            }
            w if is_unsupported_keyword(w) && !is_expression_word(w) => {
                return Err(self.expected(t, "a value"));
            }
            _ => Value::Num(self.parse_expr()?),
        })
    }

    /// `array[d1][d2]… [{ v, v, … }]` after the `array` keyword `t`.
    fn parse_array(&mut self, t: Token<'a>) -> PResult<ArrayValue> {
        let mut dims = Vec::new();
        while self
            .without_directives(|p| p.peek().copied())?
            .kind
            .is_punct('[')
        {
            self.next()?;
            let at = self.peek()?.span;
            let n = self.parse_float()?;
            self.expect_punct(']', "to close the array size")?;
            if n < 1.0 || n.trunc() > 1e8 {
                return Err(self.error(
                    at.to(self.last_span),
                    format!("an array dimension must be from 1 to 100000000, found {n}"),
                    "bad size",
                ));
            }
            dims.push(n as usize);
        }
        if dims.is_empty() {
            return Err(self.error(t.span, "`array` needs its size: `array[N]`", "missing size"));
        }
        let total: usize = dims.iter().product();
        if total > 100_000_000 {
            return Err(self.error(
                t.span.to(self.last_span),
                format!("this array would have {total} elements, more than 100000000"),
                "too large",
            ));
        }
        let mut a = ArrayValue::new(dims);
        // What follows the sizes is looked at without carrying out a directive there,
        // which must wait until this array is declared.
        if self
            .without_directives(|p| p.peek().copied())?
            .kind
            .is_punct('{')
        {
            let mut filled = 0;
            self.parse_initialiser(&mut a, 0, &mut filled)?;
        }
        Ok(a)
    }

    /// `{ … }` for dimension `dim` of `a`, filling elements from `*next` on.
    fn parse_initialiser(
        &mut self,
        a: &mut ArrayValue,
        dim: usize,
        next: &mut usize,
    ) -> PResult<()> {
        let open = self.expect_punct('{', "to start the array's initialiser")?;
        let size = a.dims[dim];
        let mut count = 0;
        loop {
            if self.peek()?.kind.is_punct('}') {
                break;
            }
            if count == size {
                let t = *self.peek()?;
                return Err(self.error(
                    t.span,
                    format!(
                        "too many elements in this array initialiser: the dimension has {size}"
                    ),
                    "one too many",
                ));
            }
            if dim + 1 < a.dims.len() {
                self.parse_initialiser(a, dim + 1, next)?;
            } else {
                let v = self.parse_rvalue()?;
                a.items[*next] = Some(v);
                *next += 1;
            }
            count += 1;
            // The commas between elements may be left out, as in POV-Ray.
            self.eat_punct(',')?;
        }
        let close = self.expect_punct('}', "to close the array's initialiser")?;
        if count < size {
            return Err(self.error(
                open.to(close),
                format!("this array initialiser has {count} element(s), the dimension has {size}"),
                "too few elements",
            ));
        }
        Ok(())
    }

    /// The value of the declared identifier `word` (just read), after the `[i][j]…` that
    /// follow it: of an array only the element is copied, never the whole array. `None`
    /// when `word` is not declared.
    pub(super) fn identifier_value(&mut self, word: &str) -> PResult<Option<Value>> {
        let Some(entry) = self.symbols.lookup(word).cloned() else {
            return Ok(None);
        };
        let rank = match &entry.borrow().value {
            Value::Array(a) => a.dims.len(),
            other => return Ok(Some(other.clone())),
        };
        if self.without_directives(|p| p.peek().copied())?.kind != TokenKind::Punct('[') {
            return Ok(Some(entry.borrow().value.clone()));
        }
        let mut indices = Vec::new();
        // No look past the last index: a directive after it must not run before the
        // element is used (`#local A[i] = B[j]` followed by `#local j = j + 1;`).
        while indices.len() < rank && self.peek()?.kind.is_punct('[') {
            self.next()?;
            let at = self.peek()?.span;
            let i = self.parse_float()?;
            indices.push((i, at.to(self.last_span)));
            self.expect_punct(']', "to close the array index")?;
        }
        let sym = entry.borrow();
        let Value::Array(a) = &sym.value else {
            // An index expression redeclared the array (a macro can).
            return Ok(Some(sym.value.clone()));
        };
        let flat = self.array_index(a, &indices, word)?;
        match &a.items[flat] {
            Some(e) => Ok(Some(e.clone())),
            None => {
                let span = indices[0].1.to(self.last_span);
                Err(self.error(
                    span,
                    format!(
                        "element {} of array `{word}` is used before it is set",
                        indices
                            .iter()
                            .map(|(i, _)| format!("[{}]", i.trunc()))
                            .collect::<String>()
                    ),
                    "not set",
                ))
            }
        }
    }

    /// An object statement whose first word `t` was read: a shape, or
    /// `object { Name | shape  modifiers }`.
    pub(super) fn parse_object_after(&mut self, t: Token<'a>) -> PResult<ObjectNode> {
        let shape = match t.kind {
            TokenKind::Ident("sphere") => Some(self.parse_sphere()),
            TokenKind::Ident("triangle") => Some(self.parse_triangle()),
            TokenKind::Ident("smooth_triangle") => Some(self.parse_smooth_triangle()),
            TokenKind::Ident("mesh") => Some(self.parse_mesh()),
            TokenKind::Ident("mesh2") => Some(self.parse_mesh2()),
            TokenKind::Ident("plane") => Some(self.parse_plane()),
            TokenKind::Ident("box") => Some(self.parse_box()),
            TokenKind::Ident("cylinder") => Some(self.parse_cylinder()),
            TokenKind::Ident("cone") => Some(self.parse_cone()),
            TokenKind::Ident("disc") => Some(self.parse_disc()),
            TokenKind::Ident(
                w @ ("torus" | "quadric" | "poly" | "cubic" | "quartic" | "polynomial"),
            ) => Some(self.parse_polynomial_shape(w)),
            TokenKind::Ident("superellipsoid") => Some(self.parse_superellipsoid()),
            TokenKind::Ident("ovus") => Some(self.parse_ovus()),
            TokenKind::Ident("bicubic_patch") => Some(self.parse_bicubic_patch()),
            TokenKind::Ident("julia_fractal") => Some(self.parse_julia_fractal()),
            TokenKind::Ident("sor") => Some(self.parse_sor()),
            TokenKind::Ident("lathe") => Some(self.parse_lathe()),
            TokenKind::Ident("prism") => Some(self.parse_prism()),
            TokenKind::Ident("blob") => Some(self.parse_blob()),
            TokenKind::Ident("sphere_sweep") => Some(self.parse_sphere_sweep()),
            TokenKind::Ident("parametric") => Some(self.parse_parametric()),
            TokenKind::Ident("isosurface") => Some(self.parse_isosurface()),
            TokenKind::Ident("polygon") => Some(self.parse_polygon()),
            TokenKind::Ident("height_field") => Some(self.parse_height_field()),
            TokenKind::Ident("text") => Some(self.parse_text()),
            TokenKind::Ident("union") => Some(self.parse_csg(CsgOp::Union, "union")),
            TokenKind::Ident("merge") => Some(self.parse_csg(CsgOp::Merge, "merge")),
            TokenKind::Ident("intersection") => {
                Some(self.parse_csg(CsgOp::Intersection, "intersection"))
            }
            TokenKind::Ident("difference") => Some(self.parse_csg(CsgOp::Difference, "difference")),
            TokenKind::Ident("light_group") => Some(self.parse_light_group()),
            _ => None,
        };
        if let Some(o) = shape {
            let mut o = o?;
            o.default_texture = self.default_texture.clone();
            return Ok(o);
        }
        self.expect_punct('{', "after `object`")?;
        self.parse_object_body("object")
    }

    /// The inside of `object { }` (or `looks_like { }`, `projected_through { }`) after
    /// its `{`: an object identifier or a shape, then modifiers up to `}` (POV-Ray
    /// `Parse_Object` then `Parse_Object_Mods`).
    pub(super) fn parse_object_body(&mut self, block: &str) -> PResult<ObjectNode> {
        Ok(self.parse_object_body_split(block)?.0)
    }

    /// [`Parser::parse_object_body`], with how many of the object's modifiers were
    /// written inside the object itself (before the ones following it in the block).
    pub(super) fn parse_object_body_split(&mut self, block: &str) -> PResult<(ObjectNode, usize)> {
        let inner = self.next()?;
        let mut base = match inner.kind {
            TokenKind::Ident(w) if object_word(w) => self.parse_object_after(inner)?,
            TokenKind::Ident(w) if self.symbols.contains(w) => {
                match self.identifier_value(w)?.expect("declared") {
                    Value::Object(o) => Arc::unwrap_or_clone(o),
                    // A light source is an object too (POV-Ray `Parse_Object`).
                    Value::Light(l) if block == "object" => ObjectNode {
                        shape: ShapeNode::Light(l),
                        modifiers: Vec::new(),
                        default_texture: None,
                        linked_default: None,
                    },
                    other => {
                        return Err(self.error(
                            inner.span,
                            format!(
                                "expected an object identifier or shape in `{block} {{ }}`, found `{w}`, which is {}",
                                other.kind_name()
                            ),
                            "not an object",
                        ));
                    }
                }
            }
            _ => {
                return Err(self.expected(
                    inner,
                    &format!("an object identifier or shape in `{block} {{ }}`"),
                ));
            }
        };
        let own = base.modifiers.len();
        let more = self.parse_object_modifiers(block)?;
        // A copied object without a texture of its own gets one from the `#default` in
        // effect at its first material modifier (`Parse_Object_Mods` copies
        // `Default_Texture` then).
        let material = |m: &Spanned<ObjectModifier>| {
            matches!(
                m.value,
                ObjectModifier::Texture(_)
                    | ObjectModifier::Pigment(_)
                    | ObjectModifier::Normal(_)
                    | ObjectModifier::Finish(_)
                    | ObjectModifier::Material(_)
            )
        };
        if !base.modifiers.iter().any(material) && more.iter().any(material) {
            base.default_texture = self.default_texture.clone();
        }
        base.modifiers.extend(more);
        Ok((base, own))
    }

    /// `transform { Name | transforms… [inverse] }`.
    pub(super) fn parse_transform_block(&mut self) -> PResult<Vec<TransformOp>> {
        self.expect_punct('{', "after `transform`")?;
        let mut ops = Vec::new();
        loop {
            let t = *self.peek()?;
            match t.kind {
                TokenKind::Punct('}') => {
                    self.next()?;
                    return Ok(ops);
                }
                TokenKind::Ident("inverse") => {
                    self.next()?;
                    let t = crate::scene::transform::Transform::from_op(
                        &super::object::compose_ops(&ops),
                    );
                    let inverse = crate::scene::transform::Transform {
                        matrix: t.inverse,
                        inverse: t.matrix,
                    };
                    ops = vec![TransformOp::Matrix(inverse.to_pov_values())];
                }
                TokenKind::Ident(w) => {
                    if let Some(Value::Transform(more)) = self.symbol_value(w) {
                        self.next()?;
                        ops.extend(more);
                        continue;
                    }
                    match self.parse_transform(w)? {
                        Some(op) => ops.push(op),
                        None => {
                            return Err(self.expected(
                                t,
                                "a transform (scale, rotate, translate, a declared transform) or `}` in `transform`",
                            ));
                        }
                    }
                }
                _ => {
                    return Err(self.expected(
                        t,
                        "a transform (scale, rotate, translate, a declared transform) or `}` in `transform`",
                    ));
                }
            }
        }
    }

    /// Finds an include file as POV-Ray does and reads it into the source map (once:
    /// a file included again is the same text).
    pub(super) fn load_include(
        &mut self,
        name: &str,
        at: Span,
    ) -> PResult<crate::sdl::token::FileId> {
        let dirs = self.include_dirs();
        let found = locate(name, &dirs);
        let Some(path) = found else {
            let searched: Vec<String> = dirs.iter().map(|d| d.display().to_string()).collect();
            return Err(self.error(
                at,
                format!(
                    "cannot open include file \"{name}\" (looked in {})",
                    if searched.is_empty() {
                        "the current folder".to_string()
                    } else {
                        searched.join(", ")
                    }
                ),
                "include file not found",
            ));
        };
        if let Err(refusal) = self
            .ctx
            .file_access
            .check(&path, crate::file_access::Access::Read)
        {
            return Err(self.error(
                at,
                format!("cannot include \"{name}\": {refusal}"),
                "not permitted",
            ));
        }
        let shown = path
            .strip_prefix(".")
            .unwrap_or(&path)
            .display()
            .to_string();
        if let Some(id) = self.sources.find(&shown) {
            return Ok(id);
        }
        let bytes = read_bounded(&path, self.ctx.max_file_bytes).map_err(|e| {
            self.error(
                at,
                format!("cannot read include file \"{shown}\": {e}"),
                "include file",
            )
        })?;
        Ok(self.add_source(SourceFile::from_bytes(shown, bytes)))
    }

    /// The folders searched for include files, in order: the scene's folder, the `+L`
    /// folders, then (unless turned off) the `Library_Path` entries of the `povray.ini`
    /// POV-Ray would read and POV-Ray's standard include folders.
    fn include_dirs(&self) -> Vec<PathBuf> {
        let mut dirs: Vec<PathBuf> = Vec::new();
        let mut add = |d: PathBuf| {
            if !dirs.contains(&d) {
                dirs.push(d);
            }
        };
        match &self.ctx.scene_dir {
            Some(d) if !d.as_os_str().is_empty() => add(d.clone()),
            _ => add(PathBuf::from(".")),
        }
        for d in &self.ctx.library_paths {
            add(d.clone());
        }
        if self.ctx.system_includes {
            for d in crate::sdl::include::system_library_paths() {
                add(d);
            }
        }
        dirs
    }
}

/// The first of `name` and `name.inc` that exists, as given when absolute, else in each
/// folder of `dirs` in turn.
fn locate(name: &str, dirs: &[PathBuf]) -> Option<PathBuf> {
    let candidates = [name.to_string(), format!("{name}.inc")];
    let p = Path::new(name);
    if p.is_absolute() {
        return candidates.iter().map(PathBuf::from).find(|c| c.is_file());
    }
    for d in dirs {
        for c in &candidates {
            let full = d.join(c);
            if full.is_file() {
                return Some(full);
            }
        }
    }
    None
}

/// Reads a whole file of at most `limit` bytes.
fn read_bounded(path: &Path, limit: u64) -> std::io::Result<Vec<u8>> {
    use std::io::Read;
    let f = std::fs::File::open(path)?;
    let mut bytes = Vec::new();
    f.take(limit + 1).read_to_end(&mut bytes)?;
    if bytes.len() as u64 > limit {
        return Err(std::io::Error::other(format!(
            "the file is more than the limit of {limit} bytes"
        )));
    }
    Ok(bytes)
}

/// POV-Ray keywords that are functions or constants of expressions, not values of their
/// own kind.
fn is_expression_word(w: &str) -> bool {
    super::functions::is_function(w)
}

impl<'a> Parser<'a> {
    /// The identifier a block may start with (`texture { T … }`, `pigment { P … }`):
    /// read and returned when the next token names a value that `want` accepts.
    pub(super) fn leading_identifier(
        &mut self,
        want: fn(&Value) -> bool,
    ) -> PResult<Option<Value>> {
        let t = *self.peek()?;
        let TokenKind::Ident(w) = t.kind else {
            return Ok(None);
        };
        // A value of the kind, or an array holding one, starts the block.
        let starts = self.symbol_is(w, |v| match v {
            Value::Array(a) => a.items.iter().flatten().any(want),
            v => want(v),
        });
        if !starts {
            return Ok(None);
        }
        self.next()?;
        let v = self.identifier_value(w)?.expect("declared");
        if want(&v) {
            Ok(Some(v))
        } else {
            Err(self.error(
                t.span.to(self.last_span),
                format!(
                    "`{w}` here is {}, which does not belong in this block",
                    v.kind_name()
                ),
                "wrong kind",
            ))
        }
    }
}

impl<'a> Parser<'a> {
    /// `spline { [Name] [linear_spline | quadratic_spline | cubic_spline | natural_spline]
    /// T, V [,] T, V … }` after the keyword (POV-Ray's `Parse_Spline`).
    pub(super) fn parse_spline(&mut self) -> PResult<crate::scene::spline::Spline> {
        use crate::scene::spline::{Spline, SplineKind};
        let open = self.expect_punct('{', "after `spline`")?;
        let mut sp = match self.leading_identifier(|v| matches!(v, Value::Spline(_)))? {
            Some(Value::Spline(s)) => Arc::unwrap_or_clone(s),
            _ => Spline {
                terms: 2,
                ..Default::default()
            },
        };
        if let Some(kind) = self.peek_ident()?.and_then(SplineKind::from_keyword) {
            self.next()?;
            sp.kind = kind;
        }
        loop {
            let t = *self.peek()?;
            let starts_float = match t.kind {
                TokenKind::Number(_) | TokenKind::Punct('(' | '-' | '+') => true,
                TokenKind::Ident(w) => self.is_float_symbol(w) || super::functions::is_function(w),
                _ => false,
            };
            if !starts_float {
                break;
            }
            let par = self.parse_float()?;
            self.eat_punct(',')?;
            let at = self.peek()?.span;
            let v = self.parse_expr()?;
            if v.n > 5 {
                return Err(self.error(
                    at.to(self.last_span),
                    "too many components in a spline point",
                    "too many",
                ));
            }
            sp.terms = sp.terms.max(v.n);
            sp.insert(par, v.v);
            self.eat_punct(',')?;
        }
        let close = self.expect_punct('}', "to close `spline`")?;
        if sp.entries.is_empty() {
            return Err(self.error(
                open.to(close),
                "a spline must have at least one point",
                "empty spline",
            ));
        }
        Ok(sp)
    }

    /// `S(t [, kind])`: the value of a spline (POV-Ray's `Parse_Spline_Call`).
    pub(super) fn call_spline(
        &mut self,
        sp: Arc<crate::scene::spline::Spline>,
        w: &str,
    ) -> PResult<Numeric> {
        use crate::scene::spline::SplineKind;
        self.expect_punct_with('(', || format!("to evaluate spline `{w}`"))?;
        let t = self.parse_float()?;
        let mut kind = sp.kind;
        if self.eat_punct(',')? {
            let k = self.next()?;
            kind = match k.kind {
                TokenKind::Ident(w) => SplineKind::from_keyword(w),
                _ => None,
            }
            .ok_or_else(|| {
                self.expected(
                    k,
                    "linear_spline, quadratic_spline, natural_spline or cubic_spline",
                )
            })?;
        }
        self.expect_punct_with(')', || format!("to close `{w}(`"))?;
        let v = if kind == sp.kind {
            sp.eval(t)
        } else {
            crate::scene::spline::Spline {
                kind,
                ..(*sp).clone()
            }
            .eval(t)
        };
        Ok(Numeric {
            n: sp.terms,
            v,
            colour: false,
        })
    }
}
