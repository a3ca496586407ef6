// Image maps and patterns on meshes. Left: a mesh2 quad with uv_vectors and a uv_mapping
// texture (the world map, planar), rotated: the texture follows the surface. Middle: a
// mesh { } of triangles with uv_vectors and a uv_mapping gradient. Right: an
// octahedron mapped spherically (map_type 1) in space, no uv_mapping: the map stays in
// place while the mesh turns under it.
#version 3.7;
global_settings { assumed_gamma 1.0 }
background { rgb <0.9, 0.9, 0.92> }
camera { location <0, 0, -5> look_at <0, 0, 0> right x*image_width/image_height }
light_source { <-3, 4, -6> color rgb 1 }
light_source { <3, 1, -5> color rgb 0.3 }

mesh2 {
  vertex_vectors { 4, <-1,-0.5,0>, <1,-0.5,0>, <1,0.5,0>, <-1,0.5,0> }
  uv_vectors { 4, <0,0>, <1,0>, <1,1>, <0,1> }
  face_indices { 2, <0,1,2>, <0,2,3> }
  texture {
    uv_mapping
    pigment { image_map { gif "planisphere.gif" interpolate 2 } }
    finish { ambient 0.3 diffuse 0.7 }
  }
  scale 0.9
  rotate <-30, 25, 10>
  translate <-2.1, 0.3, 0>
}

mesh {
  triangle { <-0.8,-0.8,0>, <0.8,-0.8,0>, <0.8,0.8,0> uv_vectors <0,0>, <1,0>, <1,1> }
  triangle { <-0.8,-0.8,0>, <0.8,0.8,0>, <-0.8,0.8,0> uv_vectors <0,0>, <1,1>, <0,1> }
  pigment {
    uv_mapping
    gradient x color_map { [0 rgb <0.9, 0.2, 0.1>] [0.5 rgb <1, 0.9, 0.2>] [1 rgb <0.1, 0.3, 0.9>] }
    scale 0.25
  }
  rotate <0, 0, 20>
}

mesh2 {
  vertex_vectors { 6, <1,0,0>, <-1,0,0>, <0,1,0>, <0,-1,0>, <0,0,1>, <0,0,-1> }
  face_indices {
    8,
    <0,2,4>, <4,2,1>, <1,2,5>, <5,2,0>,
    <0,4,3>, <4,1,3>, <1,5,3>, <5,0,3>
  }
  pigment { image_map { gif "planisphere.gif" map_type 1 } }
  finish { phong 0.4 }
  rotate <15, 35, 0>
  translate <2.1, 0, 0>
}
