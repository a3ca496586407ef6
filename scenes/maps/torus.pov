// image_map map_type 5 (torus, major radius 1) on a sphere: the pattern space is scaled so that the torus coordinates change across the sphere.

background { rgb <1, 1, 1> }
camera { location <0,0,-3> look_at <0,0,0> }
light_source { <1000,1000,-1000> rgb <1,1,1> }
light_source { <0,0,-1000> rgb 0.5 }
sphere { <0,0,0>, 1 pigment { image_map { png "tiles.png" map_type 5 } scale 0.6 } rotate x*-30 }
