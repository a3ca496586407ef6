//! The camera: POV-Ray's vectors, the order in which `angle`, `look_at` and transforms are
//! applied (`Parser::Parse_Camera` in parse.cpp), and the primary ray of each sample for
//! every projection (`TracePixel::CreateCameraRay` in tracepixel.cpp).

use glam::DVec3;

use super::focal_blur::Lens;
use super::geometry::Ray;
use super::normal::Normal;
use super::shape::Mesh;
use super::transform::{Transform, axis_rotation};
use crate::sdl::ast::{CameraItem, CameraType, TransformOp};

/// POV-Ray's `EPSILON` (frame.h), used by the camera's tests.
const EPSILON: f64 = 1.0e-10;

/// POV-Ray's `BOUND_HUGE`: the panoramic camera's slope at the poles.
const BOUND_HUGE: f64 = 2.0e10;

/// POV-Ray's `M_PI_180` literal (degrees to radians).
#[allow(clippy::excessive_precision)]
const M_PI_180: f64 = 0.01745329251994329576;

/// POV-Ray's `M_PI_360` literal (half degrees to radians).
#[allow(clippy::excessive_precision)]
const M_PI_360: f64 = 0.00872664625997164788;

/// Focal blur settings (`aperture`, `blur_samples`, `confidence`, `variance`,
/// `focal_point`), as POV-Ray keeps them after parsing.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FocalBlur {
    /// `aperture`: the diameter of the lens.
    pub aperture: f64,
    /// Most samples per pixel (`blur_samples`' last number).
    pub samples: u32,
    /// Samples taken before the confidence test may stop (0 without a minimum).
    pub min_samples: u32,
    /// `confidence` (default 0.9).
    pub confidence: f64,
    /// `variance` (default 1/10000).
    pub variance: f64,
    /// Distance from the eye to the plane in focus, before the camera's transforms.
    pub focal_distance: f64,
}

/// A resolved camera: its type, the final location and the direction/right/up vectors
/// that span the image plane (`u, v ∈ [−0.5, 0.5]`), after every transform.
#[derive(Debug, Clone, PartialEq)]
pub struct Camera {
    /// The projection.
    pub kind: CameraType,
    /// Eye point.
    pub location: DVec3,
    /// From the eye to the centre of the image plane.
    pub direction: DVec3,
    /// Full width of the image plane.
    pub right: DVec3,
    /// Full height of the image plane.
    pub up: DVec3,
    /// `angle` in degrees (90 when not given; the perspective and orthographic cameras
    /// have already turned it into the direction's length).
    pub angle: f64,
    /// A spherical camera's horizontal angle (default 360).
    pub h_angle: f64,
    /// A spherical camera's vertical angle (default 180).
    pub v_angle: f64,
    /// `normal { }`: perturbs each ray direction at the point `(x0, y0, 0)`.
    pub normal: Option<Normal>,
    /// Focal blur's lens, when `aperture` is not 0 and `blur_samples` were given.
    pub focal_blur: Option<Lens>,
    /// A mesh camera's meshes and settings (set by the scene builder).
    pub mesh: Option<MeshCamera>,
}

/// `mesh_camera { }`: rays leave from mesh faces along their normals.
#[derive(Debug, Clone, PartialEq)]
pub struct MeshCamera {
    /// Rays per pixel.
    pub rays: u32,
    /// Distribution method: 0 one mesh per ray, 1 the faces of all meshes in turn, 2 the
    /// meshes side by side, 3 by uv coordinates.
    pub method: u32,
    /// Longest distance a ray looks along (0: no limit).
    pub max_distance: f64,
    /// Interpolated normals (method 3).
    pub smooth: bool,
    /// The meshes, each with its transform.
    pub meshes: Vec<Mesh>,
}

/// Non-fatal remarks made while resolving a camera.
#[derive(Debug, Clone, PartialEq)]
pub enum CameraWarning {
    /// `look_at` along `sky`: the right vector could not be computed.
    SkyParallelToView,
    /// Two of direction, right and up are not perpendicular (POV-Ray warns and renders
    /// the skewed camera).
    NotPerpendicular,
}

