// Fading through interiors: fade_distance with fade_power 1 and 2 and the exponential
// form (1001), fade_colour, the old refraction amount, and a floor under a block of
// water whose light fades on the way down (the shadow rays start inside the water).
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 8 }
background { rgb <0.55, 0.65, 0.85> }
camera { location <0, 3.2, -7> look_at <0, 0.7, 0> right x*image_width/image_height }
light_source { <-3, 10, -6> color rgb 1 }
plane { y, -0.01 pigment { checker rgb 0.95 rgb <0.2, 0.3, 0.2> scale 0.6 } }
box { <-4, -0.5, 1>, <4, 0.6, 4> pigment { rgbf <1, 1, 1, 1> }
  interior { ior 1.33 fade_distance 0.4 fade_power 2 fade_colour rgb <0.05, 0.4, 0.5> } }
sphere { <-2.2, 1, -0.8>, 0.9 pigment { rgbf <1, 1, 1, 0.98> }
  interior { ior 1.5 fade_distance 0.8 fade_power 1 fade_color rgb <0.8, 0.2, 0.1> } }
sphere { <0, 1, -1.2>, 0.9 pigment { rgbf <1, 1, 1, 0.98> }
  interior { ior 1.2 fade_distance 1 fade_power 1001 fade_colour rgb <0.3, 0.6, 1> } }
sphere { <2.2, 1, -0.8>, 0.9 pigment { rgbt <1, 0.9, 0.8, 0.9> }
  interior { refraction 0.6 fade_distance 2 fade_power 3 fade_colour <0.9, 0.9, 0.2> } }
