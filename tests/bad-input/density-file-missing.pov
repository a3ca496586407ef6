#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <0,0,-3> look_at 0 }
sphere { 0, 1 pigment { density_file df3 "no-such.df3" } }
