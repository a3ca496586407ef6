#version 3.7;
global_settings { assumed_gamma 1 }
sphere { 0, 1 shiny }
sphere { <0, 1, 0>, 1 pigment { tiling 0 } }
camera { location <0, 0, -5> angle <1, 2, 3> }
