// image_map map_type 0 (planar, the default): the unit square of x-y, repeated, on a sphere; nearest texels.

background { rgb <1, 1, 1> }
camera { location <0,0,-3> look_at <0,0,0> }
light_source { <1000,1000,-1000> rgb <1,1,1> }
light_source { <0,0,-1000> rgb 0.5 }
sphere { <0,0,0>, 1 pigment { image_map { png "tiles.png" } translate <-0.5,-0.5,0> scale 1.2 } finish { ambient 0.3 } }
