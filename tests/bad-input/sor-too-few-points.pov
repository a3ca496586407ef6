#version 3.7;
global_settings { assumed_gamma 1 }
sor { 3, <0, 0>, <1, 1>, <0, 2> }
