// Every texture, pigment, normal, finish, material and interior that skies.inc
// declares, one ball each, in declaration order from the top left, row by row.
// Made by scenes/libraries/generate.py; the names are listed in README.md.
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 10 }
#include "colors.inc"
#include "skies.inc"
background { rgb <0.35, 0.38, 0.45> }
camera { location <1.5, -0.5, -60.0> look_at <1.5, -0.5, 0> angle 3.818305 right x*image_width/image_height }
light_source { <-40, 60, -80> color rgb 1 }
light_source { <60, 20, -60> color rgb 0.35 shadowless }
// A checkered wall behind the balls, for what they reflect and let through.
plane { z, 1 pigment { checker rgb 0.25 rgb 0.45 scale 0.5 } }
sphere { <0, 0, 0>, 0.45 pigment { P_Cloud1 } } // P_Cloud1
sphere { <1, 0, 0>, 0.45 pigment { P_Cloud2 } } // P_Cloud2
sphere { <2, 0, 0>, 0.45 pigment { P_Cloud3 } } // P_Cloud3
sphere { <3, 0, 0>, 0.45 pigment { P_Cloud4 } } // P_Cloud4
sphere { <0, -1, 0>, 0.45 texture { T_Cloud1 } } // T_Cloud1
sphere { <1, -1, 0>, 0.45 texture { T_Cloud2 } } // T_Cloud2
sphere { <2, -1, 0>, 0.45 texture { T_Cloud3 } } // T_Cloud3
