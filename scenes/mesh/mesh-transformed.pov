// Transformed meshes: a smooth mesh2 (normal_indices for the first faces only, the rest
// flat) scaled non-uniformly, rotated and translated, and a mesh { } of smooth triangles
// rotated about two axes. Legacy gamma (no #version).
background { rgb <0.1, 0.1, 0.15> }
camera { location <0, 2, -6> look_at <0, 0.5, 0> }
light_source { <-4, 6, -5> color rgb <1, 0.95, 0.9> }
light_source { <4, 2, -6> color rgb <0.3, 0.3, 0.5> shadowless }

// An octahedron with outward vertex normals on its upper half only.
#declare R = 1;
mesh2 {
  vertex_vectors { 6, <R,0,0>, <-R,0,0>, <0,R,0>, <0,-R,0>, <0,0,R>, <0,0,-R> }
  normal_vectors { 6, x, -x, y, -y, z, -z }
  face_indices {
    8,
    <0,2,4>, <4,2,1>, <1,2,5>, <5,2,0>,
    <0,4,3>, <4,1,3>, <1,5,3>, <5,0,3>
  }
  normal_indices { 4, <0,2,4>, <4,2,1>, <1,2,5>, <5,2,0> }
  texture { pigment { rgb <0.9, 0.6, 0.2> } finish { phong 0.7 phong_size 20 } }
  scale <1.2, 0.8, 1>
  rotate <20, 30, 0>
  translate <-1.4, 0.6, 0>
}

// A strip of smooth triangles bent like a roof.
mesh {
  smooth_triangle { <-1, 0, -1>, <-0.5, 1, 0>, <1, 0, -1>, <0.5, 1, 0>, <0, 1, 0>, <0, 1, 0.2> }
  smooth_triangle { <-1, 0, -1>, <-0.5, 1, 0>, <0, 1, 0>, <0, 1, 0.2>, <-1, 0, 1>, <-0.5, 1, 0> }
  smooth_triangle { <1, 0, -1>, <0.5, 1, 0>, <1, 0, 1>, <0.5, 1, 0>, <0, 1, 0>, <0, 1, 0.2> }
  smooth_triangle { <-1, 0, 1>, <-0.5, 1, 0>, <0, 1, 0>, <0, 1, 0.2>, <1, 0, 1>, <0.5, 1, 0> }
  inside_vector y
  pigment { color rgb <0.3, 0.7, 1> }
  finish { specular 0.6 roughness 0.02 }
  rotate <-25, -35, 0>
  scale 0.9
  translate <1.3, 0.4, 0>
}
