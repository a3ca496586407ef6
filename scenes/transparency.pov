// Transparency without refraction: a filtering (rgbf) and a transmitting (rgbt)
// sphere over a floor, their tinted shadows, an rgbft ball behind them and a
// no_shadow ball in front. In 3.7 mode the surface colour is scaled by 1 - f - t
// and the rest of the light passes straight through (no interior, so ior 1).
#version 3.7;
global_settings { assumed_gamma 1.0 }
background { rgb <0.2, 0.3, 0.5> }
camera { location <0, 2, -6> look_at <0, 0.5, 0> right x*image_width/image_height }
light_source { <-5, 8, -5> color rgb 1 }
light_source { <4, 5, -3> color rgb <0.5, 0.4, 0.3> }
sphere { <0, -1000, 0>, 1000 pigment { rgb <0.9, 0.85, 0.8> } }
sphere { <-1.2, 1, 0>, 1 pigment { rgbf <1, 0.3, 0.2, 0.7> } finish { phong 1 } }
sphere { <1.2, 1, 0>, 1 pigment { rgbt <0.2, 0.6, 1, 0.5> } finish { specular 0.6 } }
sphere { <0, 0.5, 1.8>, 0.5 pigment { rgbft <1, 1, 0.2, 0.3, 0.3> } }
sphere { <0, 0.4, -1.5>, 0.4 pigment { rgb <0.2, 0.9, 0.3> } no_shadow }
