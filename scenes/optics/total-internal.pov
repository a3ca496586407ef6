// Total internal reflection: a diamond-like ball (ior 2.4), a thick glass slab seen at
// a grazing angle, and a prism-like wedge; light leaves only within the critical angle.
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 12 }
background { rgb <0.2, 0.25, 0.35> }
camera { location <0, 2, -6> look_at <0, 0.8, 0> right x*image_width/image_height }
light_source { <-3, 8, -5> color rgb 1 }
light_source { <5, 2, -3> color rgb <0.5, 0.5, 0.4> }
plane { y, 0 pigment { checker rgb <1, 0.9, 0.6> rgb <0.1, 0.1, 0.3> scale 0.5 } }
plane { z, 4 pigment { gradient y color_map { [0 rgb <0.9, 0.2, 0.1>] [1 rgb <0.1, 0.3, 0.9>] } scale 3 } }
sphere { <-1.8, 1, 0>, 1 pigment { rgbf <1, 1, 1, 0.97> } finish { phong 1 phong_size 200 } interior { ior 2.4 } }
box { <-1, 0, -0.25>, <1, 1.2, 0.25> rotate y*70 translate <0.6, 0, 0.5>
  pigment { rgbf <0.9, 1, 0.95, 0.95> } interior { ior 1.5 } }
intersection {
  box { <-0.8, 0, -0.8>, <0.8, 1.6, 0.8> }
  plane { <1, 1, 0>, 0.4 }
  translate <2.3, 0, -0.5>
  pigment { rgbf <1, 0.95, 0.9, 0.95> }
  interior { ior 1.9 }
}
