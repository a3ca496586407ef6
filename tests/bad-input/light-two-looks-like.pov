#version 3.7;
camera { location <0, 1, -4> look_at 0 }
light_source { <2, 4, -3> color rgb 1 looks_like { sphere { 0, 0.1 } } looks_like { sphere { 0, 0.2 } } }
sphere { 0, 1 pigment { rgb 1 } }
