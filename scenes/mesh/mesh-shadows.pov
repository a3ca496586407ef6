// A mesh casting shadows on spheres and receiving theirs: a faceted pyramid (mesh2 with
// a texture_list and per-face texture indices) standing on a floor made of two large
// triangles, between spheres, under two lights.
#version 3.7;
global_settings { assumed_gamma 1.0 }
background { rgb <0.6, 0.7, 0.85> }
camera { location <2, 4, -7> look_at <0, 0.8, 0> right x*image_width/image_height }
light_source { <-6, 9, -5> color rgb 1 }
light_source { <5, 6, -2> color rgb <0.4, 0.35, 0.3> }

// Floor: a square mesh of two triangles.
mesh {
  triangle { <-6, 0, -6>, <6, 0, -6>, <6, 0, 6> }
  triangle { <-6, 0, -6>, <6, 0, 6>, <-6, 0, 6> }
  texture { pigment { rgb <0.85, 0.82, 0.75> } finish { diffuse 0.8 } }
}

// A four-sided pyramid: one texture per face pair.
mesh2 {
  vertex_vectors { 5, <-1, 0, -1>, <1, 0, -1>, <1, 0, 1>, <-1, 0, 1>, <0, 2, 0> }
  texture_list {
    2,
    texture { pigment { rgb <0.9, 0.3, 0.2> } finish { phong 0.8 phong_size 60 } }
    texture { pigment { rgb <0.2, 0.5, 0.9> } finish { specular 0.5 roughness 0.05 } }
  }
  face_indices {
    6,
    <0, 1, 4>, 0,
    <1, 2, 4>, 1,
    <2, 3, 4>, 0,
    <3, 0, 4>, 1,
    <0, 1, 2>,
    <0, 2, 3>
  }
  pigment { rgb 0.5 }
  rotate <0, 20, 0>
}

sphere { <-2, 0.6, 0.5>, 0.6 pigment { rgb <0.3, 0.9, 0.4> } finish { phong 0.5 } }
sphere { <1.8, 0.4, -1.2>, 0.4 pigment { rgb <1, 0.9, 0.3> } }
sphere { <0.3, 2.6, 0.2>, 0.3 pigment { rgb 1 } }
