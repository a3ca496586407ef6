// A function height field needs at least two points each way.
#version 3.7;
camera { location <0, 2, -3> look_at 0 }
height_field { function 1, 40 { x * y } pigment { rgb 1 } }
