// image_map map_type 2 (cylindrical, y from 0 to 1) on a sphere scaled in y, normalised-distance interpolation.

background { rgb <1, 1, 1> }
camera { location <0,0,-3> look_at <0,0,0> }
light_source { <1000,1000,-1000> rgb <1,1,1> }
light_source { <0,0,-1000> rgb 0.5 }
sphere { <0,0,0>, 1 pigment { image_map { png "tiles.png" map_type 2 interpolate 4 } translate -0.5*y scale <1,2,1> } rotate y*30 }
