#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <0,0,-3> look_at 0 }
sphere { 0, 1
  pigment { checker color rgb 1 pigment { color rgb <1, 0, 0> } }
}
