// POV-Ray's internal functions (functions.inc) as isosurfaces: a grid of shapes, each
// the zero set of one of them (or of a combination, for the noise fractals), plus a few
// values computed while the scene is read.
#version 3.7;
global_settings { assumed_gamma 1 }
#include "functions.inc"

camera { location <0, 11, -10.5> look_at <0, -0.3, 0.6> angle 50 }
light_source { <-8, 14, -10> color rgb 1 }
light_source { <9, 6, -6> color rgb 0.35 }
plane { y, -1.05 pigment { checker color rgb 0.85 color rgb 0.6 } }

#macro Show(F, Box, Grad, Col, Pos)
  isosurface {
    function { F(x, y, z) }
    contained_by { box { -Box, Box } }
    max_gradient Grad
    accuracy 0.001
    pigment { color rgb Col }
    finish { phong 0.4 }
    translate Pos
  }
#end

// Row at the back.
#declare F1 = function { f_helix1(x, y, z, 2, 4, 0.14, 0.55, 1, 1, 0) }
Show(F1, <0.8, 0.9, 0.8>, 3, <0.9, 0.3, 0.2>, <-4.8, 0, 3.2>)
#declare F2 = function { f_rounded_box(x, y, z, 0.25, 0.8, 0.6, 0.7) }
Show(F2, <0.9, 0.7, 0.8>, 1.2, <0.2, 0.7, 0.3>, <-2.4, -0.4, 3.2>)
#declare F3 = function { -f_superellipsoid(x / 0.8, y / 0.8, z / 0.8, 0.25, 0.7) }
Show(F3, 0.85, 4, <0.2, 0.4, 0.9>, <0, -0.2, 3.2>)
#declare F4 = function { f_spiral(x, y, z, 0.3, 0.1, 0.95, 0, 0, 1) }
Show(F4, <1, 0.3, 1>, 2, <0.9, 0.8, 0.2>, <2.4, -0.5, 3.2>)
#declare F5 = function { f_polytubes(x, y, z, 5, 0.45, 0.1, 0, 0, -0.05) - 0.12 }
Show(F5, <0.85, 0.9, 0.85>, 2, <0.7, 0.3, 0.8>, <4.8, 0, 3.2>)

// Middle row.
#declare F6 = function { f_torus2(x, y, z, -1, 0.6, 0.22) }
Show(F6, <0.9, 0.3, 0.9>, 6, <0.9, 0.5, 0.1>, <-4.8, -0.5, 0.8>)
#declare F7 = function { f_mesh1(x, y, z, 0.25, 0.25, 1, 0.08, 1) - 0.06 }
Show(F7, <0.9, 0.2, 0.9>, 2, <0.3, 0.8, 0.8>, <-2.4, -0.6, 0.8>)
#declare F8 = function { f_heart(x / 0.8, y / 0.8, z / 0.8, -1) }
Show(F8, 0.95, 30, <0.9, 0.1, 0.2>, <0, -0.1, 0.8>)
#declare F9 = function { f_comma(x, y, z, 1.4) }
Show(F9, <0.9, 0.3, 0.9>, 2, <0.6, 0.6, 0.9>, <2.4, -0.6, 0.8>)
#declare F10 = function { f_quantum(x * 5, y * 5, z * 5, 0) }
Show(F10, 0.95, 40, <0.8, 0.7, 0.5>, <4.8, 0, 0.8>)

// Front row: noise fractals and hexagons as height fields, and two more surfaces.
#declare F11 = function { y + 0.3 - 0.35 * f_ridged_mf(x * 1.5, 0, z * 1.5, 0.7, 2.1, 5, 1, 2, 2) }
Show(F11, <0.9, 0.6, 0.9>, 6, <0.5, 0.7, 0.4>, <-4.8, -0.4, -1.6>)
#declare F12 = function { y - 0.25 * f_hetero_mf(x * 2, 0, z * 2, 0.5, 2, 4.5, 0.3, 1, 2) }
Show(F12, <0.9, 0.6, 0.9>, 6, <0.7, 0.5, 0.3>, <-2.4, -0.4, -1.6>)
#declare F13 = function { y - 0.15 * f_hex_x(x * 4, z * 4, 0, 0) - 0.1 * f_hex_y(x * 4, z * 4, 0, 0) }
Show(F13, <0.9, 0.3, 0.9>, 2, <0.8, 0.8, 0.8>, <0, -0.7, -1.6>)
#declare F14 = function { f_blob2(x, y, z, 0.9, 2, 1, 0.5) }
Show(F14, <1, 0.7, 0.7>, 4, <0.4, 0.5, 0.9>, <2.4, -0.2, -1.6>)
#declare F15 = function { y - 0.4 * f_ridge(x * 2, 0, z * 2, 2, 4.5, 0.5, 0.6, 0.3, 3) }
Show(F15, <0.9, 0.5, 0.9>, 6, <0.6, 0.4, 0.6>, <4.8, -0.5, -1.6>)

// Values used while the scene is read: sphere sizes from f_witch_of_agnesi,
// f_noise_generator and f_ph.
#for (I, 0, 6)
  #local R = 0.15 + 0.1 * f_noise_generator(I * 0.7, 0.3, 0.2, 1 + mod(I, 3));
  sphere {
    <-4.5 + I * 1.5, -1.05 + R, -3.3>, R
    pigment { color rgb <0.5 + 0.05 * f_witch_of_agnesi(I * 0.3, 0.5, 0, 1, 0.04), f_ph(1, I * 0.3 - 1, 0) / pi, 0.4> }
  }
#end
