#version 3.7;
global_settings { assumed_gamma 1 }
sphere { 0, 1 pigment { rgb 1 } finish { reflection { 0.2, 1 fresnel 2 } } }
