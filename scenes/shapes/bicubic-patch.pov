// Bicubic patches: a wave subdivided for each ray (type 0) and once (type 1), a dome
// with a flatness limit, a folded sheet with more steps along u than v, one patch given
// with the old bare numbers, and a uv-mapped checker on a patch with its own uv_vectors.
#version 3.7;
global_settings { assumed_gamma 1 }

camera {
  location <0, 5.5, -9>
  look_at <0, 0.4, 0>
  right x*image_width/image_height
}
light_source { <-6, 9, -7> color rgb <1, 0.95, 0.9> }
light_source { <5, 5, -6> color rgb <0.35, 0.4, 0.5> }

plane { y, -1 pigment { checker color rgb 0.8 color rgb 0.45 } finish { diffuse 0.8 ambient 0.1 } }

#declare F = finish { ambient 0.12 diffuse 0.75 phong 0.6 phong_size 40 };

#declare Wave = bicubic_patch { type 0 flatness 0.01 u_steps 4 v_steps 4
  <0, 0, 0>, <1, 1, 0>, <2, -1, 0>, <3, 0, 0>,
  <0, 0.5, 1>, <1, 1.5, 1>, <2, -0.5, 1>, <3, 0.5, 1>,
  <0, -0.5, 2>, <1, 0.5, 2>, <2, -1.5, 2>, <3, -0.5, 2>,
  <0, 0, 3>, <1, 1, 3>, <2, -1, 3>, <3, 0, 3>
}
object { Wave pigment { color rgb <0.9, 0.3, 0.2> } finish { F }
  scale 0.6 rotate <0, 20, 0> translate <-3.3, 0.2, -1> }
// The same wave subdivided once, seen from below.
bicubic_patch { type 1 flatness 0.01 u_steps 3 v_steps 3
  <0, 0, 0>, <1, 1, 0>, <2, -1, 0>, <3, 0, 0>,
  <0, 0.5, 1>, <1, 1.5, 1>, <2, -0.5, 1>, <3, 0.5, 1>,
  <0, -0.5, 2>, <1, 0.5, 2>, <2, -1.5, 2>, <3, -0.5, 2>,
  <0, 0, 3>, <1, 1, 3>, <2, -1, 3>, <3, 0, 3>
  pigment { color rgb <0.2, 0.6, 0.9> } finish { F }
  scale <0.6, -0.5, 0.6> rotate <0, -25, 10> translate <-1.2, 0.9, -0.8> }
// A dome: a coarse flatness limit keeps the facets visible in the shading's outline.
bicubic_patch { type 1 flatness 0.1 u_steps 3 v_steps 3
  <-1, 0, -1>, <-0.33, 0, -1.2>, <0.33, 0, -1.2>, <1, 0, -1>,
  <-1.2, 0, -0.33>, <-0.4, 2, -0.4>, <0.4, 2, -0.4>, <1.2, 0, -0.33>,
  <-1.2, 0, 0.33>, <-0.4, 2, 0.4>, <0.4, 2, 0.4>, <1.2, 0, 0.33>,
  <-1, 0, 1>, <-0.33, 0, 1.2>, <0.33, 0, 1.2>, <1, 0, 1>
  pigment { color rgb <0.9, 0.8, 0.2> } finish { F }
  rotate <0, 30, 0> translate <1.3, -0.95, -1.2> }
// A folded sheet, standing up, more steps along u than along v.
bicubic_patch { type 1 u_steps 4 v_steps 1
  <0, 0, 0>, <0, 1, 0.3>, <0, 2, -0.3>, <0, 3, 0>,
  <1, 0, 1.5>, <1, 1, 1.8>, <1, 2, 1.2>, <1, 3, 1.5>,
  <2, 0, -1.5>, <2, 1, -1.2>, <2, 2, -1.8>, <2, 3, -1.5>,
  <3, 0, 0>, <3, 1, 0.3>, <3, 2, -0.3>, <3, 3, 0>
  pigment { color rgb <0.3, 0.8, 0.4> } finish { F specular 0.4 }
  scale 0.7 rotate <0, -10, 0> translate <2.3, -1, 1.5> }
// The old form: type, u_steps and v_steps as bare numbers.
bicubic_patch { 1 3 3,
  <0, 0, 0>, <1, 0, 0>, <2, 0, 0>, <3, 0, 0>,
  <0, 0, 1>, <1, 2, 1>, <2, 2, 1>, <3, 0, 1>,
  <0, 0, 2>, <1, 2, 2>, <2, 2, 2>, <3, 0, 2>,
  <0, 0, 3>, <1, 0, 3>, <2, 0, 3>, <3, 0, 3>
  pigment { color rgb <0.8, 0.4, 0.9> } finish { F }
  scale 0.6 rotate <-20, 0, 0> translate <-3.5, 0, 2.5> }
// uv_vectors with a uv-mapped checker.
bicubic_patch { type 1 flatness 0.001 u_steps 4 v_steps 4
  uv_vectors <0, 0>, <4, 0>, <4, 4>, <0, 4>
  <0, 0, 0>, <1, 0.5, 0>, <2, 0.5, 0>, <3, 0, 0>,
  <0, 1, 1>, <1, 2, 1>, <2, 2, 1>, <3, 1, 1>,
  <0, 1, 2>, <1, 2, 2>, <2, 2, 2>, <3, 1, 2>,
  <0, 0, 3>, <1, 0.5, 3>, <2, 0.5, 3>, <3, 0, 3>
  texture { uv_mapping pigment { checker color rgb <0.95, 0.6, 0.3> color rgb 0.2 } finish { F } }
  scale 0.7 rotate <-35, 15, 0> translate <-0.8, -0.6, 2.2> }
