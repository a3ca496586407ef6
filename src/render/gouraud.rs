//! Gouraud shading, a povrs extension (POV-Ray has none): every mesh vertex is lit once
//! with the scene's lights, and a hit inside a triangle takes the barycentric blend of its
//! three vertex colours — the lecture's intensity interpolation, done on the ray hit
//! instead of along scanlines (the result is the same linear interpolation).
//!
//! The vertex normal is the mesh's own vertex normal when the vertex belongs to a smooth
//! triangle, else the normalised sum of the unit normals of the faces around it (the
//! lecture's definition). The vertex is lit as seen from the camera, with shadows.

use glam::{DVec3, Vec3};
use rayon::prelude::*;

use super::trace::Tracer;
use crate::scene::Shape;
use crate::scene::shape::Mesh;

/// Lit colours of one mesh's vertices.
#[derive(Debug, Clone, PartialEq)]
pub struct VertexColours {
    colours: Vec<Vec3>,
}

impl VertexColours {
    /// The colour at world point `p` of triangle `sub` of `shape`: `Σ wᵢ·Cᵢ` with the
    /// barycentric weights of `p` (exactly `Cᵢ` at vertex i, linear across the face).
    pub fn at(&self, shape: &Shape, sub: u32, p: DVec3) -> Vec3 {
        let Shape::Mesh(m) = shape else {
            return Vec3::ZERO;
        };
        let q = m.transform.as_ref().map_or(p, |t| t.inverse_point(p));
        let w = m.barycentric(sub as usize, q);
        let v = m.triangles[sub as usize].vertices;
        (0..3).fold(Vec3::ZERO, |acc, i| {
            acc + self.colours[v[i] as usize] * w[i] as f32
        })
    }

    /// The colour computed for vertex `i`.
    pub fn vertex(&self, i: usize) -> Vec3 {
        self.colours[i]
    }
}

/// Vertex colours of every mesh object of a scene (`None` for other objects).
#[derive(Debug, Clone, PartialEq)]
pub struct GouraudTable {
    per_object: Vec<Option<VertexColours>>,
}

/// Mesh-space normal of every vertex: a smooth triangle's vertex normal where there is
/// one, else the normalised sum of the adjacent face normals.
fn vertex_normals(m: &Mesh) -> Vec<DVec3> {
    let mut normals = m.vertex_normals_from_faces();
    let mut given = vec![false; normals.len()];
    for t in m.triangles.iter().filter(|t| t.smooth) {
        for (k, &v) in t.vertices.iter().enumerate() {
            if !given[v as usize] {
                normals[v as usize] = m.normals[t.normals[k] as usize].as_dvec3().normalize();
                given[v as usize] = true;
            }
        }
    }
    normals
}

impl GouraudTable {
    /// Lights every vertex of every mesh of the tracer's scene.
    pub fn build(tracer: &Tracer<'_>) -> GouraudTable {
        let scene = tracer.scene();
        let eye_point = scene.camera.location;
        let per_object = scene
            .objects
            .iter()
            .map(|object| {
                let Some(Shape::Mesh(m)) = object.shape() else {
                    return None;
                };
                // The texture of the first triangle using each vertex.
                let mut first_triangle = vec![u32::MAX; m.vertices.len()];
                for (i, t) in m.triangles.iter().enumerate().rev() {
                    for &v in &t.vertices {
                        first_triangle[v as usize] = i as u32;
                    }
                }
                let normals = vertex_normals(m);
                let colours = (0..m.vertices.len())
                    .into_par_iter()
                    .map(|i| {
                        if first_triangle[i] == u32::MAX {
                            return Vec3::ZERO;
                        }
                        let local = m.vertices[i].as_dvec3();
                        let (p, mut n) = match &m.transform {
                            Some(t) => (t.point(local), t.normal(normals[i]).normalize()),
                            None => (local, normals[i]),
                        };
                        let eye = (p - eye_point).normalize();
                        if n.dot(eye) > 0.0 {
                            n = -n;
                        }
                        let t = first_triangle[i] as usize;
                        let texture = object.texture_for(t as u32);
                        // A uv-mapped texture is evaluated at the vertex's own uv vector.
                        let q = if texture.uv_mapping {
                            let k = m.triangles[t]
                                .vertices
                                .iter()
                                .position(|&v| v as usize == i);
                            let uv = match (m.uv_indices.get(t), k) {
                                (Some(idx), Some(k)) => m.uvs[idx[k] as usize],
                                _ => m.uvs[0],
                            };
                            uv.as_dvec2().extend(0.0)
                        } else {
                            p
                        };
                        tracer.illuminate(p, q, n, eye, texture, 1.0, false)
                    })
                    .collect();
                Some(VertexColours { colours })
            })
            .collect();
        GouraudTable { per_object }
    }

