#version 3.7;
global_settings { assumed_gamma 1 }
// functions.inc numbers its internal functions 0 to 78.
#declare F_None = function { internal(79) }
sphere { 0, 1 }
