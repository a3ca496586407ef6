//! Triangles and meshes: `triangle`, `smooth_triangle`, `mesh { }` and `mesh2 { }`.

use glam::{DVec2, DVec3, Vec2};

use super::*;

impl<'a> Parser<'a> {
    /// Reads `n` vectors separated by optional commas.
    fn parse_points<const N: usize>(&mut self) -> PResult<[DVec3; N]> {
        let mut out = [DVec3::ZERO; N];
        for (i, p) in out.iter_mut().enumerate() {
            if i > 0 {
                self.eat_punct(',')?;
            }
            *p = self.parse_vector()?;
        }
        Ok(out)
    }

    /// `triangle { <a>, <b>, <c> [modifiers] }` as an object of its own.
    pub(super) fn parse_triangle(&mut self) -> PResult<ObjectNode> {
        self.expect_punct('{', "after `triangle`")?;
        let points = self.parse_points::<3>()?;
        let modifiers = self.parse_object_modifiers("triangle")?;
        Ok(ObjectNode {
            shape: ShapeNode::Triangle { points },
            modifiers,
            default_texture: None,
            linked_default: None,
        })
    }

    /// `smooth_triangle { <a>, <na>, <b>, <nb>, <c>, <nc> [modifiers] }`.
    pub(super) fn parse_smooth_triangle(&mut self) -> PResult<ObjectNode> {
        self.expect_punct('{', "after `smooth_triangle`")?;
        let v = self.parse_points::<6>()?;
        let modifiers = self.parse_object_modifiers("smooth_triangle")?;
        Ok(ObjectNode {
            shape: ShapeNode::SmoothTriangle {
                points: [v[0], v[2], v[4]],
                normals: [v[1], v[3], v[5]],
            },
            modifiers,
            default_texture: None,
            linked_default: None,
        })
    }

    /// `mesh { triangle { } smooth_triangle { } ... [inside_vector V] [modifiers] }`.
    pub(super) fn parse_mesh(&mut self) -> PResult<ObjectNode> {
        self.expect_punct('{', "after `mesh`")?;
        // `mesh { Declared_Object modifiers }` is a copy of the object, as POV-Ray's
        // `Parse_Mesh` reads it (`Parse_Object_Id`).
        if let Some(Value::Object(o)) =
            self.leading_identifier(|v| matches!(v, Value::Object(_)))?
        {
            let mut base = std::sync::Arc::unwrap_or_clone(o);
            let more = self.parse_object_modifiers("mesh")?;
            base.modifiers.extend(more);
            return Ok(base);
        }
        let mut mesh = MeshNode::default();
        loop {
            let t = *self.peek()?;
            match self.peek_ident()? {
                Some(kw @ ("triangle" | "smooth_triangle")) => {
                    self.next()?;
                    self.expect_punct_with('{', || format!("after `{kw}`"))?;
                    let (points, normals) = if kw == "triangle" {
                        (self.parse_points::<3>()?, None)
                    } else {
                        let v = self.parse_points::<6>()?;
                        ([v[0], v[2], v[4]], Some([v[1], v[3], v[5]]))
                    };
                    let mut uvs = None;
                    if self.peek_ident()? == Some("uv_vectors") {
                        self.next()?;
                        let mut uv = [DVec2::ZERO; 3];
                        for (i, slot) in uv.iter_mut().enumerate() {
                            if i > 0 {
                                self.eat_punct(',')?;
                            }
                            *slot = self.parse_uv()?;
                        }
                        uvs = Some(uv);
                    }
                    if self.peek_ident()? == Some("texture") {
                        let tt = *self.peek()?;
                        return Err(self.error(
                            tt.span,
                            "a texture on one triangle of a mesh needs a declared texture, which povrs does not support yet",
                            "not supported yet",
                        ));
                    }
                    self.expect_punct_with('}', || format!("to close `{kw}` (after its vectors)"))?;
                    mesh.triangles.push(MeshTriangleNode {
                        points,
                        normals,
                        uvs,
                        span: t.span.to(self.last_span),
                    });
                }
                Some("inside_vector") => {
                    self.next()?;
                    mesh.inside_vector = Some(self.parse_vector()?);
                }
                _ => break,
            }
        }
        if mesh.triangles.is_empty() {
            let t = *self.peek()?;
            return Err(self.error(
                t.span,
                format!(
                    "a mesh needs at least one triangle, found {} before any",
                    t.kind.describe()
                ),
                "expected `triangle` or `smooth_triangle`",
            ));
        }
        let modifiers = self.parse_object_modifiers("mesh")?;
        Ok(ObjectNode {
            shape: ShapeNode::Mesh(std::sync::Arc::new(mesh)),
            modifiers,
            default_texture: None,
            linked_default: None,
        })
    }

