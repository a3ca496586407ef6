//! Objects: syntax nodes → scene objects, with POV-Ray's parse-time rules: transforms
//! applied shape by shape, `inverse` and `difference`, textures handed down to children
//! that have none (`Post_Process`), bounding boxes, and unions split into their children
//! when linked to the frame (`Link_To_Frame`).

use std::sync::Arc;

use glam::DVec3;

use super::material::{
    build_finish, build_interior, build_normal, build_pigment, build_texture, uses_uv_mapping,
};
use super::{BuildContext, warning};
use crate::scene::Object;
use crate::scene::interior::Interior;
use crate::scene::light::{AreaLight, LightSource};
use crate::scene::object::{CsgKind, ObjectFlags, ObjectKind, history_of};
use crate::scene::shape::cone::DegenerateCone;
use crate::scene::shape::triangle::Degenerate;
use crate::scene::shape::{
    BicubicPatch, Blob, Bounds, BoxShape, Cone, Disc, Geometry, HeightField, JuliaFractal, Lathe,
    Mesh, Ovus, Parametric, Plane, Poly, Polygon, Prism, Quadric, Shape, Sor, Sphere, SphereSweep,
    Superellipsoid, Torus, Triangle,
};
use crate::scene::texture::Texture;
use crate::scene::transform::Transform;
use crate::sdl::ast::*;
use crate::sdl::diagnostic::{SyntaxError, Warning};
use crate::sdl::token::Span;

/// An object while its modifiers are applied: textures stay unset until the object is
/// linked, when the ones missing are handed down.
struct Pending {
    kind: PendingKind,
    texture: Option<Texture>,
    interior_texture: Option<Texture>,
    /// `interior { }`, when written.
    interior: Option<Interior>,
    texture_list: Vec<Texture>,
    flags: ObjectFlags,
    clip: Vec<Pending>,
    bound: Vec<Pending>,
    split_union: bool,
    /// A CSG's bounding box as POV-Ray keeps it: made from the children's when the CSG
    /// is parsed, then carried through each transform as the box around the moved box
    /// (`Recompute_BBox`), and narrowed by bounding and clipping objects; `None` when
    /// infinite.
    bbox: Option<Bounds>,
    /// A `light_group`'s lights, moved by the group's transforms until the group's
    /// objects are linked.
    group: Option<Box<GroupPending>>,
    span: Span,
}

/// The lights of a `light_group` being built.
#[derive(Clone)]
struct GroupPending {
    lights: Vec<LightSourceNode>,
    global_lights: bool,
    /// A light written in a CSG: it joins the scene's lights instead of a group.
    scene_lights: bool,
}

#[allow(clippy::large_enum_variant)]
enum PendingKind {
    Shape(Shape),
    Csg(CsgKind, Vec<Pending>),
}

type BuildResult<T> = Result<T, Box<SyntaxError>>;

impl Pending {
    fn new(kind: PendingKind, span: Span) -> Pending {
        Pending {
            kind,
            texture: None,
            interior_texture: None,
            interior: None,
            texture_list: Vec::new(),
            flags: ObjectFlags::default(),
            clip: Vec::new(),
            bound: Vec::new(),
            split_union: true,
            bbox: None,
            group: None,
            span,
        }
    }

    /// Whether POV-Ray leaves the object out of a CSG intersection's or a clipped
    /// object's box.
    fn is_inverted(&self) -> bool {
        self.flags.inverted
    }

    /// The bounding box POV-Ray has for the object now.
    fn current_box(&self) -> Option<Bounds> {
        match &self.kind {
            PendingKind::Shape(s) => self.narrow(s.bounds().map(stored)),
            PendingKind::Csg(..) => self.bbox,
        }
    }

    /// `own` narrowed by the bounding and then the clipping objects' boxes, as at the end
    /// of POV-Ray's `Parse_Object_Mods`.
    fn narrow(&self, own: Option<Bounds>) -> Option<Bounds> {
        let by = |list: &[Pending]| {
            overlap(
                list.iter()
                    .filter(|o| !o.is_inverted())
                    .map(Pending::current_box),
            )
        };
        smaller(smaller(own, by(&self.bound)), by(&self.clip))
    }

    /// One transform statement, applied to the shape (or every child), the textures
    /// already attached (except those mapped by the surface's (u, v), which move with it),
    /// and the clipping and bounding objects (POV-Ray `Transform_Object`).
    fn transform(&mut self, t: &Transform, op: &TransformOp) {
        match &mut self.kind {
            PendingKind::Shape(s) => s.transform(t, op),
            PendingKind::Csg(_, children) => {
                for c in children {
                    c.transform(t, op);
                }
                self.bbox = self
                    .bbox
                    .and_then(|(lo, hi)| critical(stored(t.bounds(lo, hi))));
            }
        }
        for tex in self
            .texture
            .iter_mut()
            .chain(self.interior_texture.iter_mut())
            .chain(self.texture_list.iter_mut())
        {
            tex.move_with_object(t);
        }
        for c in self.clip.iter_mut().chain(self.bound.iter_mut()) {
            c.transform(t, op);
        }
        // A light group's lights move with it (POV-Ray transforms the group's children,
        // its lights among them).
        if let Some(g) = &mut self.group {
            for l in &mut g.lights {
                l.transforms.push(*op);
            }
        }
    }

    /// `inverse` (POV-Ray `Invert_Object`, `Invert_CSG_Object`): a shape flips its inside
    /// (a plane turns itself round); a union or merge becomes the intersection of its
    /// inverted children, an intersection the merge of them.
    fn invert(&mut self) {
        match &mut self.kind {
            PendingKind::Shape(s) => {
                if !s.invert() {
                    self.flags.inverted = !self.flags.inverted;
                }
            }
            PendingKind::Csg(kind, children) => {
                // The flag only keeps the CSG out of bounding-box overlaps, as in POV-Ray;
                // its inside test comes from the morphed kind.
                self.flags.inverted = !self.flags.inverted;
                *kind = match *kind {
                    CsgKind::Union | CsgKind::Merge => CsgKind::Intersection { difference: false },
                    CsgKind::Intersection { .. } => CsgKind::Merge,
                };
                for c in children {
                    c.invert();
                }
            }
        }
    }
}

