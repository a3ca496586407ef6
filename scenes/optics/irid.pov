// Iridescence: irid with a film thickness and turbulence on lit and reflected light, on
// a pale diffuse ball and on glass, with the global irid_wavelength changed.
#version 3.7;
global_settings { assumed_gamma 1.0 irid_wavelength <0.6, 0.45, 0.3> }
background { rgb <0.25, 0.3, 0.4> }
camera { location <0, 1.6, -5> look_at <0, 0.9, 0> right x*image_width/image_height }
light_source { <-3, 6, -4> color rgb 1 }
light_source { <4, 3, -2> color rgb 0.5 }
plane { y, 0 pigment { checker rgb 1 rgb 0.3 } }
sphere { <-1.6, 1, 0>, 0.9 pigment { rgb <0.3, 0.3, 0.5> }
  finish { irid { 0.35 thickness 0.4 turbulence 0.5 } phong 0.8 reflection 0.3 } }
sphere { <0.4, 1, 0.3>, 0.9 pigment { rgb <0.9, 0.85, 0.8> } finish { irid { 0.5 thickness 1.5 } diffuse 0.7 } }
sphere { <1.9, 0.6, -1>, 0.6 pigment { rgbf <1, 1, 1, 0.9> }
  finish { irid { 0.4 thickness 0.7 } reflection { 0.1, 0.6 } } interior { ior 1.5 } }
