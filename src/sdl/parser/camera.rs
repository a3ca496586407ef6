//! `camera { }`, with POV-Ray 3.5+'s rules (`Parser::Parse_Camera` and
//! `Parser::Parse_Camera_Mods` in parse.cpp): the camera type comes first, `angle` is read
//! as the type wants it, everything else may follow in any order.

use super::*;

/// The words that select a camera type; only the first item may be one of them.
const TYPE_WORDS: &[&str] = &[
    "perspective",
    "orthographic",
    "fisheye",
    "ultra_wide_angle",
    "omnimax",
    "panoramic",
    "cylinder",
    "spherical",
    "mesh_camera",
];

impl<'a> Parser<'a> {
    pub(super) fn parse_camera(&mut self) -> PResult<Vec<Spanned<CameraItem>>> {
        self.expect_punct('{', "after `camera`")?;
        let mut items = Vec::new();
        let mut first = true;
        // After a declared camera only transforms may follow (POV-Ray 3.5+ copies the
        // finished camera and moves it).
        let mut declared = false;
        if let Some(Value::Camera(c)) =
            self.leading_identifier(|v| matches!(v, Value::Camera(_)))?
        {
            items = c;
            first = false;
            declared = true;
        }
        // The type so far: a declared camera's, else perspective.
        let mut kind = items
            .iter()
            .find_map(|i: &Spanned<CameraItem>| match i.value {
                CameraItem::Type(k) => Some(k),
                _ => None,
            })
            .unwrap_or(CameraType::Perspective);
        loop {
            let t = *self.peek()?;
            let Some(word) = self.peek_ident()? else {
                self.close_or_expected("camera", || expected(Role::CameraItem))?;
                return Ok(items);
            };
            if declared
                && !matches!(
                    word,
                    "translate" | "rotate" | "scale" | "transform" | "matrix"
                )
            {
                return Err(self.error(
                    t.span,
                    format!(
                        "`{word}` after a declared camera: only translate, rotate, scale, \
                         transform and matrix may follow it"
                    ),
                    "only transforms here",
                ));
            }
            let item = match word {
                w if TYPE_WORDS.contains(&w) => {
                    if !first {
                        return Err(self.error(
                            t.span,
                            format!(
                                "the camera type `{w}` must come first inside `camera {{ }}`, \
                                 and only once"
                            ),
                            "must be first",
                        ));
                    }
                    self.next()?;
                    if w == "mesh_camera" {
                        let node = self.parse_mesh_camera()?;
                        items.push(Spanned::new(
                            CameraItem::Type(CameraType::Mesh),
                            t.span.to(self.last_span),
                        ));
                        kind = CameraType::Mesh;
                        first = false;
                        items.push(Spanned::new(
                            CameraItem::MeshCamera(node),
                            t.span.to(self.last_span),
                        ));
                        continue;
                    }
                    kind = match w {
                        "perspective" => CameraType::Perspective,
                        "orthographic" => CameraType::Orthographic,
                        "fisheye" => CameraType::Fisheye,
                        "ultra_wide_angle" => CameraType::UltraWideAngle,
                        "omnimax" => CameraType::Omnimax,
                        "panoramic" => CameraType::Panoramic,
                        "spherical" => CameraType::Spherical,
                        _ => {
                            let start = self.peek()?.span;
                            let n = self.parse_float()?.trunc();
                            if !(1.0..=4.0).contains(&n) {
                                return Err(self.error(
                                    start.to(self.last_span),
                                    format!(
                                        "invalid cylinder camera type {n}: the valid types are \
                                         1 to 4"
                                    ),
                                    "not 1, 2, 3 or 4",
                                ));
                            }
                            CameraType::Cylinder(n as u8)
                        }
                    };
                    CameraItem::Type(kind)
                }
                "location" | "look_at" | "direction" | "up" | "right" | "sky" | "focal_point" => {
                    self.next()?;
                    let v = self.parse_vector()?;
                    match word {
                        "location" => CameraItem::Location(v),
                        "look_at" => CameraItem::LookAt(v),
                        "direction" => CameraItem::Direction(v),
                        "up" => CameraItem::Up(v),
                        "right" => CameraItem::Right(v),
                        "focal_point" => CameraItem::FocalPoint(v),
                        _ => CameraItem::Sky(v),
                    }
                }
                "angle" if kind == CameraType::Mesh => {
                    return Err(self.error(
                        t.span,
                        "a mesh camera has no angle",
                        "not a mesh camera item",
                    ));
                }
                "angle" => {
                    self.next()?;
                    self.parse_camera_angle(kind)?
                }
                "normal" => {
                    self.next()?;
                    CameraItem::Normal(self.parse_normal()?)
                }
                "aperture" => {
                    self.next()?;
                    CameraItem::Aperture(self.parse_float()?)
                }
                "bokeh" => {
                    // `bokeh { pigment { … } … }` (POV-Ray `Parse_Camera`): the last
                    // pigment counts.
                    self.next()?;
                    self.expect_punct('{', "after `bokeh`")?;
                    let mut pigment = None;
                    while self.peek_ident()? == Some("pigment") {
                        self.next()?;
                        pigment = Some(Box::new(self.parse_pigment()?));
                    }
                    self.expect_punct('}', "to close `bokeh` (it holds a `pigment { … }`)")?;
                    CameraItem::Bokeh(pigment)
                }
                "confidence" | "variance" => {
                    self.next()?;
                    let v = self.parse_float()?;
                    // POV-Ray keeps its default for a value out of range, with a warning.
                    let ok = if word == "confidence" {
                        v > 0.0 && v < 1.0
                    } else {
                        (0.0..=1.0).contains(&v)
                    };
                    if !ok {
                        self.warn(
                            t.span.to(self.last_span),
                            format!("illegal {word} value {v}; the default is used"),
                        );
                        first = false;
                        continue;
                    }
                    if word == "confidence" {
                        CameraItem::Confidence(v)
                    } else {
                        CameraItem::Variance(v)
                    }
                }
                "blur_samples" => {
                    self.next()?;
                    self.parse_blur_samples()?
                }
                w => match self.parse_transform(w)? {
                    Some(op) => CameraItem::Transform(op),
                    None => {
                        let t = *self.peek()?;
                        return Err(
                            self.expected(t, &format!("{} or `}}`", expected(Role::CameraItem)))
                        );
                    }
                },
            };
            first = false;
            items.push(Spanned::new(item, t.span.to(self.last_span)));
        }
    }

