// Prisms with every spline kind and both sweeps: a linear star (closed for it), a
// quadratic blob, a cubic open shell, a Bezier heart with a hole, a conic pyramid and a
// conic cubic cone, transformed, and inside a difference and an intersection. The open
// shell uses the Sturm solver.
#version 3.7;
global_settings { assumed_gamma 1 }

camera {
  location <0, 4, -8>
  look_at <0, 0.6, 0>
  right x*image_width/image_height
}
light_source { <-5, 10, -7> color rgb 1 }
light_source { <6, 4, -6> color rgb <0.3, 0.35, 0.4> }

plane { y, 0 pigment { checker color rgb 0.85 color rgb 0.5 scale 0.8 } finish { diffuse 0.8 ambient 0.1 } }

#declare F = finish { ambient 0.12 diffuse 0.75 phong 0.5 phong_size 30 };

prism { linear_spline 0, 0.6, 10,
  <0, 1>, <0.25, 0.35>, <0.95, 0.3>, <0.4, -0.1>, <0.6, -0.8>, <0, -0.35>, <-0.6, -0.8>, <-0.4, -0.1>, <-0.95, 0.3>, <-0.25, 0.35>
  pigment { color rgb <0.9, 0.3, 0.25> } finish { F } rotate <0, 15, 0> translate <-2.6, 0, 0.8> }
prism { quadratic_spline 0, 1.0, 7,
  <-0.8, 0.2>, <0, 0.9>, <0.8, 0.3>, <0.3, -0.7>, <-0.6, -0.4>, <0, 0.9>, <0.8, 0.3>
  pigment { color rgb <0.3, 0.6, 0.9> } finish { F } translate <-0.4, 0, 1.9> }
prism { cubic_spline 0, 1.2, 8,
  <0.9, 0.2>, <0, 0.8>, <-0.8, 0>, <-0.2, -0.6>, <0.6, -0.5>, <0, 0.8>, <-0.8, 0>, <-0.2, -0.6> open sturm
  pigment { color rgb <0.3, 0.8, 0.4> } finish { F } scale <1.1, 1, 0.8> rotate <-25, 30, 10> translate <1.4, 0.4, 1.6> }
prism { bezier_spline -0.3, 0.3, 16,
  <0, -0.9>, <0.5, -0.4>, <1.1, 0.2>, <0.9, 0.7>,
  <0.9, 0.7>, <0.7, 1.1>, <0.2, 1.0>, <0, 0.6>,
  <0, 0.6>, <-0.2, 1.0>, <-0.7, 1.1>, <-0.9, 0.7>,
  <-0.9, 0.7>, <-1.1, 0.2>, <-0.5, -0.4>, <0, -0.9>
  pigment { color rgb <0.9, 0.4, 0.6> } finish { F } rotate <-70, 0, 0> scale 0.8 translate <2.8, 0.9, 0> }
prism { conic_sweep linear_spline 0, 1, 5, <1, 1>, <-1, 1>, <-1, -1>, <1, -1>, <1, 1>
  pigment { color rgb <0.9, 0.75, 0.3> } finish { F } rotate <180, 0, 0> translate <0, 1, 0> scale <0.6, 1.2, 0.6> translate <0.2, 0, -0.3> }
prism { conic_sweep cubic_spline 0.3, 1, 8,
  <1, 0>, <0, 1>, <-1, 0>, <0, -1>, <1, 0>, <0, 1>, <-1, 0>, <0, -1>
  pigment { color rgb <0.6, 0.5, 0.9> } finish { F } rotate <0, 0, 180> translate <0, 1.0, 0> scale 0.8 translate <-2.2, 0, -1.6> }
difference {
  prism { linear_spline -0.5, 0.5, 5, <-1, -1>, <1, -1>, <1, 1>, <-1, 1>, <-1, -1> }
  box { <0, 0, -2>, <2, 2, 0> }
  pigment { color rgb <0.95, 0.6, 0.3> } finish { F }
  rotate <0, 30, 0> scale 0.6 translate <-0.9, 0.5, -2.2>
}
intersection {
  prism { quadratic_spline 0, 1, 6, <0, -1>, <1, 0>, <0, 1>, <-1, 0>, <0, -1>, <1, 0> }
  plane { <1, 1, -1>, 0.4 }
  pigment { color rgb <0.5, 0.9, 0.8> } finish { F }
  scale 0.7 translate <1.6, 0, -1.8>
}
