#version 3.7;
global_settings { assumed_gamma 1 }
#declare Radii = array[3] { 0.5, 1, 1.5 }
sphere { 0, Radii[3] }
