#version 3.7;
global_settings { assumed_gamma 1 }
#declare F_Heart = function { internal(23) }
sphere { 0, F_Heart(1, 0, 0, 1) }
