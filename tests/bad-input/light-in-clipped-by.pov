#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <0, 1, -4> look_at 0 }
#declare L = light_source { <2, 4, -3> color rgb 1 }
sphere { 0, 1 pigment { rgb 1 } clipped_by { object { L } } }
