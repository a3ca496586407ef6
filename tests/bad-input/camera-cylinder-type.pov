#version 3.7;
global_settings { assumed_gamma 1 }
camera { cylinder 5 location <0, 0, -5> look_at 0 }
sphere { 0, 1 pigment { rgb 1 } }
