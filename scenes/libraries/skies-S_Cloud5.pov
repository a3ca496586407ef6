// S_Cloud5 of skies.inc, seen looking up from the ground.
// Made by scenes/libraries/generate.py.
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 10 }
#include "colors.inc"
#include "skies.inc"
camera { location <0, 1, 0> look_at <0, 1.4, 1> angle 90 right x*image_width/image_height }
sky_sphere { S_Cloud5 }
plane { y, 0 pigment { rgb <0.3, 0.28, 0.2> } }
light_source { <-20, 30, -40> color rgb 1 }