    /// A 2-D vector (a float is promoted).
    pub(super) fn parse_uv(&mut self) -> PResult<DVec2> {
        let start = self.peek()?.span;
        let v = self.parse_expr()?;
        if v.n > 2 && !(v.n == 3 && v.v[2] == 0.0) {
            return Err(self.error(
                start.to(self.last_span),
                format!("expected a 2-D uv vector, found {}", v.kind_name()),
                "expected <u, v>",
            ));
        }
        Ok(DVec2::new(v.v[0], v.v[1]))
    }

    /// Item `index` of a counted mesh data list through the lexer's fast path (a plain
    /// `<n, n, n>`, with the separating comma before it), or `None` to use the general
    /// parser.
    fn fast_data_item(&mut self, index: usize) -> Option<DVec3> {
        if self
            .peeked
            .is_some_and(|t| t.span.file != self.stream.top().lexer.file())
        {
            return None;
        }
        let saved = (self.stream.top_mut().lexer.clone(), self.peeked);
        if let Some(t) = self.peeked.take() {
            self.stream.top_mut().lexer.set_pos(t.span.start);
        }
        match self.stream.top_mut().lexer.try_data_vector(index > 0) {
            Some((v, span)) => {
                self.last_span = span;
                Some(DVec3::from_array(v))
            }
            None => {
                (self.stream.top_mut().lexer, self.peeked) = saved;
                None
            }
        }
    }

    /// All `count` items of a long data list at once through the lexer's parallel path
    /// ([`crate::sdl::lexer::Lexer::try_data_block`]), each turned into a `T` by
    /// `convert`; `None`, with nothing consumed, when that path does not apply or `convert`
    /// refuses an item, and the list is then read item by item (which reports the errors).
    fn bulk_data_items<T: Copy + Default + Send>(
        &mut self,
        count: usize,
        convert: impl Fn([f64; 3]) -> Option<T> + Sync,
    ) -> Option<Vec<T>> {
        if self
            .peeked
            .is_some_and(|t| t.span.file != self.stream.top().lexer.file())
        {
            return None;
        }
        let saved = (self.stream.top_mut().lexer.clone(), self.peeked);
        if let Some(t) = self.peeked.take() {
            self.stream.top_mut().lexer.set_pos(t.span.start);
        }
        let items = self.stream.top_mut().lexer.try_data_block(count, convert);
        if items.is_none() {
            (self.stream.top_mut().lexer, self.peeked) = saved;
        }
        items
    }

    /// Reads the count at the start of a `mesh2` section, as POV-Ray: truncated to an
    /// integer; must not be negative.
    fn parse_count(&mut self, section: &str) -> PResult<(usize, Span)> {
        let start = self.peek()?.span;
        let n = self.parse_float()?;
        let span = start.to(self.last_span);
        if n.is_nan() || n < 0.0 || n > u32::MAX as f64 {
            return Err(self.error(
                span,
                format!("the count of `{section}` must be a non-negative number, found {n}"),
                "bad count",
            ));
        }
        self.eat_punct(',')?;
        Ok((n as usize, span))
    }

    /// After the `count` items of a section: the closing brace, or a located error saying
    /// how the items and the count disagree.
    fn close_section(&mut self, section: &str, count: usize, count_span: Span) -> PResult<()> {
        let t = self.next()?;
        if t.kind.is_punct('}') {
            return Ok(());
        }
        Err(self
            .error(
                t.span,
                format!(
                    "`{section}` declares {count} item(s) but more follow: found {}",
                    t.kind.describe()
                ),
                "beyond the declared count",
            )
            .with_related(count_span, "count given here"))
    }

