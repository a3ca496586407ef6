// max_trace_level and adc_bailout: two facing mirrors and a tinted mirror ball between
// them, with a low trace level and a high bailout, so both cut the reflections off.
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 3 adc_bailout 0.05 }
background { rgb <0.6, 0.7, 0.9> }
camera { location <1.5, 1.8, -3.5> look_at <0, 1, 3> right x*image_width/image_height }
light_source { <0, 5, 0> color rgb 1 }
plane { y, 0 pigment { checker rgb 1 rgb <0.2, 0.3, 0.2> } finish { reflection 0.3 } }
plane { z, 4 pigment { rgb <0.1, 0.1, 0.12> } finish { reflection 0.95 } }
plane { -z, 4 pigment { rgb <0.1, 0.1, 0.12> } finish { reflection 0.95 } }
sphere { <0, 1, 1>, 0.8 pigment { rgb <0.2, 0.05, 0.05> } finish { reflection rgb <0.9, 0.5, 0.3> phong 1 } }
sphere { <-1.5, 0.5, 2>, 0.5 pigment { rgb <0.2, 0.8, 0.3> } finish { reflection 0.04 } }