    /// The numbers after `angle`, as the camera type reads them: an orthographic camera's
    /// number is optional (0 when left out), a spherical camera's is `H [, V]`. A negative
    /// angle is an error; so is one of 180 or more for the perspective and orthographic
    /// projections (POV-Ray checks that when the camera is finished).
    fn parse_camera_angle(&mut self, kind: CameraType) -> PResult<CameraItem> {
        let start = self.peek()?.span;
        let negative = |p: &mut Self, a: f64, what: &str| -> PResult<()> {
            if a < 0.0 {
                return Err(p.error(
                    start.to(p.last_span),
                    format!("negative {what}angle {a}: a camera angle must be at least 0"),
                    "negative",
                ));
            }
            Ok(())
        };
        match kind {
            CameraType::Spherical => {
                let h = self.parse_float()?;
                negative(self, h, "horizontal ")?;
                if self.peek()?.kind.is_punct(',') {
                    self.next()?;
                }
                let v = if self.starts_float()? {
                    self.parse_float()?
                } else {
                    h * 0.5
                };
                negative(self, v, "vertical ")?;
                Ok(CameraItem::SphericalAngle(h, v))
            }
            _ => {
                let a = if kind == CameraType::Orthographic && !self.starts_float()? {
                    0.0
                } else {
                    self.parse_float()?
                };
                negative(self, a, "")?;
                if matches!(kind, CameraType::Perspective | CameraType::Orthographic) && a >= 180.0
                {
                    return Err(self.error(
                        start.to(self.last_span),
                        format!(
                            "a {} camera's angle must be less than 180 degrees, found {a}",
                            kind.keyword()
                        ),
                        "180 or more",
                    ));
                }
                Ok(CameraItem::Angle(a))
            }
        }
    }

