#version 3.7;
global_settings { assumed_gamma 1 }
#macro Ring(R)
  sphere { 0, R pigment { rgb <1, 0> } }
#end
Ring(1)
