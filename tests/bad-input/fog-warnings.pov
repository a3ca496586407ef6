#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <0, 1, -4> look_at 0 }
fog { 8 fog_type 3 color rgb 0.7 translate y }
sky_sphere { pigment { rgb <0.2, 0.3, 0.8> } }
sky_sphere { pigment { rgb <0.8, 0.3, 0.2> } }
sphere { 0, 1 pigment { rgb 1 } }