    /// Reads one item of a counted section, turning an early `}` into a count error.
    fn section_item<T>(
        &mut self,
        section: &str,
        count: usize,
        index: usize,
        count_span: Span,
        read: impl FnOnce(&mut Self) -> PResult<T>,
    ) -> PResult<T> {
        if index > 0 {
            self.eat_punct(',')?;
        }
        let t = *self.peek()?;
        if t.kind.is_punct('}') || t.kind == TokenKind::Eof {
            return Err(self
                .error(
                    t.span,
                    format!("`{section}` declares {count} item(s) but only {index} are given"),
                    "section ends early",
                )
                .with_related(count_span, "count given here"));
        }
        read(self)
    }

    /// Item `index` of a counted data list: a vector and its span.
    fn data_item(
        &mut self,
        section: &str,
        count: usize,
        index: usize,
        count_span: Span,
    ) -> PResult<(DVec3, Span)> {
        if let Some(v) = self.fast_data_item(index) {
            return Ok((v, self.last_span));
        }
        self.section_item(section, count, index, count_span, |p| {
            let start = p.peek()?.span;
            let v = p.parse_vector()?;
            Ok((v, start.to(p.last_span)))
        })
    }

    /// Three indices (a vector's components) truncated to integers and checked against
    /// `limit`.
    fn check_index_triple(
        &self,
        v: DVec3,
        span: Span,
        what: &str,
        limit: usize,
    ) -> PResult<[u32; 3]> {
        index_triple(v.to_array(), limit).ok_or_else(|| {
            let x = [v.x, v.y, v.z]
                .into_iter()
                .find(|x| index_triple([*x; 3], limit).is_none())
                .unwrap_or(v.x);
            self.error(
                span,
                format!(
                    "{what} index {x} is out of range: there are {limit} (valid: 0 to {})",
                    limit as i64 - 1
                ),
                "index out of range",
            )
        })
    }

    /// The `count` index triples of section `section` (after its count), each checked
    /// against `limit` (`what` names the indexed list in errors), and its closing brace.
    fn index_list(
        &mut self,
        section: &str,
        what: &str,
        count: usize,
        limit: usize,
        count_span: Span,
    ) -> PResult<Vec<[u32; 3]>> {
        let mut list = self
            .bulk_data_items(count, |v| index_triple(v, limit))
            .unwrap_or_else(|| Vec::with_capacity(count.min(1 << 16)));
        for i in list.len()..count {
            let (v, span) = self.data_item(section, count, i, count_span)?;
            list.push(self.check_index_triple(v, span, what, limit)?);
        }
        self.eat_punct(',')?;
        self.close_section(section, count, count_span)?;
        Ok(list)
    }

