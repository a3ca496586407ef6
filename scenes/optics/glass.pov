// Glass: a filtering sphere and a transmitting box with ior 1.5, a hollow sphere of
// ior 1.33, a glass cylinder standing on the floor, their filtered shadows.
#version 3.7;
global_settings { assumed_gamma 1.0 }
background { rgb <0.4, 0.55, 0.8> }
camera { location <0, 3, -7> look_at <0, 0.8, 0> right x*image_width/image_height }
light_source { <-4, 9, -6> color rgb 1 }
light_source { <6, 5, -2> color rgb <0.4, 0.4, 0.45> }
plane { y, 0 pigment { checker rgb <0.95, 0.95, 0.9> rgb <0.1, 0.25, 0.4> scale 0.7 } }
plane { z, 5 pigment { gradient x color_map { [0 rgb <1, 0.3, 0.2>] [0.5 rgb <0.2, 0.8, 0.3>] [1 rgb <1, 0.3, 0.2>] } scale 3 } }
sphere { <-2, 1, 0>, 1 pigment { rgbf <0.95, 1, 0.95, 0.9> }
  finish { phong 1 reflection 0.05 } interior { ior 1.5 } }
box { <-0.6, 0, -0.6>, <0.6, 1.6, 0.6> rotate y*30 translate <0.4, 0, 1>
  pigment { rgbt <0.9, 0.7, 1, 0.8> } finish { specular 0.5 } interior { ior 1.5 } }
sphere { <2, 0.9, -0.5>, 0.9 pigment { rgbf <1, 0.9, 0.6, 0.85> } interior { ior 1.33 } hollow }
cylinder { <0.3, 0.05, -2.2>, <0.3, 1.25, -2.2>, 0.35 pigment { rgbf <0.8, 1, 0.9, 0.95> }
  interior { ior 1.45 } }
