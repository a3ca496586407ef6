#version 3.7;
global_settings { assumed_gamma 1 }
#declare Height = function(a, b) { a * b }
sphere { 0, Height(1, 2, 3) }