    /// `mesh2 { vertex_vectors { } [normal_vectors { }] [uv_vectors { }] [texture_list { }]
    /// face_indices { } [normal_indices { }] [uv_indices { }] [inside_vector V] [modifiers] }`
    pub(super) fn parse_mesh2(&mut self) -> PResult<ObjectNode> {
        self.expect_punct('{', "after `mesh2`")?;
        let mut m = Mesh2Node::default();
        let mut vertex_span = None;
        // Vertex, normal and uv vectors in any order; texture_list ends this part.
        loop {
            let t = *self.peek()?;
            match self.peek_ident()? {
                Some("vertex_vectors") => {
                    self.next()?;
                    self.expect_punct('{', "after `vertex_vectors`")?;
                    let (n, cs) = self.parse_count("vertex_vectors")?;
                    if n == 0 {
                        return Err(self.error(
                            cs,
                            "a mesh2 needs at least one vertex",
                            "no vertices",
                        ));
                    }
                    if let Some(vs) =
                        self.bulk_data_items(n, |v| Some(DVec3::from_array(v).as_vec3()))
                    {
                        m.vertices = vs;
                    } else {
                        m.vertices = Vec::with_capacity(n.min(1 << 16));
                        for i in 0..n {
                            let (v, _) = self.data_item("vertex_vectors", n, i, cs)?;
                            m.vertices.push(v.as_vec3());
                        }
                    }
                    self.eat_punct(',')?;
                    self.close_section("vertex_vectors", n, cs)?;
                    vertex_span = Some(t.span);
                }
                Some("normal_vectors") => {
                    self.next()?;
                    self.expect_punct('{', "after `normal_vectors`")?;
                    let (n, cs) = self.parse_count("normal_vectors")?;
                    // Zero normals (warned about) are left to the item-by-item path.
                    let nonzero = |v: [f64; 3]| {
                        let v = DVec3::from_array(v);
                        (v.abs().max_element() >= 1e-10).then(|| v.normalize().as_vec3())
                    };
                    m.normals = self
                        .bulk_data_items(n, nonzero)
                        .unwrap_or_else(|| Vec::with_capacity(n.min(1 << 16)));
                    let mut warned = false;
                    for i in m.normals.len()..n {
                        let (mut v, span) = self.data_item("normal_vectors", n, i, cs)?;
                        if v.abs().max_element() < 1e-10 {
                            v = DVec3::X;
                            if !warned {
                                self.warn(
                                    span,
                                    "a mesh2 normal cannot be zero; changed to <1,0,0>",
                                );
                                warned = true;
                            }
                        }
                        m.normals.push(v.normalize().as_vec3());
                    }
                    self.eat_punct(',')?;
                    self.close_section("normal_vectors", n, cs)?;
                }
                Some("uv_vectors") => {
                    self.next()?;
                    self.expect_punct('{', "after `uv_vectors`")?;
                    let (n, cs) = self.parse_count("uv_vectors")?;
                    m.uvs = Vec::with_capacity(n.min(1 << 16));
                    for i in 0..n {
                        let uv = self.section_item("uv_vectors", n, i, cs, |p| p.parse_uv())?;
                        m.uvs.push(Vec2::new(uv.x as f32, uv.y as f32));
                    }
                    self.eat_punct(',')?;
                    self.close_section("uv_vectors", n, cs)?;
                }
                Some("texture_list") => {
                    self.next()?;
                    self.expect_punct('{', "after `texture_list`")?;
                    let (n, cs) = self.parse_count("texture_list")?;
                    for i in 0..n {
                        let tex = self.section_item("texture_list", n, i, cs, |p| {
                            let kw = p.next()?;
                            if kw.kind != TokenKind::Ident("texture") {
                                return Err(p.expected(kw, "`texture { ... }` in `texture_list`"));
                            }
                            p.parse_texture()
                        })?;
                        m.textures.push(tex);
                    }
                    self.eat_punct(',')?;
                    self.close_section("texture_list", n, cs)?;
                    break;
                }
                _ => break,
            }
        }
        let t = *self.peek()?;
        if vertex_span.is_none() {
            return Err(self.expected(t, "`vertex_vectors { }` in `mesh2`"));
        }
        if self.peek_ident()? != Some("face_indices") {
            return Err(self.expected(t, "`face_indices { }` in `mesh2`"));
        }
        self.next()?;
        self.expect_punct('{', "after `face_indices`")?;
        let (n, cs) = self.parse_count("face_indices")?;
        if n == 0 {
            return Err(self.error(cs, "a mesh2 needs at least one face", "no faces"));
        }
        let nv = m.vertices.len();
        let nt = m.textures.len();
        if let Some(faces) = self.bulk_data_items(n, |v| index_triple(v, nv)) {
            m.faces = faces;
            self.eat_punct(',')?;
        }
        for i in m.faces.len()..n {
            if i == 0 {
                m.faces.reserve_exact(n);
            }
            let (v, span) = self.data_item("face_indices", n, i, cs)?;
            let f = self.check_index_triple(v, span, "vertex", nv)?;
            m.faces.push(f);
            // An optional texture index follows the vector.
            self.eat_punct(',')?;
            if self.starts_float()? {
                let start = self.peek()?.span;
                let x = self.parse_float()?;
                let span = start.to(self.last_span);
                let k = x.trunc();
                if k.is_nan() || k < 0.0 || k >= nt as f64 {
                    return Err(self.error(
                        span,
                        format!("texture index {x} is out of range: the texture_list has {nt}"),
                        "index out of range",
                    ));
                }
                if m.face_textures.is_empty() {
                    m.face_textures = vec![-1; i];
                }
                m.face_textures.push(k as i32);
            } else if !m.face_textures.is_empty() {
                m.face_textures.push(-1);
            }
        }
        self.close_section("face_indices", n, cs)?;
        if !m.face_textures.is_empty() {
            m.face_textures.resize(m.faces.len(), -1);
        }
        // normal_indices and uv_indices in either order.
        loop {
            let t = *self.peek()?;
            match self.peek_ident()? {
                Some("normal_indices") => {
                    if m.normal_indices.is_some() {
                        return Err(self.error(
                            t.span,
                            "only one `normal_indices` is allowed in a mesh2",
                            "second one",
                        ));
                    }
                    self.next()?;
                    self.expect_punct('{', "after `normal_indices`")?;
                    let (k, cs) = self.parse_count("normal_indices")?;
                    if k > m.faces.len() {
                        return Err(self.error(
                            cs,
                            format!(
                                "`normal_indices` has {k} entries, more than the {} faces",
                                m.faces.len()
                            ),
                            "too many",
                        ));
                    }
                    let nn = m.normals.len();
                    m.normal_indices =
                        Some(self.index_list("normal_indices", "normal", k, nn, cs)?);
                }
                Some("uv_indices") => {
                    if m.uv_indices.is_some() {
                        return Err(self.error(
                            t.span,
                            "only one `uv_indices` is allowed in a mesh2",
                            "second one",
                        ));
                    }
                    self.next()?;
                    self.expect_punct('{', "after `uv_indices`")?;
                    let (k, cs) = self.parse_count("uv_indices")?;
                    if k != m.faces.len() {
                        return Err(self.error(
                            cs,
                            format!(
                                "`uv_indices` must have one entry per face: {k} given for {} faces",
                                m.faces.len()
                            ),
                            "count mismatch",
                        ));
                    }
                    let nuv = m.uvs.len().max(1);
                    m.uv_indices = Some(self.index_list("uv_indices", "uv", k, nuv, cs)?);
                }
                _ => break,
            }
        }
        if self.peek_ident()? == Some("inside_vector") {
            self.next()?;
            m.inside_vector = Some(self.parse_vector()?);
        }
        // POV-Ray's rules for left-out index sections.
        let t = *self.peek()?;
        if m.normal_indices.is_none()
            && !m.normals.is_empty()
            && m.normals.len() != m.vertices.len()
        {
            return Err(self.error(
                t.span,
                format!(
                    "mesh2 has {} normals for {} vertices but no `normal_indices`",
                    m.normals.len(),
                    m.vertices.len()
                ),
                "normal_indices missing",
            ));
        }
        if m.uv_indices.is_none() && m.uvs.len() > 1 && m.uvs.len() != m.vertices.len() {
            return Err(self.error(
                t.span,
                format!(
                    "mesh2 has {} uv vectors for {} vertices but no `uv_indices`",
                    m.uvs.len(),
                    m.vertices.len()
                ),
                "uv_indices missing",
            ));
        }
        let modifiers = self.parse_object_modifiers("mesh2")?;
        Ok(ObjectNode {
            shape: ShapeNode::Mesh2(std::sync::Arc::new(m)),
            modifiers,
            default_texture: None,
            linked_default: None,
        })
    }

    /// True when the next token can start a float expression.
    pub(super) fn starts_float(&mut self) -> PResult<bool> {
        Ok(match self.peek()?.kind {
            TokenKind::Number(_) | TokenKind::Punct('-' | '+' | '(') => true,
            TokenKind::Ident(w) => self.is_float_symbol(w),
            _ => false,
        })
    }
}

/// Three indices (a vector's components) truncated to integers, or `None` when one is not
/// in `0..limit`.
fn index_triple(v: [f64; 3], limit: usize) -> Option<[u32; 3]> {
    let mut out = [0u32; 3];
    for (slot, x) in out.iter_mut().zip(v) {
        let i = x.trunc();
        if i.is_nan() || i < 0.0 || i >= limit as f64 {
            return None;
        }
        *slot = i as u32;
    }
    Some(out)
}
