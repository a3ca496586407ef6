// image_map of a JPEG file (agate.jpg, POV-Ray's render of patterns/agate.pov at 120x90,
// quality 90) on a sphere, spherical map, nearest texels and bilinear.

background { rgb <1, 1, 1> }
camera { location <0,0,-3> look_at <0,0,0> }
light_source { <1000,1000,-1000> rgb <1,1,1> }
light_source { <0,0,-1000> rgb 0.5 }
sphere { <-1.1,0,0>, 1 pigment { image_map { jpeg "agate.jpg" map_type 1 } } }
sphere { <1.1,0,0>, 1 pigment { image_map { jpeg "agate.jpg" map_type 1 interpolate 2 } } }
