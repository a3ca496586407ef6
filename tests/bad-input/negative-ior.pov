#version 3.7;
global_settings { assumed_gamma 1 }
sphere { 0, 1 pigment { rgbf 0.9 } interior { ior -1.5 } }
