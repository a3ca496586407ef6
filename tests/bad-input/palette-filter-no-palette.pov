#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <0, 0, -3> look_at 0 }
plane { z, 1 pigment { image_map { png "rgb2x2.png" filter 1, 0.5 } } }
