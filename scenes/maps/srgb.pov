// image_map in a #version 3.7 scene: the PNG (no gamma chunks) and the GIF are decoded from
// sRGB to the linear working space, then written out as sRGB again.

#version 3.7;
global_settings { assumed_gamma 1.0 }
background { rgb <1, 1, 1> }
camera { location <0,0,-3> look_at <0,0,0> }
light_source { <1000,1000,-1000> rgb <1,1,1> }
light_source { <0,0,-1000> rgb 0.5 }
sphere { <-1.1,0,0>, 1 pigment { image_map { png "tiles.png" interpolate 2 } translate <-0.5,-0.5,0> scale 1.5 } finish { ambient 0.3 } }
sphere { <1.1,0,0>, 1 pigment { image_map { gif "planisphere.gif" map_type 1 } } }
