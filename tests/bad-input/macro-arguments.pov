#version 3.7;
global_settings { assumed_gamma 1 }
#macro Ball(Centre, Radius)
  sphere { Centre, Radius }
#end
Ball(<0, 1, 0>)
