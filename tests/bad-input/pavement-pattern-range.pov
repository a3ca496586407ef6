#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <0, 0, -3> look_at 0 }
plane { y, 0 pigment { pavement number_of_sides 4 number_of_tiles 3 pattern 3 } }
