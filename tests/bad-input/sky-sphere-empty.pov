#version 3.7;
global_settings { assumed_gamma 1 }
sky_sphere { emission rgb 0.5 rotate y * 30 }
sphere { 0, 1 pigment { rgb 1 } }
