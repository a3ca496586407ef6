// Meshes seen edge-on: a flat grid of triangles whose plane contains the camera (it
// vanishes to a line), tilted copies a fraction of a degree away from it, and a thin
// fin, so that grazing rays, parallel rays and shared edges are all exercised.
#version 3.7;
global_settings { assumed_gamma 1.0 }
background { rgb <0.2, 0.2, 0.25> }
camera { location <0, 0, -4> look_at <0, 0, 0> right x*image_width/image_height }
light_source { <2, 5, -4> color rgb 1 }
light_source { <-3, -2, -3> color rgb <0.3, 0.4, 0.5> }

#declare Grid = 0.5;
// A 4x4 grid of quads in the plane y = 0 (the camera's own height).
mesh {
  triangle { <-1,0,0>, <0,0,0>, <0,0,1> } triangle { <-1,0,0>, <0,0,1>, <-1,0,1> }
  triangle { <0,0,0>, <1,0,0>, <1,0,1> } triangle { <0,0,0>, <1,0,1>, <0,0,1> }
  triangle { <-1,0,1>, <0,0,1>, <0,0,2> } triangle { <-1,0,1>, <0,0,2>, <-1,0,2> }
  triangle { <0,0,1>, <1,0,1>, <1,0,2> } triangle { <0,0,1>, <1,0,2>, <0,0,2> }
  pigment { rgb <0.9, 0.8, 0.3> }
  scale <1.5, 1, 1>
}
// Slightly tilted copies above and below: seen at grazing angles.
mesh {
  triangle { <-1,0,0>, <1,0,0>, <1,0,2> } triangle { <-1,0,0>, <1,0,2>, <-1,0,2> }
  pigment { rgb <0.3, 0.8, 0.9> } finish { phong 0.5 }
  rotate <-3, 0, 0> translate <0, 0.6, 0>
}
mesh {
  triangle { <-1,0,0>, <1,0,0>, <1,0,2> } triangle { <-1,0,0>, <1,0,2>, <-1,0,2> }
  pigment { rgb <0.9, 0.4, 0.6> } finish { specular 0.5 }
  rotate <0.5, 0, 0> translate <0, -0.5, 0>
}
// A vertical fin seen exactly edge-on from the camera.
mesh2 {
  vertex_vectors { 4, <0,-1,0>, <0,1,0>, <0,1,2>, <0,-1,2> }
  face_indices { 2, <0,1,2>, <0,2,3> }
  pigment { rgb 1 }
  translate <0.0, 0, 0>
}
