// Nested interiors: a water ball inside a glass ball, a glass ball inside a water box,
// an air bubble (ior 1) in glass, overlapping glass spheres, and a glass union whose
// parts share one interior.
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 10 }
background { rgb <0.5, 0.6, 0.8> }
camera { location <0, 3.5, -8> look_at <0, 1, 0> right x*image_width/image_height }
light_source { <-5, 10, -8> color rgb 1 }
plane { y, 0 pigment { checker rgb 0.9 rgb <0.5, 0.1, 0.1> } }
plane { z, 6 pigment { hexagon rgb <0.9, 0.8, 0.2> rgb <0.2, 0.5, 0.8> rgb 0.9 scale 0.6 rotate x*90 } }
sphere { <-2.5, 1.2, 0>, 1.2 pigment { rgbf <1, 1, 1, 0.95> } interior { ior 1.5 } }
sphere { <-2.5, 1.2, 0>, 0.6 pigment { rgbf <0.7, 0.9, 1, 0.95> } interior { ior 1.33 } }
box { <-0.9, 0, -0.9>, <0.9, 1.8, 0.9> pigment { rgbf <0.8, 0.95, 1, 0.9> } interior { ior 1.33 } }
sphere { <0, 0.9, 0>, 0.6 pigment { rgbf <1, 0.8, 0.8, 0.9> } interior { ior 1.6 } }
sphere { <2.5, 1, 0>, 1 pigment { rgbf <1, 1, 0.9, 0.95> } interior { ior 1.5 } }
sphere { <2.5, 1.2, -0.3>, 0.4 pigment { rgbt <1, 1, 1, 1> } }
sphere { <1.2, 0.5, -2.5>, 0.5 pigment { rgbf <0.9, 1, 0.9, 0.9> } interior { ior 1.5 } }
sphere { <1.6, 0.5, -2.5>, 0.5 pigment { rgbf <0.9, 0.9, 1, 0.9> } interior { ior 1.3 } }
union {
  sphere { <-1, 0.45, -2.6>, 0.45 }
  sphere { <-0.4, 0.45, -2.6>, 0.45 }
  pigment { rgbf <1, 0.95, 0.8, 0.9> }
  interior { ior 1.45 }
}