/// The shape of a primitive node, or `None` (with a warning) when POV-Ray drops it.
fn build_shape(
    ctx: &BuildContext,
    node: ShapeNode,
    base: &Texture,
    texture_list: &mut Vec<Texture>,
    span: Span,
    warnings: &mut Vec<Warning>,
) -> BuildResult<Option<Shape>> {
    let file = ctx.file;
    Ok(Some(match node {
        ShapeNode::Sphere { center, radius } => Shape::Sphere(Sphere::new(center, radius)),
        ShapeNode::Triangle { points } => match Triangle::new(points, None) {
            Ok(t) => Shape::Triangle(t),
            Err(_) => {
                warnings.push(warning(
                    file,
                    span,
                    "degenerate triangle (zero area) skipped",
                ));
                return Ok(None);
            }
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
            match Triangle::new(points, Some(normals.map(|n| n.normalize()))) {
                Ok(t) => Shape::Triangle(t),
                Err(Degenerate::ZeroArea) => {
                    warnings.push(warning(
                        file,
                        span,
                        "degenerate triangle (zero area) skipped",
                    ));
                    return Ok(None);
                }
                // POV-Ray never hits such a smooth_triangle; it is kept out silently there.
                Err(Degenerate::NormalsDisagree) => {
                    warnings.push(warning(
                        file,
                        span,
                        "smooth_triangle whose normals point to both sides of it is invisible (as in POV-Ray)",
                    ));
                    return Ok(None);
                }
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
            Shape::Mesh(Box::new(mesh))
        }
        ShapeNode::Mesh2(m) => {
            if !ctx.geometry_only {
                *texture_list = m
                    .textures
                    .iter()
                    .map(|t| {
                        build_texture(ctx, t).map(|mut tex| {
                            tex.finalize();
                            tex
                        })
                    })
                    .collect::<Result<Vec<_>, _>>()?;
            }
            let (mesh, report) = Mesh::from_mesh2(Arc::unwrap_or_clone(m));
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
            Shape::Mesh(Box::new(mesh))
        }
        ShapeNode::Plane { normal, distance } => {
            Shape::Plane(Plane::new(normal * (1.0 / normal.length()), distance))
        }
        ShapeNode::Box { corners: [a, b] } => Shape::Box(BoxShape::new(a, b)),
        ShapeNode::Cylinder {
            base,
            cap,
            radius,
            open,
        } => Shape::Cone(
            Cone::cylinder(base, cap, radius, open).map_err(|e| degenerate(ctx, span, e))?,
        ),
        ShapeNode::Cone {
            base,
            base_radius,
            cap,
            cap_radius,
            open,
        } => Shape::Cone(
            Cone::new(base, base_radius, cap, cap_radius, open)
                .map_err(|e| degenerate(ctx, span, e))?,
        ),
        ShapeNode::Disc {
            center,
            normal,
            radius,
            hole,
        } => Shape::Disc(Disc::new(center, normal, radius, hole)),
        ShapeNode::Torus { major, minor } => Shape::Torus(Torus::new(major, minor)),
        ShapeNode::Quadric {
            square,
            mixed,
            linear,
            constant,
        } => Shape::Quadric(Quadric::new(square, mixed, linear, constant)),
        ShapeNode::Poly { order, coeffs } => Shape::Poly(Box::new(Poly::new(order, coeffs))),
        ShapeNode::Superellipsoid { e, n } => Shape::Superellipsoid(Superellipsoid::new(e, n)),
        ShapeNode::Ovus { bottom, top } => Shape::Ovus(Ovus::new(bottom, top)),
        ShapeNode::JuliaFractal(n) => Shape::JuliaFractal(Box::new(JuliaFractal::new(
            n.c,
            n.algebra,
            n.function,
            n.iterations,
            n.precision,
            n.slice,
            n.slice_dist,
        ))),
        ShapeNode::BicubicPatch(n) => Shape::BicubicPatch(Box::new(BicubicPatch::new(
            n.points, n.u_steps, n.v_steps, n.flatness, n.uv,
        ))),
        ShapeNode::Sor(n) => Shape::Sor(Box::new(
            Sor::new(&n).map_err(|e| swept_error(ctx, span, e))?,
        )),
        ShapeNode::Lathe(n) => Shape::Lathe(Box::new(Lathe::new(&n))),
        ShapeNode::Prism(n) => Shape::Prism(Box::new(
            Prism::new(&n).map_err(|e| swept_error(ctx, span, e))?,
        )),
        ShapeNode::Blob(n) => {
            let textures = if ctx.geometry_only {
                Vec::new()
            } else {
                blob_textures(ctx, &n, base, texture_list)?
            };
            Shape::Blob(Box::new(
                Blob::from_node(&n, &textures).map_err(|e| swept_error(ctx, span, e))?,
            ))
        }
        ShapeNode::SphereSweep(n) => Shape::SphereSweep(Box::new(SphereSweep::new(&n))),
        ShapeNode::Parametric(n) => {
            use crate::scene::shape::isosurface::Container;
            let container = Container::new(n.sphere, n.corners);
            let mut p = Parametric {
                functions: n.functions.clone(),
                uv_min: n.uv_min,
                uv_max: n.uv_max,
                container,
                accuracy: n.accuracy,
                max_gradient: n.max_gradient,
                precomputed: None,
                transform: Transform::IDENTITY,
            };
            if let Some((depth, which)) = n.precompute {
                p.precompute(which, depth);
            }
            Shape::Parametric(Box::new(p))
        }
        ShapeNode::Isosurface {
            function,
            sphere,
            corners,
            threshold,
            accuracy,
            max_gradient,
            evaluate,
            open,
            max_trace,
        } => {
            use crate::scene::shape::isosurface::{Container, Isosurface, MaxGradient};
            let container = Container::new(sphere, corners);
            Shape::Isosurface(Box::new(Isosurface {
                container,
                threshold,
                accuracy,
                max_gradient: MaxGradient::new(max_gradient),
                evaluate,
                closed: !open,
                max_trace,
                ..Isosurface::new(function)
            }))
        }
        ShapeNode::Polygon(p) => Shape::Polygon(Box::new(Polygon::new(&p))),
        ShapeNode::HeightField(h) => Shape::HeightField(Box::new(height_field(ctx, &h)?)),
        ShapeNode::Text(n) => Shape::Text(Box::new(
            crate::scene::shape::text::build(ctx.files, &n)
                .map_err(|e| Box::new(SyntaxError::new(ctx.file, n.font_span, e, "font file")))?,
        )),
        ShapeNode::Csg { .. } | ShapeNode::LightGroup(_) | ShapeNode::Light(_) => {
            unreachable!("CSG nodes are built by build_pending")
        }
    }))
}

/// A texture, pigment, normal or finish written on an object or a blob component.
enum Material<'n> {
    Texture(&'n TextureNode),
    Pigment(&'n PigmentNode),
    Normal(&'n NormalNode),
    Finish(&'n FinishNode),
}

/// Applies `item` to the texture in `slot` (POV-Ray `Parse_Object_Mods` and
/// `Parse_Blob_Element_Mods`): a `texture`, made from the default `base`, fills an empty
/// slot or is laid over the texture there; a `pigment`, `normal` or `finish` changes the
/// texture there (its top layer), made from `base` when there is none yet.
fn apply_material(
    ctx: &BuildContext,
    slot: &mut Option<Texture>,
    base: &Texture,
    item: Material<'_>,
    span: Span,
) -> BuildResult<()> {
    if let Material::Texture(t) = item {
        // A second `texture` is laid over the first (POV-Ray `Link_Textures`), which
        // neither may be a patterned texture.
        let mut top = build_texture(ctx, t)?;
        if let Some(below) = slot.take() {
            if below.pattern.is_some() || top.pattern.is_some() {
                return Err(Box::new(SyntaxError::new(
                    ctx.file,
                    span,
                    "a patterned texture cannot be layered (POV-Ray: \"Cannot layer over a patterned texture.\")",
                    "second texture",
                )));
            }
            top.lay_over(below);
        }
        *slot = Some(top);
        return Ok(());
    }
    let texture = slot.get_or_insert_with(|| base.clone());
    if texture.pattern.is_some() {
        // POV-Ray lays a default texture over it for the pigment, and refuses.
        return Err(Box::new(SyntaxError::new(
            ctx.file,
            span,
            "a pigment, normal or finish cannot be added to an object with a patterned texture (POV-Ray: \"Cannot layer over a patterned texture.\")",
            "patterned texture",
        )));
    }
    match item {
        Material::Texture(_) => unreachable!("handled above"),
        Material::Pigment(pig) => {
            texture.uv_mapping |= uses_uv_mapping(pig);
            texture.pigment = build_pigment(
                ctx,
                pig,
                texture.pigment.clone(),
                &mut texture.pigment_transform,
            )?;
        }
        Material::Normal(n) => texture.normal = Some(build_normal(ctx, n, texture.normal.take())?),
        Material::Finish(f) => texture.finish = build_finish(f, texture.finish),
    }
    Ok(())
}

/// The textures of a blob's components (POV-Ray `Parse_Blob_Element_Mods`): a
/// component's `texture`, or the default texture changed by its `pigment`, `normal` and
/// `finish`, moved by the component's transforms written after it. Each is appended to
/// `texture_list`; the result gives each component's index there, −1 for none.
fn blob_textures(
    ctx: &BuildContext,
    node: &BlobNode,
    base: &Texture,
    texture_list: &mut Vec<Texture>,
) -> BuildResult<Vec<i32>> {
    let mut indices = Vec::with_capacity(node.components.len());
    for c in &node.components {
        let mut tex: Option<Texture> = None;
        for m in &c.modifiers {
            let mat =
                |slot: &mut Option<Texture>, item| apply_material(ctx, slot, base, item, m.span);
            match &m.value {
                BlobComponentModifier::Transform(op) => {
                    if let Some(t) = tex.as_mut() {
                        t.move_with_object(&Transform::from_op(op));
                    }
                }
                BlobComponentModifier::Texture(t) => mat(&mut tex, Material::Texture(t))?,
                BlobComponentModifier::Pigment(pig) => mat(&mut tex, Material::Pigment(pig))?,
                BlobComponentModifier::Normal(n) => mat(&mut tex, Material::Normal(n))?,
                BlobComponentModifier::Finish(f) => mat(&mut tex, Material::Finish(f))?,
            }
        }
        indices.push(match tex {
            Some(mut t) => {
                t.finalize();
                texture_list.push(t);
                texture_list.len() as i32 - 1
            }
            None => -1,
        });
    }
    Ok(indices)
}

/// A height field from its image file, read through the file-access rules, or from its
/// function sampled on its grid.
fn height_field(ctx: &BuildContext, h: &HeightFieldNode) -> Result<HeightField, Box<SyntaxError>> {
    let (map, w, d) = match &h.source {
        HeightSource::Image { format, file } => {
            let fail =
                |m: String| Box::new(SyntaxError::new(ctx.file, h.file_span, m, "image file"));
            let bytes = ctx
                .files
                .read(file)
                .map_err(|e| fail(format!("cannot read height field image \"{file}\": {e}")))?;
            crate::scene::shape::height_field::decode_heights(&bytes, format).map_err(|e| {
                fail(format!(
                    "cannot decode height field image \"{file}\" as {format}: {e}"
                ))
            })?
        }
        HeightSource::Function {
            width,
            height,
            function,
        } => {
            use crate::scene::shape::height_field::{function_colour_heights, function_heights};
            let map = if function.is_vector() {
                // A pigment function fills a 16-bit colour image (`Make_Pattern_Image`);
                // other vector functions POV-Ray refuses.
                function_colour_heights(*width, *height, |x, y| {
                    match function.eval_vector(&[x, y, 0.0]) {
                        Some((c, 5)) => Ok([c[0], c[1], c[2]]),
                        _ => Err("a height field's function must give a number or be a pigment function, \
                                  not a transform or spline function"
                            .to_string()),
                    }
                })
            } else {
                function_heights(*width, *height, |x, y| function.eval(&[x, y, 0.0]))
            }
            .map_err(|e| Box::new(SyntaxError::new(ctx.file, h.file_span, e, "function")))?;
            (map, *width, *height)
        }
    };
    Ok(HeightField::new(
        map,
        w,
        d,
        h.smooth,
        h.water_level,
        h.hierarchy,
    ))
}

/// The located error of a `sor` or `prism` POV-Ray refuses while building it.
fn swept_error(ctx: &BuildContext, span: Span, message: &str) -> Box<SyntaxError> {
    Box::new(SyntaxError::new(ctx.file, span, message, "cannot be built"))
}

fn degenerate(ctx: &BuildContext, span: Span, _: DegenerateCone) -> Box<SyntaxError> {
    Box::new(SyntaxError::new(
        ctx.file,
        span,
        "degenerate cone or cylinder: its two ends are the same point",
        "degenerate",
    ))
}

/// Builds one object node with its modifiers in the order written; `None` when POV-Ray
/// drops the object.
fn build_pending(
    ctx: &BuildContext,
    o: ObjectNode,
    span: Span,
    warnings: &mut Vec<Warning>,
) -> BuildResult<Option<Pending>> {
    let file = ctx.file;
    // What textures start from: the `#default` in effect where the object was written.
    let base = match &o.default_texture {
        Some(d) if !ctx.geometry_only => build_texture(ctx, d)?,
        _ => Texture::default(),
    };
    let mut texture_list = Vec::new();
    let mut p = match o.shape {
        ShapeNode::Csg { op, children } => {
            let kind = match op {
                CsgOp::Union => CsgKind::Union,
                CsgOp::Merge => CsgKind::Merge,
                CsgOp::Intersection => CsgKind::Intersection { difference: false },
                CsgOp::Difference => CsgKind::Intersection { difference: true },
            };
            let mut built = Vec::new();
            for child in children {
                if let Some(mut c) = build_pending(ctx, child, span, warnings)? {
                    // `difference`: every object after the first is inverted.
                    if op == CsgOp::Difference && !built.is_empty() {
                        c.invert();
                    }
                    built.push(c);
                }
            }
            // Lights without a `looks_like` object take no part in the CSG's surfaces
            // or inside tests (POV-Ray's CSG skips them); the CSG carries them.
            let mut lights = Vec::new();
            built.retain_mut(|c| {
                let bare = matches!(&c.kind, PendingKind::Csg(_, k) if k.is_empty());
                match &mut c.group {
                    Some(g) if g.scene_lights && bare => {
                        lights.append(&mut g.lights);
                        false
                    }
                    _ => true,
                }
            });
            let bbox = csg_box(kind, &built);
            let mut p = Pending::new(PendingKind::Csg(kind, built), span);
            p.bbox = bbox;
            if !lights.is_empty() {
                p.group = Some(Box::new(GroupPending {
                    lights,
                    global_lights: true,
                    scene_lights: true,
                }));
            }
            p
        }
        // POV-Ray `Parse_Light_Group`: a union of the objects (the lights' `looks_like`
        // objects among them) whose lights light only them.
        ShapeNode::LightGroup(g) => {
            let g = Arc::unwrap_or_clone(g);
            let mut children = g.children;
            let mut lights = g.lights;
            for l in &mut lights {
                if let Some(o) = &l.looks_like {
                    children.push(looks_like_node(l, o, span));
                }
                l.looks_like = None;
            }
            let mut built = Vec::new();
            for child in children {
                if let Some(c) = build_pending(ctx, child, span, warnings)? {
                    built.push(c);
                }
            }
            let bbox = csg_box(CsgKind::Union, &built);
            let mut p = Pending::new(PendingKind::Csg(CsgKind::Union, built), span);
            p.bbox = bbox;
            p.group = Some(Box::new(GroupPending {
                lights,
                global_lights: g.global_lights,
                scene_lights: false,
            }));
            p
        }
        // A light in a CSG: an empty union (holding its `looks_like` object) that carries
        // the light until the CSG is linked, when it joins the scene's lights.
        ShapeNode::Light(l) => {
            let mut l = *l;
            let mut built = Vec::new();
            if let Some(o) = l.looks_like.take() {
                let node = looks_like_node(&l, &o, span);
                if let Some(c) = build_pending(ctx, node, span, warnings)? {
                    built.push(c);
                }
            }
            let bbox = csg_box(CsgKind::Union, &built);
            let mut p = Pending::new(PendingKind::Csg(CsgKind::Union, built), span);
            p.bbox = bbox;
            p.group = Some(Box::new(GroupPending {
                lights: vec![l],
                global_lights: true,
                scene_lights: true,
            }));
            p
        }
        node => match build_shape(ctx, node, &base, &mut texture_list, span, warnings)? {
            Some(s) => Pending::new(PendingKind::Shape(s), span),
            None => return Ok(None),
        },
    };
    p.texture_list = texture_list;
    for m in o.modifiers {
        let material = matches!(
            m.value,
            ObjectModifier::Texture(_)
                | ObjectModifier::InteriorTexture(_)
                | ObjectModifier::Pigment(_)
                | ObjectModifier::Normal(_)
                | ObjectModifier::Finish(_)
                | ObjectModifier::Material(_)
        );
        if material && ctx.geometry_only {
            continue;
        }
        let span = m.span;
        let mat = |slot: &mut Option<Texture>, item| apply_material(ctx, slot, &base, item, span);
        match m.value {
            ObjectModifier::Texture(t) => mat(&mut p.texture, Material::Texture(&t))?,
            ObjectModifier::InteriorTexture(t) => {
                mat(&mut p.interior_texture, Material::Texture(&t))?
            }
            ObjectModifier::Pigment(pig) => mat(&mut p.texture, Material::Pigment(&pig))?,
            ObjectModifier::Normal(n) => mat(&mut p.texture, Material::Normal(&n))?,
            ObjectModifier::Finish(f) => mat(&mut p.texture, Material::Finish(&f))?,
            ObjectModifier::Transform(op) => p.transform(&Transform::from_op(&op), &op),
            ObjectModifier::NoShadow => p.flags.no_shadow = true,
            ObjectModifier::NoImage(b) => p.flags.no_image = b,
            ObjectModifier::NoReflection(b) => p.flags.no_reflection = b,
            ObjectModifier::DoubleIlluminate(b) => p.flags.double_illuminate = b,
            ObjectModifier::Hollow(b) => p.flags.hollow = b,
            ObjectModifier::Interior(node) => {
                let current = p.interior.take().unwrap_or_default();
                p.interior = Some(build_interior(&node, current));
            }
            // POV-Ray `Parse_Material`: a declared material's interior replaces the
            // object's; its textures are added to the object's (a second texture would be
            // a layer); its transforms move the texture so far, not the interior texture.
            ObjectModifier::Material(material) => {
                if material.declared {
                    p.interior = None;
                }
                for item in &material.items {
                    match &item.value {
                        MaterialItem::Texture(t) => apply_material(
                            ctx,
                            &mut p.texture,
                            &base,
                            Material::Texture(t),
                            item.span,
                        )?,
                        MaterialItem::InteriorTexture(t) => apply_material(
                            ctx,
                            &mut p.interior_texture,
                            &base,
                            Material::Texture(t),
                            item.span,
                        )?,
                        MaterialItem::Interior(node) => {
                            let current = p.interior.take().unwrap_or_default();
                            p.interior = Some(build_interior(node, current));
                        }
                        MaterialItem::Transform(op) => {
                            if let Some(t) = p.texture.as_mut() {
                                t.apply_transform(&Transform::from_op(op));
                            }
                        }
                    }
                }
            }
            ObjectModifier::Inverse => p.invert(),
            ObjectModifier::Sturm(on) => {
                let accepted = match &mut p.kind {
                    PendingKind::Shape(s) => s.sturm(on),
                    PendingKind::Csg(..) => false,
                };
                if !accepted {
                    return Err(Box::new(SyntaxError::new(
                        file,
                        m.span,
                        "`sturm` cannot be used with this object (only torus, poly, cubic, quartic, ovus, blob, sor, lathe and prism)",
                        "not with this object",
                    )));
                }
            }
            ObjectModifier::Hierarchy(_) => {}
            ObjectModifier::SplitUnion(b) => {
                if !matches!(p.kind, PendingKind::Csg(CsgKind::Union, _)) {
                    return Err(Box::new(SyntaxError::new(
                        file,
                        m.span,
                        "`split_union` is only for a union",
                        "not a union",
                    )));
                }
                p.split_union = b;
            }
            ObjectModifier::ClippedBy(list, linked) => {
                if linked {
                    p.clip = p.bound.iter().map(copy_pending).collect();
                } else {
                    for c in list {
                        no_light_in(ctx, &c, span, "clipped_by")?;
                        if let Some(c) = build_pending(ctx, c, span, warnings)? {
                            p.clip.push(c);
                        }
                    }
                }
            }
            ObjectModifier::BoundedBy(list, linked) => {
                if linked {
                    p.bound = p.clip.iter().map(copy_pending).collect();
                } else {
                    for b in list {
                        no_light_in(ctx, &b, span, "bounded_by")?;
                        if let Some(b) = build_pending(ctx, b, span, warnings)? {
                            p.bound.push(b);
                        }
                    }
                }
            }
        }
    }
    if matches!(p.kind, PendingKind::Csg(..)) {
        p.bbox = p.narrow(p.bbox);
    }
    // POV-Ray sets a fractal up after its own modifiers, and that clears an `inverse`
    // among them (`Fractal::SetUp_Fractal` calls `Compute_BBox`).
    if let PendingKind::Shape(Shape::JuliaFractal(j)) = &mut p.kind {
        j.inverted = false;
    }
    let uv = |t: &Option<Texture>| t.as_ref().is_some_and(|t| t.uv_mapping);
    let has_uv = matches!(
        p.kind,
        PendingKind::Shape(Shape::Mesh(_) | Shape::BicubicPatch(_))
    );
    if !has_uv && (uv(&p.texture) || p.texture_list.iter().any(|t| t.uv_mapping)) {
        return Err(Box::new(SyntaxError::new(
            file,
            span,
            "`uv_mapping` is supported on meshes and bicubic patches (their uv_vectors) only so far",
            "uv_mapping on a shape without uv coordinates",
        )));
    }
    if p.interior_texture.is_some() && p.texture.is_none() {
        return Err(Box::new(SyntaxError::new(
            file,
            span,
            "an interior texture needs an exterior texture",
            "interior_texture without texture",
        )));
    }
    Ok(Some(p))
}

/// A copy of a clipping or bounding object, for `clipped_by { bounded_by }`.
fn copy_pending(p: &Pending) -> Pending {
    Pending {
        kind: match &p.kind {
            PendingKind::Shape(s) => PendingKind::Shape(s.clone()),
            PendingKind::Csg(k, c) => PendingKind::Csg(*k, c.iter().map(copy_pending).collect()),
        },
        texture: p.texture.clone(),
        interior_texture: p.interior_texture.clone(),
        interior: p.interior.as_ref().map(Interior::copied),
        texture_list: p.texture_list.clone(),
        flags: p.flags,
        clip: p.clip.iter().map(copy_pending).collect(),
        bound: p.bound.iter().map(copy_pending).collect(),
        split_union: p.split_union,
        bbox: p.bbox,
        group: p.group.clone(),
        span: p.span,
    }
}

/// What a parent hands down to its children (POV-Ray `Post_Process`).
struct Inherited<'a> {
    texture: Option<&'a Texture>,
    interior_texture: Option<&'a Texture>,
    interior: Interior,
    flags: ObjectFlags,
}

/// The smallest box around both; `None` (infinite) when either is.
fn union_bounds(a: Option<Bounds>, b: Option<Bounds>) -> Option<Bounds> {
    Some((a?.0.min(b?.0), a?.1.max(b?.1)))
}

/// The overlap of a list of boxes, skipping infinite ones; `None` when all are.
fn overlap(boxes: impl Iterator<Item = Option<Bounds>>) -> Option<Bounds> {
    boxes.flatten().reduce(|a, b| (a.0.max(b.0), a.1.min(b.1)))
}

/// Volume of a box (infinite for `None`, 0 for an empty one).
fn volume(b: Option<Bounds>) -> f64 {
    b.map_or(f64::INFINITY, |(lo, hi)| {
        (hi - lo).max(glam::DVec3::ZERO).element_product()
    })
}

/// `limit` where it is smaller than `own` (POV-Ray assigns a bounding or clipping
/// object's box when its volume is smaller).
fn smaller(own: Option<Bounds>, limit: Option<Bounds>) -> Option<Bounds> {
    if limit.is_some() && volume(limit) < volume(own) {
        limit
    } else {
        own
    }
}

/// `own` narrowed by the boxes of `by` (finished bounding or clipping objects).
fn narrowed(own: Option<Bounds>, by: &[Object]) -> Option<Bounds> {
    smaller(
        own,
        overlap(by.iter().filter(|o| !o.flags.inverted).map(|o| o.bbox)),
    )
}

/// A box as POV-Ray stores it, in single precision: the lower corner and the lengths
/// (`Make_BBox_from_min_max`), read back as corners in double precision.
fn stored((lo, hi): Bounds) -> Bounds {
    let low = lo.as_vec3().as_dvec3();
    (low, low + (hi - lo).as_vec3().as_dvec3())
}

/// POV-Ray's `CRITICAL_LENGTH`: a CSG box longer than this on an axis is taken as
/// infinite.
const CRITICAL_LENGTH: f64 = 1e6;

/// `None` for an empty box or one too long to bound anything (see [`CRITICAL_LENGTH`]).
fn critical(b: Bounds) -> Option<Bounds> {
    let len = b.1 - b.0;
    (len.min_element() >= 0.0 && len.max_element() <= CRITICAL_LENGTH).then_some(b)
}

/// A CSG's box when it is parsed (POV-Ray `CSG::Compute_BBox`): a union or merge takes
/// the box around its children's, an intersection the overlap of its children's that are
/// not inverted shapes; a degenerate overlap or one longer than [`CRITICAL_LENGTH`] leaves
/// the box infinite.
fn csg_box(kind: CsgKind, children: &[Pending]) -> Option<Bounds> {
    let b = match kind {
        CsgKind::Union | CsgKind::Merge => children
            .iter()
            .map(Pending::current_box)
            .reduce(union_bounds)
            .flatten(),
        CsgKind::Intersection { .. } => overlap(
            children
                .iter()
                .filter(|c| !c.is_inverted())
                .map(Pending::current_box),
        ),
    }?;
    critical(stored(b))
}

/// Turns a pending object into a scene object, handing textures and flags down
/// (POV-Ray `Post_Process`): a child without a texture takes its parent's, and one still
/// without takes the default texture.
fn finish(p: Pending, parent: Option<&Inherited>, default: &Texture) -> Object {
    let mut flags = p.flags;
    let mut texture = p.texture;
    let mut interior_texture = p.interior_texture;
    // An object without an interior of its own shares its parent's, or gets a new one
    // (POV-Ray `Post_Process`).
    let mut interior = match (p.interior, parent) {
        (Some(i), _) => i,
        (None, Some(up)) => up.interior,
        (None, None) => Interior::default(),
    };
    if let Some(up) = parent {
        if texture.is_none() {
            texture = up.texture.cloned();
        }
        if interior_texture.is_none() {
            interior_texture = up.interior_texture.cloned();
        }
        flags.no_reflection |= up.flags.no_reflection;
        flags.no_image |= up.flags.no_image;
        flags.no_shadow |= up.flags.no_shadow;
        flags.double_illuminate |= up.flags.double_illuminate;
        flags.hollow |= up.flags.hollow;
    }
    // The object's hollow flag goes to its interior (POV-Ray `Post_Process`).
    interior.hollow = flags.hollow;
    let clip: Vec<Object> = p
        .clip
        .into_iter()
        .map(|c| finish(c, None, default))
        .collect();
    let bound: Vec<Object> = p
        .bound
        .into_iter()
        .map(|b| finish(b, None, default))
        .collect();
    // The finish's old `ior`, `caustics` and `refraction` go to the interior; with no
    // index of refraction the atmosphere's (1) is used (POV-Ray `Post_Process`).
    {
        let fin = &texture.as_ref().unwrap_or(default).finish;
        if fin.ior >= 0.0 {
            interior.ior = fin.ior;
            interior.dispersion = 1.0;
        }
        if fin.caustics >= 0.0 {
            interior.caustics = fin.caustics;
        }
        interior.old_refract = fin.refraction;
        if interior.ior == 0.0 {
            interior.ior = 1.0;
            interior.dispersion = 1.0;
        }
    }
    let (kind, own_box) = match p.kind {
        PendingKind::Shape(mut s) => {
            s.prepare();
            let b = s.bounds();
            (ObjectKind::Shape(s), b)
        }
        PendingKind::Csg(kind, children) => {
            let inherited = Inherited {
                texture: texture.as_ref(),
                interior_texture: interior_texture.as_ref(),
                interior,
                flags,
            };
            let children: Vec<Object> = children
                .into_iter()
                .map(|c| finish(c, Some(&inherited), default))
                .collect();
            (ObjectKind::Csg(kind, children), p.bbox)
        }
    };
    let bbox = match kind {
        ObjectKind::Shape(_) => narrowed(narrowed(own_box, &bound), &clip),
        ObjectKind::Csg(..) => own_box,
    };
    let mut texture = texture.unwrap_or_else(|| default.clone());
    texture.finalize();
    if let Some(t) = interior_texture.as_mut() {
        t.finalize();
    }
    Object {
        history: history_of(&kind, &clip, &bound),
        kind,
        texture,
        interior_texture,
        interior,
        texture_list: p.texture_list,
        flags,
        clip,
        bound,
        bbox,
    }
}

/// Whether POV-Ray removes a bounding object around this shape as unnecessary: not
/// around a mesh, a polynomial surface, or a quadric whose own box was not found from
/// its coefficients (the exceptions in `Parse_Object_Mods`).
fn drops_bound(s: &Shape) -> bool {
    match s {
        Shape::Mesh(_) | Shape::Poly(_) => false,
        Shape::Quadric(q) => q.automatic_bounds,
        _ => true,
    }
}

/// Adds a finished top-level object to the frame's list (POV-Ray `Link_To_Frame`): a
/// union that is not clipped and may be split is replaced by its children, each linked
/// the same way; a bounding object around a single shape is dropped, as POV-Ray finds it
/// unnecessary.
fn link(
    mut o: Object,
    split: bool,
    objects: &mut Vec<Object>,
    warnings: &mut Vec<Warning>,
    ctx: &BuildContext,
    span: Span,
) {
    if !o.bound.is_empty() && matches!(o.kind, ObjectKind::Shape(ref s) if drops_bound(s)) {
        o.bound.clear();
        o.bbox = o.shape().and_then(Geometry::bounds);
        o.bbox = narrowed(o.bbox, &o.clip);
        warnings.push(warning(
            ctx.file,
            span,
            "unnecessary bounding object removed",
        ));
    }
    if let ObjectKind::Csg(CsgKind::Union, children) = &o.kind {
        if children.iter().all(|c| c.flags.no_shadow) {
            o.flags.no_shadow = true;
        }
        let finite = children.iter().all(|c| c.bbox.is_some());
        if o.clip.is_empty() && split && (o.bound.is_empty() || finite) {
            if !o.bound.is_empty() {
                warnings.push(warning(ctx.file, span, "bounded CSG union split"));
            }
            let ObjectKind::Csg(_, children) = o.kind else {
                unreachable!()
            };
            for c in children {
                link(c, true, objects, warnings, ctx, span);
            }
            return;
        }
    }
    objects.push(o);
}

/// The geometry of an object node on its own, not linked to a scene (see
/// [`super::object_geometry`]).
pub(super) fn geometry(ctx: &BuildContext, o: ObjectNode) -> BuildResult<super::super::Object> {
    let span = crate::sdl::token::Span::default();
    let mut warnings = Vec::new();
    match build_pending(ctx, o, span, &mut warnings)? {
        Some(p) => Ok(finish(p, None, &Texture::default())),
        None => Ok(Object::from_shape(Shape::Sphere(Sphere::new(
            glam::DVec3::ZERO,
            0.0,
        )))),
    }
}

/// Builds a top-level object node and links it to `objects`.
pub(super) fn build_object(
    ctx: &BuildContext,
    o: ObjectNode,
    span: Span,
    objects: &mut Vec<Object>,
    warnings: &mut Vec<Warning>,
) -> BuildResult<()> {
    let default = match &o.linked_default {
        Some(d) => build_texture(ctx, d)?,
        None => Texture::default(),
    };
    let Some(mut p) = build_pending(ctx, o, span, warnings)? else {
        return Ok(());
    };
    register_light_groups(ctx, &mut p, span, warnings)?;
    let split = p.split_union;
    let object = finish(p, None, &default);
    link(object, split, objects, warnings, ctx, span);
    Ok(())
}

/// POV-Ray stops at a light source in a clipping or bounding object ("Illegal texture or
/// patch in clip, bound or object pattern").
fn no_light_in(ctx: &BuildContext, o: &ObjectNode, span: Span, block: &str) -> BuildResult<()> {
    fn has_light(o: &ObjectNode) -> bool {
        match &o.shape {
            ShapeNode::Light(_) | ShapeNode::LightGroup(_) => true,
            ShapeNode::Csg { children, .. } => children.iter().any(has_light),
            _ => false,
        }
    }
    if has_light(o) {
        return Err(Box::new(SyntaxError::new(
            ctx.file,
            span,
            format!("a light source cannot be part of `{block}`"),
            "has a light source",
        )));
    }
    Ok(())
}

/// Builds the lights of the light groups in `p`, innermost first, and marks each object
/// with the innermost group it is in (POV-Ray `Promote_Local_Lights`: a nested group's
/// objects keep their own group's lights).
fn register_light_groups(
    ctx: &BuildContext,
    p: &mut Pending,
    span: Span,
    warnings: &mut Vec<Warning>,
) -> BuildResult<()> {
    if let PendingKind::Csg(_, children) = &mut p.kind {
        for c in children {
            register_light_groups(ctx, c, span, warnings)?;
        }
    }
    let Some(group) = p.group.take() else {
        return Ok(());
    };
    let mut lights = Vec::with_capacity(group.lights.len());
    for l in &group.lights {
        lights.push(build_light(ctx, l, span, warnings)?);
    }
    if group.scene_lights {
        ctx.scene_lights.borrow_mut().extend(lights);
        return Ok(());
    }
    let id = {
        let mut groups = ctx.light_groups.borrow_mut();
        groups.push(lights);
        (groups.len() - 1) as u32
    };
    mark_group(p, id, !group.global_lights);
    Ok(())
}

/// Gives `p` and its parts not yet in a group the light group `id`.
fn mark_group(p: &mut Pending, id: u32, no_global_lights: bool) {
    if p.flags.light_group.is_some() {
        return;
    }
    p.flags.light_group = Some(id);
    p.flags.no_global_lights = no_global_lights;
    if let PendingKind::Csg(_, children) = &mut p.kind {
        for c in children {
            mark_group(c, id, no_global_lights);
        }
    }
}

/// The `looks_like` object of light `l` as an object statement: moved to the light's
/// location as it was when the block was read, between the object's own modifiers and
/// those after it, then by the light's later transforms; it casts no shadow (POV-Ray
/// `Parse_Light_Source`).
pub(super) fn looks_like_node(l: &LightSourceNode, o: &LightObject, span: Span) -> ObjectNode {
    let centre = super::compose(&l.transforms[..o.after_transforms]).point(l.location);
    let mut node = light_object_node(l, o, span);
    node.modifiers.insert(
        o.own_modifiers,
        Spanned::new(
            ObjectModifier::Transform(TransformOp::Translate(centre)),
            span,
        ),
    );
    node.modifiers
        .push(Spanned::new(ObjectModifier::NoShadow, span));
    node
}

/// The object of a light's `looks_like` or `projected_through` with the light's
/// transforms written after the block.
fn light_object_node(l: &LightSourceNode, o: &LightObject, span: Span) -> ObjectNode {
    let mut node = (*o.object).clone();
    for op in &l.transforms[o.after_transforms..] {
        node.modifiers
            .push(Spanned::new(ObjectModifier::Transform(*op), span));
    }
    node
}

/// A light source of the scene: its points and axes moved by its transforms, its
/// direction the unit vector to `point_at` (POV-Ray `Parse_Light_Source`,
/// `LightSource::Transform`), its `projected_through` object built.
pub(super) fn build_light(
    ctx: &BuildContext,
    l: &LightSourceNode,
    span: Span,
    warnings: &mut Vec<Warning>,
) -> BuildResult<LightSource> {
    let t = super::compose(&l.transforms);
    let c = l.colour.0;
    let location = t.point(l.location);
    let point_at = t.point(l.point_at);
    let mut direction = point_at - location;
    let len = direction.length();
    if len > crate::scene::geometry::EPSILON {
        direction *= 1.0 / len;
    }
    // POV-Ray `Post_Process`: `orient` makes the light circular, and a circular light
    // one sample wide (an oriented light that is not an area light among them) is not.
    let (axis1, axis2) = match l.area {
        Some(a) => (t.vector(a.axis1), t.vector(a.axis2)),
        None => (t.vector(DVec3::Z), t.vector(DVec3::Y)),
    };
    let (size1, size2) = l.area.map_or((0, 0), |a| (a.size1, a.size2));
    let mut circular = l.circular;
    if l.orient {
        if !circular {
            circular = true;
            warnings.push(warning(
                ctx.file,
                span,
                "orient can only be used with circular area lights; this area light is now circular",
            ));
        }
        if (axis1.length() - axis2.length()).abs() > crate::scene::geometry::EPSILON {
            warnings.push(warning(
                ctx.file,
                span,
                "with orient the two axes of an area light must be of equal length; only the first one's length is used",
            ));
        }
        if size1 != size2 {
            warnings.push(warning(
                ctx.file,
                span,
                "with orient the two sample sizes of an area light should be equal",
            ));
        }
    }
    if circular && (size1 <= 1 || size2 <= 1) {
        warnings.push(warning(
            ctx.file,
            span,
            "circular area lights must have more than one sample along each axis; this one is not circular",
        ));
        circular = false;
    }
    let area = l.area.map(|a| AreaLight {
        axis1,
        axis2,
        size1: a.size1 as usize,
        size2: a.size2 as usize,
        jitter: l.jitter,
        adaptive: l.adaptive,
        circular,
        orient: l.orient,
        full: l.area_illumination,
    });
    let projected_through = match &l.projected_through {
        Some(o) => {
            let node = light_object_node(l, o, span);
            let default = Texture::default();
            build_pending(ctx, node, span, warnings)?.map(|p| Box::new(finish(p, None, &default)))
        }
        None => None,
    };
    Ok(LightSource {
        location,
        colour: glam::Vec3::new(c[0] as f32, c[1] as f32, c[2] as f32),
        kind: match l.kind {
            LightKind::Point => crate::scene::light::LightKind::Point,
            LightKind::Spot => crate::scene::light::LightKind::Spot,
            LightKind::Cylinder => crate::scene::light::LightKind::Cylinder,
        },
        parallel: l.parallel,
        point_at,
        direction,
        radius: l.radius,
        falloff: l.falloff,
        tightness: l.tightness,
        area,
        fade_distance: l.fade_distance.unwrap_or(0.0),
        fade_power: l.fade_power.unwrap_or(0.0),
        shadowless: l.shadowless,
        media_interaction: l.media_interaction,
        media_attenuation: l.media_attenuation,
        projected_through,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn boxes_combine_as_pov_ray() {
        let a = Some((glam::DVec3::ZERO, glam::DVec3::ONE));
        let b = Some((glam::DVec3::splat(0.5), glam::DVec3::splat(2.0)));
        assert_eq!(
            union_bounds(a, b),
            Some((glam::DVec3::ZERO, glam::DVec3::splat(2.0)))
        );
        assert_eq!(union_bounds(a, None), None);
        assert_eq!(
            overlap([a, None, b].into_iter()),
            Some((glam::DVec3::splat(0.5), glam::DVec3::ONE))
        );
        assert_eq!(overlap([None, None].into_iter()), None);
    }
}
