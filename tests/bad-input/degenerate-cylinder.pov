#version 3.7;
global_settings { assumed_gamma 1 }
cylinder { <0, 1, 0>, <0, 1, 0>, 0.5 }
