#version 3.7;
global_settings { assumed_gamma 1 }
union {
  sphere { 0, 1 }
  pigment { rgb 1 }
  box { 0, 1 }
}
