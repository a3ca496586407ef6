#version 3.7;
global_settings { assumed_gamma 1 }
#macro Ring(R)
  sphere { 0, R pigment { rgb Ring_Colour } }
#end
Ring(1)
