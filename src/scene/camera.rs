//! The perspective camera: POV-Ray's vectors, the order in which `angle`, `look_at` and
//! transforms are applied, and the primary ray of each sample.

use glam::DVec3;

use super::geometry::Ray;
use super::transform::Transform;
use crate::sdl::ast::{CameraItem, TransformOp};

/// A resolved camera: the final location and the direction/right/up vectors that span the
/// image plane (`u, v ∈ [−0.5, 0.5]`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Camera {
    /// Eye point.
    pub location: DVec3,
    /// From the eye to the centre of the image plane.
    pub direction: DVec3,
    /// Full width of the image plane.
    pub right: DVec3,
    /// Full height of the image plane.
    pub up: DVec3,
}

/// Non-fatal remarks made while resolving a camera.
#[derive(Debug, Clone, PartialEq)]
pub enum CameraWarning {
    /// `look_at` along `sky`: the right vector could not be computed.
    SkyParallelToView,
}

impl Default for Camera {
    /// POV-Ray's default camera: at the origin looking along +z, `right <1.33,0,0>`,
    /// `up <0,1,0>`, `direction <0,0,1>`.
    fn default() -> Self {
        Camera {
            location: DVec3::ZERO,
            direction: DVec3::Z,
            right: DVec3::new(1.33, 0.0, 0.0),
            up: DVec3::Y,
        }
    }
}

impl Camera {
    /// Resolves `camera { ... }` items as POV-Ray does after the closing brace: last value
    /// of each vector wins; then `angle`, then `look_at`, then the transforms in order.
    pub fn from_items<'a>(
        items: impl IntoIterator<Item = &'a CameraItem>,
    ) -> (Camera, Vec<CameraWarning>) {
        let d = Camera::default();
        let (mut location, mut direction, mut right, mut up) =
            (d.location, d.direction, d.right, d.up);
        let mut sky = DVec3::Y;
        let mut look_at = None;
        let mut angle = None;
        let mut transforms: Vec<TransformOp> = Vec::new();
        for item in items {
            match *item {
                CameraItem::Perspective => {}
                CameraItem::Location(v) => location = v,
                CameraItem::LookAt(v) => look_at = Some(v),
                CameraItem::Direction(v) => direction = v,
                CameraItem::Up(v) => up = v,
                CameraItem::Right(v) => right = v,
                CameraItem::Sky(v) => sky = v,
                CameraItem::Angle(a) => angle = Some(a),
                CameraItem::Transform(op) => transforms.push(op),
            }
        }
        let mut warnings = Vec::new();
        // angle: direction length so that the image plane's width subtends `angle`:
        // |direction| = (|right| / 2) / tan(angle / 2).
        if let Some(a) = angle
            && a > 0.0
        {
            let half = (a * 0.5).to_radians();
            direction = direction.normalize() * (0.5 * right.length() / half.tan());
        }
        // look_at: keep the three lengths and the handedness, rebuild the frame from sky.
        if let Some(target) = look_at {
            let dl = direction.length();
            let ul = up.length();
            let rl = right.length();
            let handedness = up.cross(direction).dot(right);
            let dir = (target - location).normalize();
            let mut r = sky.cross(dir);
            if r.length() < 1e-10 {
                warnings.push(CameraWarning::SkyParallelToView);
                r = right;
            }
            let r = r.normalize();
            let u = dir.cross(r);
            direction = dir * dl;
            right = if handedness > 0.0 { r * rl } else { -r * rl };
            up = u * ul;
        }
        let t = transforms.iter().fold(Transform::IDENTITY, |acc, op| {
            acc.then(&Transform::from_op(op))
        });
        let camera = Camera {
            location: t.point(location),
            direction: t.vector(direction),
            right: t.vector(right),
            up: t.vector(up),
        };
        (camera, warnings)
    }

    /// The primary ray through trace coordinates `(sx, sy)` of a `width × height` image:
    /// `(column, row)` for a pixel centre, fractional for anti-aliasing sub-samples; row 0
    /// is the top row. `u = (sx + 0.5)/W − 0.5`, `v = ((H − 1) − (sy − 0.5))/H − 0.5`,
    /// direction `normalize(D + u·R + v·U)`.
    pub fn ray(&self, sx: f64, sy: f64, width: f64, height: f64) -> Ray {
        let u = (sx + 0.5) / width - 0.5;
        let v = ((height - 1.0) - (sy - 0.5)) / height - 0.5;
        let d = self.direction + u * self.right + v * self.up;
        Ray::new(self.location, d.normalize())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn close(a: DVec3, b: DVec3) -> bool {
        (a - b).length() < 1e-12
    }

    #[test]
    fn default_camera_centre_ray_looks_along_z() {
        let c = Camera::default();
        // Centre of a 3x3 image: pixel (1,1).
        let r = c.ray(1.0, 1.0, 3.0, 3.0);
        assert!(close(r.direction, DVec3::Z));
        // Top-left pixel of a 2x2 image: u = -0.25, v = +0.25.
        let r = c.ray(0.0, 0.0, 2.0, 2.0);
        let expected = DVec3::new(-0.25 * 1.33, 0.25, 1.0).normalize();
        assert!(close(r.direction, expected));
    }

    #[test]
    fn look_at_keeps_lengths_and_builds_frame_from_sky() {
        let items = [
            CameraItem::Location(DVec3::new(0.0, 0.0, -3.0)),
            CameraItem::LookAt(DVec3::ZERO),
        ];
        let (c, w) = Camera::from_items(&items);
        assert!(w.is_empty());
        assert!(close(c.location, DVec3::new(0.0, 0.0, -3.0)));
        assert!(close(c.direction, DVec3::Z));
        assert!(close(c.right, DVec3::new(1.33, 0.0, 0.0)));
        assert!(close(c.up, DVec3::Y));

        // Looking along +x from the origin: right becomes -z (sky × d = y × x = -z).
        let items = [CameraItem::LookAt(DVec3::new(5.0, 0.0, 0.0))];
        let (c, _) = Camera::from_items(&items);
        assert!(close(c.direction, DVec3::X));
        assert!(close(c.right, DVec3::new(0.0, 0.0, -1.33)));
        assert!(close(c.up, DVec3::Y));
    }

    #[test]
    fn angle_sets_direction_length() {
        // angle 90 with right length 1.33: |direction| = 0.665 / tan(45°) = 0.665.
        let items = [CameraItem::Angle(90.0)];
        let (c, _) = Camera::from_items(&items);
        assert!((c.direction.length() - 0.665).abs() < 1e-12);
    }

    #[test]
    fn left_handed_right_vector_mirrors() {
        let items = [
            CameraItem::Right(DVec3::new(-1.33, 0.0, 0.0)),
            CameraItem::LookAt(DVec3::new(0.0, 0.0, 1.0)),
        ];
        let (c, _) = Camera::from_items(&items);
        assert!(close(c.right, DVec3::new(-1.33, 0.0, 0.0)));
    }

    #[test]
    fn sky_parallel_to_view_warns() {
        let items = [CameraItem::LookAt(DVec3::new(0.0, 5.0, 0.0))];
        let (_, w) = Camera::from_items(&items);
        assert_eq!(w, vec![CameraWarning::SkyParallelToView]);
    }
}
