#version 3.7;
global_settings { assumed_gamma 1 }
#declare Cam = camera { location <0, 0, -5> look_at 0 }
camera { Cam rotate <0, 20, 0> angle 40 }
sphere { 0, 1 pigment { rgb 1 } }
