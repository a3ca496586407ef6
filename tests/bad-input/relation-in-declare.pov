#version 3.7;
global_settings { assumed_gamma 1 }
// A declared value is a sum: a comparison needs parentheses, as in POV-Ray.
#declare Big = 3 > 2;
camera { location <0,0,-3> look_at 0 }
sphere { 0, 1 pigment { rgb Big } }
