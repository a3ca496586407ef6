#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <0, 0, -5> right <1, 0, 0> up <1, 1, 0> }
sphere { 0, 1 pigment { rgb 1 } }
