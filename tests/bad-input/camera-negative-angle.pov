#version 3.7;
global_settings { assumed_gamma 1 }
camera { fisheye angle -30 location <0, 0, -5> }
sphere { 0, 1 pigment { rgb 1 } }
