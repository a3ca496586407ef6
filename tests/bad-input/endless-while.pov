#version 3.7;
global_settings { assumed_gamma 1 }
#declare I = 0;
#while (I < 10)
  sphere { I * x, 0.5 }
#end