    /// The vertex colours of object `index`, if it is a mesh.
    pub fn colours(&self, index: usize) -> Option<&VertexColours> {
        self.per_object.get(index).and_then(|c| c.as_ref())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::RenderOptions;

    fn scene() -> crate::scene::Scene {
        let src = "camera { location <0.3, 0.3, -3> look_at <0.3, 0.3, 0> }\n\
                   light_source { <-2, 3, -4> color rgb 1 }\n\
                   mesh2 { vertex_vectors { 3, <0,0,0>, <1,0,0.3>, <0,1,-0.2> }\n\
                           face_indices { 1, <0,1,2> }\n\
                           pigment { rgb <0.8, 0.5, 0.2> } finish { phong 0.5 } }";
        crate::load_source("g.pov", src, &RenderOptions::default())
            .unwrap()
            .scene
    }

    #[test]
    fn exact_at_vertices_and_linear_inside() {
        let scene = scene();
        let tracer = Tracer::new(&scene).with_gouraud();
        let table = GouraudTable::build(&tracer);
        let colours = table.colours(0).unwrap();
        let Some(Shape::Mesh(m)) = scene.objects[0].shape() else {
            panic!()
        };
        let corners = m.corners(0);
        let v = m.triangles[0].vertices;
        for k in 0..3 {
            let at = colours.at(scene.objects[0].shape().unwrap(), 0, corners[k]);
            let want = colours.vertex(v[k] as usize);
            assert!(
                (at - want).abs().max_element() < 1e-6,
                "vertex {k}: {at} vs {want}"
            );
        }
        // The centroid takes the mean; a point on an edge the mix of its two ends.
        let centroid = (corners[0] + corners[1] + corners[2]) / 3.0;
        let mean = (0..3).fold(Vec3::ZERO, |a, k| a + colours.vertex(v[k] as usize)) / 3.0;
        assert!(
            (colours.at(scene.objects[0].shape().unwrap(), 0, centroid) - mean)
                .abs()
                .max_element()
                < 1e-6
        );
        let mid = corners[0] * 0.25 + corners[1] * 0.75;
        let mix = colours.vertex(v[0] as usize) * 0.25 + colours.vertex(v[1] as usize) * 0.75;
        assert!(
            (colours.at(scene.objects[0].shape().unwrap(), 0, mid) - mix)
                .abs()
                .max_element()
                < 1e-6
        );
        // The three vertices are lit differently (so the test means something).
        assert_ne!(colours.vertex(0), colours.vertex(1));
    }

    #[test]
    fn vertex_colour_is_the_lighting_at_the_vertex() {
        let scene = scene();
        let tracer = Tracer::new(&scene);
        let table = GouraudTable::build(&tracer);
        let Some(Shape::Mesh(m)) = scene.objects[0].shape() else {
            panic!()
        };
        // A single triangle: the vertex normal is the face normal.
        let p = m.vertices[0].as_dvec3();
        let eye = (p - scene.camera.location).normalize();
        let mut n = m.triangles[0].normal.as_dvec3();
        if n.dot(eye) > 0.0 {
            n = -n;
        }
        let direct = tracer.illuminate(p, p, n, eye, &scene.objects[0].texture, 1.0, false);
        assert_eq!(table.colours(0).unwrap().vertex(0), direct);
    }
}
