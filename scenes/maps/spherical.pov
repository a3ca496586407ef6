// image_map map_type 1 on a rotated sphere, bilinear interpolation.

background { rgb <1, 1, 1> }
camera { location <0,0,-3> look_at <0,0,0> }
light_source { <1000,1000,-1000> rgb <1,1,1> }
light_source { <0,0,-1000> rgb 0.5 }
sphere { <0,0,0>, 1 pigment { image_map { gif "planisphere.gif" map_type 1 interpolate 2 } } rotate <20,-60,0> }
