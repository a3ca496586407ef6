#version 3.7;
global_settings { assumed_gamma 1 }
light_source { <5, 5, -5> rgb 1 }
sphere { 0, 0 pigment { rgb 1 } }
