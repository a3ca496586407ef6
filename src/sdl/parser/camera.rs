//! `camera { }`.

use super::*;

impl<'a> Parser<'a> {
    pub(super) fn parse_camera(&mut self) -> PResult<Vec<Spanned<CameraItem>>> {
        self.expect_punct('{', "after `camera`")?;
        let mut items = Vec::new();
        let mut first = true;
        if let Some(Value::Camera(c)) =
            self.leading_identifier(|v| matches!(v, Value::Camera(_)))?
        {
            items = c;
            first = false;
        }
        loop {
            let t = *self.peek()?;
            let Some(word) = self.peek_ident()? else {
                self.close_or_expected("camera", || expected(Role::CameraItem))?;
                return Ok(items);
            };
            let item = match word {
                "perspective" => {
                    if !first {
                        return Err(self.error(
                            t.span,
                            "the camera type `perspective` must come first inside `camera { }`",
                            "must be first",
                        ));
                    }
                    self.next()?;
                    CameraItem::Perspective
                }
                "location" | "look_at" | "direction" | "up" | "right" | "sky" => {
                    self.next()?;
                    let v = self.parse_vector()?;
                    match word {
                        "location" => CameraItem::Location(v),
                        "look_at" => CameraItem::LookAt(v),
                        "direction" => CameraItem::Direction(v),
                        "up" => CameraItem::Up(v),
                        "right" => CameraItem::Right(v),
                        _ => CameraItem::Sky(v),
                    }
                }
                "angle" => {
                    self.next()?;
                    let start = self.peek()?.span;
                    let a = self.parse_float()?;
                    if !(0.0..180.0).contains(&a) {
                        return Err(self.error(
                            start.to(self.last_span),
                            format!("camera angle must be at least 0 and less than 180 degrees, found {a}"),
                            "out of range",
                        ));
                    }
                    CameraItem::Angle(a)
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
}
