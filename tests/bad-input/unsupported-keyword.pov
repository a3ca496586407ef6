#version 3.7;
global_settings { assumed_gamma 1 }
sphere_sweep { linear_spline 2, <0, 0, 0>, 1, <1, 0, 0>, 1 }