impl Default for Camera {
    /// POV-Ray's default camera: perspective, at the origin looking along +z,
    /// `right <1.33,0,0>`, `up <0,1,0>`, `direction <0,0,1>`.
    fn default() -> Self {
        Camera {
            kind: CameraType::Perspective,
            location: DVec3::ZERO,
            direction: DVec3::Z,
            right: DVec3::new(1.33, 0.0, 0.0),
            up: DVec3::Y,
            angle: 90.0,
            h_angle: 360.0,
            v_angle: 180.0,
            normal: None,
            focal_blur: None,
            mesh: None,
        }
    }
}

/// A primary ray and whether its origin differs from the eye, so that the interiors
/// containing it must be found again (POV-Ray `InitRayContainerState(ray, true)`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CameraRay {
    /// The ray, direction normalised.
    pub ray: Ray,
    /// The origin is not the camera location.
    pub moved_origin: bool,
    /// Longest distance to look along the ray (a mesh camera's; infinite otherwise).
    pub max_distance: f64,
}

impl Camera {
    /// Resolves `camera { ... }` items as POV-Ray 3.5+ does after the closing brace: last
    /// value of each vector wins; then `angle`, `look_at`, the orthographic resizing,
    /// `focal_point` and finally the transforms in order. `normal` items are left to the
    /// caller (they need the scene's build context).
    pub fn from_items<'a>(
        items: impl IntoIterator<Item = &'a CameraItem>,
    ) -> (Camera, Vec<CameraWarning>) {
        let d = Camera::default();
        let (mut location, mut direction, mut right, mut up) =
            (d.location, d.direction, d.right, d.up);
        let mut kind = CameraType::Perspective;
        let mut sky = DVec3::Y;
        let mut look_at = None;
        let mut angle = None;
        let (mut h_angle, mut v_angle) = (d.h_angle, d.v_angle);
        let (mut had_up, mut had_right) = (false, false);
        let mut focal_point = None;
        let mut aperture = 0.0;
        let (mut min_samples, mut samples) = (0, 0);
        let (mut confidence, mut variance) = (0.9, 1.0 / 10000.0);
        let mut transforms: Vec<TransformOp> = Vec::new();
        for item in items {
            match *item {
                CameraItem::Type(k) => kind = k,
                CameraItem::Location(v) => location = v,
                CameraItem::LookAt(v) => look_at = Some(v),
                CameraItem::Direction(v) => direction = v,
                CameraItem::Up(v) => {
                    up = v;
                    had_up = true;
                }
                CameraItem::Right(v) => {
                    right = v;
                    had_right = true;
                }
                CameraItem::Sky(v) => sky = v,
                CameraItem::Angle(a) => angle = Some(a),
                CameraItem::SphericalAngle(h, v) => {
                    h_angle = h;
                    v_angle = v;
                }
                CameraItem::Normal(_) | CameraItem::MeshCamera(_) | CameraItem::Bokeh(_) => {}
                CameraItem::Aperture(a) => aperture = a,
                CameraItem::BlurSamples(lo, hi) => {
                    min_samples = lo;
                    samples = hi;
                }
                CameraItem::FocalPoint(v) => focal_point = Some(v),
                CameraItem::Confidence(c) => confidence = c,
                CameraItem::Variance(v) => variance = v,
                CameraItem::Transform(op) => transforms.push(op),
            }
        }
        let mut warnings = Vec::new();
        // POV-Ray's `Direction_Length`: 1 unless `angle` or `look_at` measured it; the
        // focal distance defaults to it.
        let mut direction_length = 1.0;
        // angle (perspective and orthographic only): direction length so that the image
        // plane's width subtends `angle`: |direction| = |right| / tan(angle / 2) / 2.
        let fov = matches!(kind, CameraType::Perspective | CameraType::Orthographic);
        let mut camera_angle = d.angle;
        if let Some(a) = angle {
            if fov && a > 0.0 {
                direction_length = right.length() / (a * M_PI_360).tan() / 2.0;
                direction = direction.normalize() * direction_length;
            }
            camera_angle = a;
        }
        // look_at: keep the three lengths and the handedness, rebuild the frame from sky.
        if let Some(target) = look_at {
            let dl = direction.length();
            direction_length = dl;
            let ul = up.length();
            let rl = right.length();
            let handedness = up.cross(direction).dot(right);
            let dir = (target - location).normalize();
            let mut r = sky.cross(dir);
            if r.x.abs() < EPSILON && r.y.abs() < EPSILON && r.z.abs() < EPSILON {
                warnings.push(CameraWarning::SkyParallelToView);
                r = right;
            }
            let r = r.normalize();
            let u = dir.cross(r);
            direction = dir * dl;
            right = if handedness > 0.0 { r * rl } else { -r * rl };
            up = u * ul;
        }
        // orthographic: without up and right given, or with an angle, the image plane is
        // resized to what a perspective camera sees at the look_at distance (the default
        // look_at is <0,0,1>).
        if kind == CameraType::Orthographic && ((!had_up && !had_right) || angle.is_some()) {
            let k1 = (look_at.unwrap_or(DVec3::Z) - location).length();
            let k2 = direction.length();
            if k1 > EPSILON && k2 > EPSILON {
                right *= k1 / k2;
                up *= k1 / k2;
            }
        }
        let focal_distance = match focal_point {
            Some(p) => (p - location).length(),
            None => direction_length,
        };
        let focal_distance = if focal_distance == 0.0 {
            1.0
        } else {
            focal_distance
        };
        let t = transforms.iter().fold(Transform::IDENTITY, |acc, op| {
            acc.then(&Transform::from_op(op))
        });
        let (direction, up) = (t.vector(direction), t.vector(up));
        let focal_blur = (aperture != 0.0 && samples > 0).then(|| {
            let settings = FocalBlur {
                aperture,
                samples: samples as u32,
                min_samples: min_samples.max(0) as u32,
                confidence,
                variance,
                focal_distance,
            };
            Lens::new(settings, direction, up)
        });
        let right = t.vector(right);
        let location = t.point(location);
        if right.dot(up).abs() > EPSILON
            || right.dot(direction).abs() > EPSILON
            || up.dot(direction).abs() > EPSILON
        {
            warnings.push(CameraWarning::NotPerpendicular);
        }
        let camera = Camera {
            kind,
            location,
            direction,
            right,
            up,
            angle: camera_angle,
            h_angle,
            v_angle,
            normal: None,
            focal_blur,
            mesh: None,
        };
        (camera, warnings)
    }

    /// The primary ray through trace coordinates `(sx, sy)` of a `width × height` image:
    /// `(column, row)` for a pixel centre, fractional for anti-aliasing sub-samples; row 0
    /// is the top row. `None` where the projection sends no ray (outside a fisheye's
    /// circle, below an omnimax's horizon). The focal blur's lens offset is not applied.
    pub fn ray(&self, sx: f64, sy: f64, width: f64, height: f64) -> Option<Ray> {
        self.camera_ray(sx, sy, width, height, None).map(|r| r.ray)
    }

    /// Like [`Camera::ray`], with the eye moved to focal blur lens sample `blur` when
    /// given (and the camera has a lens).
    pub fn camera_ray(
        &self,
        sx: f64,
        sy: f64,
        width: f64,
        height: f64,
        blur: Option<usize>,
    ) -> Option<CameraRay> {
        // Move to the centre of the pixel.
        let x = sx + 0.5;
        let y = sy - 0.5;
        let pi = std::f64::consts::PI;
        let rl = self.right.length();
        let ul = self.up.length();
        // Unit vectors for the projections that only use directions (SetupCamera's
        // `normalise`).
        let unit = !matches!(
            self.kind,
            CameraType::Perspective
                | CameraType::Orthographic
                | CameraType::Panoramic
                | CameraType::Spherical
        );
        let (d, r, u) = if unit {
            (
                self.direction.normalize(),
                self.right.normalize(),
                self.up.normalize(),
            )
        } else {
            (self.direction, self.right, self.up)
        };
        let aspect = match self.kind {
            CameraType::Cylinder(1 | 3) => ul,
            CameraType::Cylinder(_) => rl,
            CameraType::UltraWideAngle => ul / rl,
            _ => rl / ul,
        };
        // `x0, y0 ∈ [−0.5, 0.5]` for most projections.
        let half_x = x / width - 0.5;
        let half_y = ((height - 1.0) - y) / height - 0.5;
        let mut origin = self.location;
        let mut moved_origin = false;
        let (x0, y0, dir) = match self.kind {
            CameraType::Perspective => {
                moved_origin = blur.is_some() && self.focal_blur.is_some();
                (half_x, half_y, d + half_x * r + half_y * u)
            }
            CameraType::Orthographic => {
                origin = self.location + half_x * r + half_y * u;
                moved_origin = true;
                (half_x, half_y, d)
            }
            CameraType::Fisheye => {
                let x0 = (2.0 * x / width - 1.0) * rl;
                let y0 = (2.0 * ((height - 1.0) - y) / height - 1.0) * ul;
                let rad = (x0 * x0 + y0 * y0).sqrt();
                if rad > 1.0 {
                    return None;
                }
                let phi = polar_angle(x0, y0, rad);
                let theta = rad * self.angle * M_PI_360;
                let (sx, cx) = phi.sin_cos();
                let (sy, cy) = theta.sin_cos();
                (phi, theta, (cx * sy) * r + (sx * sy) * u + cy * d)
            }
            CameraType::Omnimax => {
                let mut x0 = 2.0 * x / width - 1.0;
                let mut y0 = 2.0 * ((height - 1.0) - y) / height - 1.0;
                if aspect > 1.0 {
                    if aspect > 1.283458 {
                        x0 *= aspect / 1.283458;
                        y0 = (y0 - 1.0) / 1.283458 + 1.0;
                    } else {
                        y0 = (y0 - 1.0) / aspect + 1.0;
                    }
                } else {
                    y0 /= aspect;
                }
                let rad = (x0 * x0 + y0 * y0).sqrt();
                if rad > 1.0 {
                    return None;
                }
                let phi = polar_angle(x0, y0, rad);
                let theta = 1.411269 * rad - 0.09439 * rad * rad * rad
                    + 0.25674 * rad * rad * rad * rad * rad;
                let (sx, cx) = phi.sin_cos();
                let (sy, cy) = theta.sin_cos();
                // Nothing below 45° under the projection axis.
                if sx * sy < (135.0 * M_PI_180).tan() * cy {
                    return None;
                }
                (phi, theta, (cx * sy) * r + (sx * sy) * u + cy * d)
            }
            CameraType::Panoramic => {
                let x0 = (1.0 - x / width) * pi;
                let y0 = std::f64::consts::FRAC_PI_2 * (2.0 * ((height - 1.0) - y) / height - 1.0);
                let (sx, cx) = x0.sin_cos();
                let ty = if (std::f64::consts::FRAC_PI_2 - y0.abs()).abs() < EPSILON {
                    if y0 > 0.0 { BOUND_HUGE } else { -BOUND_HUGE }
                } else {
                    y0.tan()
                };
                (x0, y0, cx * r + ty * u + sx * d)
            }
            CameraType::UltraWideAngle => {
                let x0 = half_x * (self.angle * M_PI_180);
                let y0 = half_y * (self.angle * aspect * M_PI_180);
                let (sx, cx) = x0.sin_cos();
                let (sy, cy) = y0.sin_cos();
                (x0, y0, sx * r + sy * u + (cx * cy) * d)
            }
            CameraType::Cylinder(n) => {
                let along_up = n == 1 || n == 3;
                let (x0, y0) = if along_up {
                    (half_x * (self.angle * M_PI_180), half_y * aspect)
                } else {
                    (half_x * aspect, half_y * (self.angle * M_PI_180))
                };
                match n {
                    1 => {
                        let (sx, cx) = x0.sin_cos();
                        (x0, y0, sx * r + y0 * u + cx * d)
                    }
                    2 => {
                        let (sy, cy) = y0.sin_cos();
                        (x0, y0, x0 * r + sy * u + cy * d)
                    }
                    3 => {
                        let (sx, cx) = x0.sin_cos();
                        origin = self.location + y0 * u;
                        moved_origin = true;
                        (x0, y0, sx * r + cx * d)
                    }
                    _ => {
                        let (sy, cy) = y0.sin_cos();
                        origin = self.location + x0 * r;
                        moved_origin = true;
                        (x0, y0, sy * u + cy * d)
                    }
                }
            }
            CameraType::Mesh => return self.mesh_ray(x, y, width, height, 0),
            CameraType::Spherical => {
                let y0 = half_y * ((self.v_angle / 360.0) * 2.0 * pi);
                let x0 = half_x * ((self.h_angle / 360.0) * 2.0 * pi);
                // Latitude about right, then longitude about up.
                let v1 = axis_rotation(r, -y0).point(d);
                (x0, y0, axis_rotation(u, x0).point(v1))
            }
        };
        let mut ray = Ray::new(origin, dir);
        if let (Some(n), Some(lens)) = (blur, &self.focal_blur) {
            lens.jitter(&mut ray, self.location, x, y, n);
        }
        let mut direction = ray.direction;
        if let Some(normal) = &self.normal {
            direction = normal.perturb(direction.normalize(), DVec3::new(x0, y0, 0.0));
        }
        ray.direction = direction.normalize();
        Some(CameraRay {
            ray,
            moved_origin,
            max_distance: f64::INFINITY,
        })
    }
}

