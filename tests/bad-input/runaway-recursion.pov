#version 3.7;
global_settings { assumed_gamma 1 }
#macro Nest(N)
  Nest(N + 1)
#end
Nest(0)
