#version 3.7;
global_settings { assumed_gamma 1 }
julia_fractal { <0, 0, 0, 0> }
