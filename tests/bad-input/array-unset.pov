#version 3.7;
global_settings { assumed_gamma 1 }
#declare Radii = array[3]
#declare Radii[0] = 0.5;
sphere { 0, Radii[1] }
