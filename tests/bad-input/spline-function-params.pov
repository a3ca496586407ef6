#version 3.7;
#declare F = function(a) { spline { linear_spline 0, <0, 0, 0> 1, <1, 1, 1> } }
