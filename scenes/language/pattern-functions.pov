// Pattern and pigment functions: function { pattern { … } } gives a pattern's value and
// function { pigment { … } } a colour, read through .red, .gray, … Here they shape
// isosurfaces (functions.inc's f_granite and f_agate among them) and colour spheres
// while the scene is read.
#version 3.7;
global_settings { assumed_gamma 1 }
#include "functions.inc"

camera { location <0, 8, -10> look_at <0, -0.2, 0.5> angle 48 }
light_source { <-8, 14, -10> color rgb 1 }
light_source { <9, 6, -6> color rgb 0.35 }
plane { y, -1.05 pigment { checker color rgb 0.85 color rgb 0.6 } }

#declare Waves = function { pattern { gradient x sine_wave frequency 3 rotate 40 * y } }
#declare Bumpy = function { pattern { bozo scale 0.3 turbulence 0.2 } }
#declare Veins = function { pigment { marble turbulence 0.6 scale 0.7
  color_map { [0 rgb <1, 0.9, 0.8>] [0.5 rgb <0.4, 0.2, 0.1>] [1 rgb <0.9, 0.5, 0.2>] } } }
#declare Tint = function { pigment { spotted scale 0.5
  color_map { [0 rgbft <0.2, 0.4, 0.9, 0, 0>] [1 rgbft <1, 0.8, 0.2, 0.3, 0.1>] } } }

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

#declare F1 = function { y + 0.2 - 0.5 * f_granite(x * 0.4, 0, z * 0.4) }
Show(F1, <1.2, 0.6, 1.2>, 5, <0.5, 0.7, 0.4>, <-3.6, -0.4, 2>)
#declare F2 = function { f_sphere(x, y, z, 0.85) - 0.2 * f_agate(x, y, z) }
Show(F2, 1, 5, <0.8, 0.4, 0.3>, <0, -0.1, 2>)
#declare F3 = function { y - 0.2 * Waves(x, y, z) }
Show(F3, <1.2, 0.3, 1.2>, 3, <0.3, 0.5, 0.9>, <3.6, -0.6, 2>)
#declare F4 = function { y - 0.5 * Veins(x, 0, z).gray }
Show(F4, <1.2, 0.6, 1.2>, 8, <0.9, 0.8, 0.6>, <-3.6, -0.4, -1>)
#declare F5 = function { f_rounded_box(x, y, z, 0.2, 0.8, 0.8, 0.8) - 0.15 * Bumpy(x, y, z) }
Show(F5, 1, 3, <0.6, 0.5, 0.8>, <0, -0.1, -1>)
#declare F6 = function { y - 0.3 * Tint(x, 0, z).red - 0.3 * Tint(x, 0, z).filter }
Show(F6, <1.2, 0.5, 1.2>, 4, <0.7, 0.6, 0.3>, <3.6, -0.5, -1>)

// Colours computed while the scene is read.
#for (I, 0, 6)
  #local C = Veins(I * 0.4, 0.1, 0.3);
  #local T = Tint(I * 0.3, 0, 0.2);
  sphere {
    <-4.5 + I * 1.5, -0.8, -3.2>, 0.25
    pigment { rgb <C.red, T.green, T.blue + 0.2 * Waves(I * 0.2, 0, 0)> }
  }
#end
