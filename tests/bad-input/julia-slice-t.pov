#version 3.7;
global_settings { assumed_gamma 1 }
julia_fractal { <-0.4, 0.6, 0, 0> slice <1, 0, 0, 0>, 0 }
