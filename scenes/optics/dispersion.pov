// Dispersion: a glass prism and a ball that split white light into dispersion_samples
// bands, each bent by its own index (the default 7 bands and 20), a dispersing ball in a
// dispersing box (the bands of the first stay single bands in the second), and a
// reflection seen through one.
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 10 }
background { rgb 0.05 }
camera { location <0, 2.2, -6> look_at <0, 0.9, 0> right x*image_width/image_height }
light_source { <-4, 8, -5> color rgb 1 }
plane { y, 0 pigment { checker rgb 1 rgb 0.1 scale 0.4 } }
plane { z, 3 pigment { gradient x color_map { [0 rgb 1] [0.05 rgb 1] [0.05 rgb 0] [1 rgb 0] } scale 0.6 } }
prism { linear_sweep linear_spline 0, 1.6, 4, <-0.7, -0.4>, <0.7, -0.4>, <0, 0.8>, <-0.7, -0.4>
  rotate -x*90 translate <-2.2, 0.4, 0>
  pigment { rgbf <1, 1, 1, 1> } interior { ior 1.5 dispersion 1.15 } }
sphere { <0, 1, 0>, 0.9 pigment { rgbf <1, 1, 1, 0.97> }
  interior { ior 1.6 dispersion 1.08 dispersion_samples 20 } }
box { <1.4, 0, -0.8>, <3, 1.6, 0.8> pigment { rgbf <1, 1, 1, 0.95> } interior { ior 1.3 dispersion 1.05 } }
sphere { <2.2, 0.8, 0>, 0.5 pigment { rgbf <1, 1, 1, 0.95> } finish { reflection 0.2 }
  interior { ior 1.7 dispersion 1.1 dispersion_samples 3 } }
