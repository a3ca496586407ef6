#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <0, 0, -5> aperture 0.5 blur_samples 4 confidence 1.5 }
sphere { 0, 1 pigment { rgb 1 } }
