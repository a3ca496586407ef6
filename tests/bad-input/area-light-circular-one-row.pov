#version 3.7;
camera { location <0, 1, -4> look_at 0 }
light_source { <2, 4, -3> color rgb 1 area_light <1, 0, 0>, <0, 0, 1>, 1, 4 circular }
sphere { 0, 1 pigment { rgb 1 } }
