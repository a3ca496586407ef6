#version 3.7;
global_settings { assumed_gamma 1 }
#declare R = <1, 2, 3>;
sphere { 0, R pigment { rgb 1 } }