impl Camera {
    /// Ray `ray_number` of a mesh camera at the (centre-moved) trace coordinates `(x, y)`
    /// (POV-Ray `TracePixel::CreateCameraRay`, `MESH_CAMERA`): the coordinates are clipped
    /// to the image and truncated to a face index; the ray leaves the face's centroid (or,
    /// for method 3, the point with those uv coordinates) along its normal, moved by the
    /// camera location's z along it and turned round when the direction's z is negative.
    /// `None` where no face answers.
    pub fn mesh_ray(
        &self,
        x: f64,
        y: f64,
        width: f64,
        height: f64,
        ray_number: usize,
    ) -> Option<CameraRay> {
        let mc = self.mesh.as_ref()?;
        let x = x.min(width - 1.0).max(0.0);
        let y = y.min(height - 1.0).max(0.0);
        let pixel = (y as u32 as usize) * (width as u32 as usize) + x as u32 as usize;
        let (mesh, origin, normal) = match mc.method {
            0 => {
                let mesh = mc.meshes.get(ray_number)?;
                let (o, n) = centroid_ray(mesh, pixel)?;
                (mesh, o, n)
            }
            1 => {
                let total: usize = mc.meshes.iter().map(|m| m.triangles.len()).sum();
                // POV-Ray offsets the index by whole face counts per ray, so only the
                // first ray of a pixel can find a face.
                let mut index = pixel + ray_number * total;
                if index >= total {
                    return None;
                }
                let mut found = None;
                for m in &mc.meshes {
                    if index < m.triangles.len() {
                        found = Some(m);
                        break;
                    }
                    index -= m.triangles.len();
                }
                let mesh = found?;
                let (o, n) = centroid_ray(mesh, index)?;
                (mesh, o, n)
            }
            2 => {
                let n = mc.meshes.len();
                let k = (x / (width / n as f64)) as usize;
                let mesh = mc.meshes.get(k)?;
                let index = (y as u32 as usize) * ((width as u32 as usize) / n) + x as u32 as usize;
                let (o, nrm) = centroid_ray(mesh, index)?;
                (mesh, o, nrm)
            }
            _ => {
                let mesh = mc.meshes.first()?;
                let u = (x - 0.5) / width;
                let v = 1.0 - (y + 0.5) / height;
                let (o, n) = uv_ray(mesh, u, v, mc.smooth)?;
                (mesh, o, n)
            }
        };
        let mut direction = normal;
        let mut origin = origin + self.location.z * direction;
        if self.direction.z < -EPSILON {
            direction = -direction;
        }
        if let Some(t) = &mesh.transform {
            origin = t.point(origin);
            direction = t.normal(direction);
        }
        if let Some(n) = &self.normal {
            direction = n.perturb(direction.normalize(), DVec3::ZERO);
        }
        Some(CameraRay {
            ray: Ray::new(origin, direction.normalize()),
            moved_origin: true,
            max_distance: if mc.max_distance >= EPSILON {
                mc.max_distance
            } else {
                f64::INFINITY
            },
        })
    }
}

