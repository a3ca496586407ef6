// Mirrors: reflection as a float, as a colour and with reflection_exponent, a mirror
// floor, a mirror that does not see a no_reflection ball, and two facing mirrors that
// run into the default max_trace_level (5).
#version 3.7;
global_settings { assumed_gamma 1.0 }
background { rgb <0.3, 0.45, 0.7> }
camera { location <0, 2.5, -7> look_at <0, 0.8, 0> right x*image_width/image_height }
light_source { <-6, 9, -6> color rgb 1 }
light_source { <5, 6, -4> color rgb <0.4, 0.35, 0.3> }
plane { y, 0
  pigment { checker rgb <0.9, 0.9, 0.85> rgb <0.15, 0.2, 0.25> }
  finish { reflection 0.25 }
}
sphere { <-1.6, 1, 0>, 1 pigment { rgb 0.05 } finish { reflection 0.85 phong 0.8 } }
sphere { <0.6, 0.7, -0.8>, 0.7
  pigment { rgb <0.3, 0.1, 0.05> }
  finish { reflection rgb <1, 0.6, 0.2> specular 0.5 }
}
sphere { <2.2, 0.8, 0.4>, 0.8
  pigment { rgb <0.1, 0.2, 0.4> }
  finish { reflection 0.6 reflection_exponent 0.5 diffuse 0.4 }
}
sphere { <-0.2, 0.35, -2.4>, 0.35 pigment { rgb <0.2, 0.9, 0.3> } no_reflection }
// Two parallel mirrors behind the scene: the corridor of images ends in black.
box { <-4, 0, 2.5>, <4, 3, 2.6> pigment { rgb 0.02 } finish { reflection 0.9 ambient 0 diffuse 0.1 } }
box { <-4, 0, -9.1>, <4, 3, -9> pigment { rgb 0.02 } finish { reflection 0.9 ambient 0 diffuse 0.1 } }
sphere { <1.2, 2.2, 1.2>, 0.3 pigment { rgb <1, 0.2, 0.2> } }
