// The same 8x4 image read as PNG, PPM and TGA (POV-Ray 3.7 on Unix has no `sys` format),
// planar and spherical maps; legacy gamma, so the texels are used as they are.

background { rgb <1, 1, 1> }
camera { location <0,0,-3> look_at <0,0,0> }
light_source { <1000,1000,-1000> rgb <1,1,1> }
sphere { <-1.5,0,0>, 0.7 pigment { image_map { png "tiles.png" } translate <-0.5,-0.5,0> scale 1.2 } finish { ambient 0.4 } }
sphere { <-0.5,0,0>, 0.45 pigment { image_map { ppm "tiles.ppm" interpolate 2 } translate <-0.5,-0.5,0> scale 0.8 } finish { ambient 0.4 } }
sphere { <0.5,0,0>, 0.45 pigment { image_map { tga "tiles.tga" } translate <-0.5,-0.5,0> scale 0.8 } finish { ambient 0.4 } }
sphere { <1.5,0,0>, 0.7 pigment { image_map { png "tiles.png" map_type 1 interpolate 4 } } finish { ambient 0.4 } }