/// The centroid of face `index` (summed in single precision, as POV-Ray stores the
/// vertices) and its face normal, in mesh space.
fn centroid_ray(mesh: &Mesh, index: usize) -> Option<(DVec3, DVec3)> {
    let tri = mesh.triangles.get(index)?;
    let [a, b, c] = tri.vertices.map(|k| mesh.vertices[k as usize]);
    let centroid = (a + b + c) / 3.0;
    Some((centroid.as_dvec3(), tri.normal.as_dvec3()))
}

/// The first face (in order) whose uv triangle holds `(u, v)`, within the 10 × 10 uv
/// bins POV-Ray indexes the faces by: the point with those uv coordinates and its normal
/// (interpolated with `smooth`), in mesh space.
fn uv_ray(mesh: &Mesh, u: f64, v: f64, smooth: bool) -> Option<(DVec3, DVec3)> {
    let bin = |w: f64| -> i64 { ((w * 10.0) as u32).min(9) as i64 };
    let (ub, vb) = (bin(u), bin(v));
    let face_bin = |w: f64| -> i64 { (((w * 10.0) as i32) as i64).min(9) };
    for (i, tri) in mesh.triangles.iter().enumerate() {
        let uv = match mesh.uv_indices.get(i) {
            Some(idx) => idx.map(|k| mesh.uvs[k as usize].as_dvec2()),
            None => [mesh.uvs[0].as_dvec2(); 3],
        };
        let us = uv.map(|p| face_bin(p.x));
        let vs = uv.map(|p| face_bin(p.y));
        let (umin, umax) = (*us.iter().min()?, *us.iter().max()?);
        let (vmin, vmax) = (*vs.iter().min()?, *vs.iter().max()?);
        if ub < umin || ub > umax || vb < vmin || vb > vmax {
            continue;
        }
        let [p1, p2, p3] = uv;
        let scale = (p2.x - p1.x) * (p3.y - p1.y) - (p3.x - p1.x) * (p2.y - p1.y);
        let b1 = ((p2.x - u) * (p3.y - v) - (p3.x - u) * (p2.y - v)) / scale;
        let b2 = ((p3.x - u) * (p1.y - v) - (p1.x - u) * (p3.y - v)) / scale;
        let b3 = ((p1.x - u) * (p2.y - v) - (p2.x - u) * (p1.y - v)) / scale;
        if b1 < 0.0 || b2 < 0.0 || b3 < 0.0 {
            continue;
        }
        let [a, b, c] = tri.vertices.map(|k| mesh.vertices[k as usize].as_dvec3());
        let origin = a * b1 + b * b2 + c * b3;
        let normal = if smooth {
            mesh.local_normal(i, origin)
        } else {
            tri.normal.as_dvec3()
        };
        return Some((origin, normal));
    }
    None
}

/// The angle of `(x0, y0)` at distance `rad` from the centre, as the fisheye and omnimax
/// projections measure it: `asin(y0/rad)`, mirrored for `x0 < 0`, 0 at the centre.
fn polar_angle(x0: f64, y0: f64, rad: f64) -> f64 {
    if rad == 0.0 {
        0.0
    } else if x0 < 0.0 {
        std::f64::consts::PI - (y0 / rad).asin()
    } else {
        (y0 / rad).asin()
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
        let r = c.ray(1.0, 1.0, 3.0, 3.0).unwrap();
        assert!(close(r.direction, DVec3::Z));
        // Top-left pixel of a 2x2 image: u = -0.25, v = +0.25.
        let r = c.ray(0.0, 0.0, 2.0, 2.0).unwrap();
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
