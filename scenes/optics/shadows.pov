// Shadows through transparent objects: filtering and transmitting glass, a glass ball
// whose interior texture filters the light leaving it, fake caustics, a fading ball
// (the shadow ray fades inside it), and a floor under water lit through the water.
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 8 }
background { rgb <0.5, 0.6, 0.8> }
camera { location <0, 4, -6.5> look_at <0, 0.5, 0> right x*image_width/image_height }
light_source { <-2, 9, -3> color rgb 1 }
light_source { <4, 6, 2> color rgb <0.4, 0.4, 0.3> }
plane { y, 0 pigment { checker rgb 0.95 rgb <0.6, 0.65, 0.7> } }
sphere { <-2.2, 0.9, 0>, 0.8 pigment { rgbf <1, 0.6, 0.3, 0.9> } interior { ior 1.5 caustics 1 } }
sphere { <-0.4, 0.9, 0.3>, 0.8
  texture { pigment { rgbt <0.9, 1, 0.9, 0.9> } }
  interior_texture { pigment { rgbf <0.3, 0.5, 1, 0.9> } }
  interior { ior 1.4 }
}
sphere { <1.5, 0.9, 0>, 0.8 pigment { rgbf <1, 1, 1, 1> }
  interior { ior 1.2 fade_distance 0.5 fade_power 2 fade_colour <0.9, 0.1, 0.4> } }
box { <-3, -0.5, 1.8>, <3, 0.3, 3.5> pigment { rgbf <0.95, 1, 1, 0.97> }
  interior { ior 1.33 fade_distance 0.6 fade_power 1001 fade_colour <0.2, 0.6, 0.5> } }
cylinder { <1, 0.03, -1.8>, <1, 1.2, -1.8>, 0.3 pigment { rgbft <0.8, 0.4, 1, 0.4, 0.4> } }