    /// The block after `mesh_camera` (POV-Ray `Parser::Parse_Mesh_Camera`): rays per
    /// pixel, the distribution method, an optional longest ray distance, the meshes and an
    /// optional `smooth`, with POV-Ray's checks.
    fn parse_mesh_camera(&mut self) -> PResult<MeshCameraNode> {
        self.expect_punct('{', "after `mesh_camera`")?;
        let integer = |p: &mut Self| -> PResult<(f64, Span)> {
            let start = p.peek()?.span;
            let v = p.parse_float()?.trunc();
            Ok((v, start.to(p.last_span)))
        };
        let (rays, rays_span) = integer(self)?;
        if rays < 1.0 {
            return Err(self.error(
                rays_span,
                format!("a mesh camera needs at least 1 ray per pixel, found {rays}"),
                "rays per pixel",
            ));
        }
        if self.peek()?.kind.is_punct(',') {
            self.next()?;
        }
        let (method, method_span) = integer(self)?;
        if !(0.0..=3.0).contains(&method) {
            return Err(self.error(
                method_span,
                format!("unrecognized mesh camera distribution method {method}: 0 to 3"),
                "not 0, 1, 2 or 3",
            ));
        }
        if method >= 2.0 && rays != 1.0 {
            return Err(self.error(
                rays_span,
                format!("distribution method {method} takes 1 ray per pixel, found {rays}"),
                "must be 1",
            ));
        }
        if self.peek()?.kind.is_punct(',') {
            self.next()?;
        }
        let max_distance = if self.starts_float()? {
            self.parse_float()?
        } else {
            0.0
        };
        let mut meshes = Vec::new();
        loop {
            let t = *self.peek()?;
            match t.kind {
                TokenKind::Ident("mesh") => {
                    self.next()?;
                    let m = self.parse_mesh()?;
                    meshes.push(Spanned::new(m, t.span.to(self.last_span)));
                }
                // POV-Ray reads a `mesh2` here with the `mesh` syntax too; a mesh2 is
                // given as `mesh { Declared_Mesh2 }`.
                TokenKind::Ident("mesh2") => {
                    self.next()?;
                    let m = self.parse_mesh()?;
                    meshes.push(Spanned::new(m, t.span.to(self.last_span)));
                }
                _ => break,
            }
        }
        let t = *self.peek()?;
        let smooth = t.kind == TokenKind::Ident("smooth");
        if smooth {
            self.next()?;
            if method != 3.0 {
                return Err(self.error(
                    t.span,
                    "`smooth` can only be used with mesh camera distribution method 3",
                    "not method 3",
                ));
            }
        }
        let close = *self.peek()?;
        if meshes.is_empty() {
            return Err(self.expected(close, "a mesh or mesh2 in `mesh_camera`"));
        }
        if method == 0.0 && rays > meshes.len() as f64 {
            return Err(self.error(
                rays_span,
                format!(
                    "distribution method 0 takes at most as many rays per pixel as meshes ({})",
                    meshes.len()
                ),
                "more rays than meshes",
            ));
        }
        self.expect_punct('}', "to close `mesh_camera`")?;
        Ok(MeshCameraNode {
            rays: rays.min(u32::MAX as f64) as u32,
            method: method as u32,
            max_distance,
            meshes,
            smooth,
        })
    }

    /// `blur_samples MIN, MAX` or `blur_samples MAX` after the keyword (POV-Ray truncates
    /// both to integers; the first must be at least 1 and not above the second).
    fn parse_blur_samples(&mut self) -> PResult<CameraItem> {
        let start = self.peek()?.span;
        let first = self.parse_float()?;
        let min = first.clamp(i32::MIN as f64, i32::MAX as f64) as i32;
        if min <= 0 {
            return Err(self.error(
                start.to(self.last_span),
                format!("illegal number of focal blur samples {first}: at least 1 is needed"),
                "not at least 1",
            ));
        }
        if self.peek()?.kind.is_punct(',') {
            self.next()?;
        }
        let max = if self.starts_float()? {
            self.parse_float()?.clamp(i32::MIN as f64, i32::MAX as f64) as i32
        } else {
            0
        };
        if max == 0 {
            return Ok(CameraItem::BlurSamples(0, min));
        }
        if min > max {
            return Err(self.error(
                start.to(self.last_span),
                format!(
                    "the focal blur samples minimum {min} must not be larger than the maximum {max}"
                ),
                "minimum above maximum",
            ));
        }
        Ok(CameraItem::BlurSamples(min, max))
    }
}
