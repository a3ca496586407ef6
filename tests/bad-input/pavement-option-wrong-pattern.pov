#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <0, 0, -3> look_at 0 }
plane { y, 0 pigment { bozo number_of_tiles 2 } }
