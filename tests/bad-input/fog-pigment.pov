#version 3.7;
global_settings { assumed_gamma 1 }
fog { distance 10 pigment { rgb 1 } }
