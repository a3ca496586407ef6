// image_map with once: outside the unit square the surface is fully transparent (the sphere behind shows through); filter all and transmit all on the front sphere's image.

background { rgb <1, 1, 1> }
camera { location <0,0,-3> look_at <0,0,0> }
light_source { <1000,1000,-1000> rgb <1,1,1> }
light_source { <0,0,-1000> rgb 0.5 }
sphere { <0,0,3>, 2 pigment { rgb <0.3,0.5,0.3> } }
sphere { <-0.8,0,0>, 0.7 pigment { image_map { png "tiles.png" once } translate <-0.5,-0.5,0> scale 0.8 } }
sphere { <0.8,0,0>, 0.7 pigment { image_map { png "tiles.png" transmit all 0.4 filter all 0.2 } scale 0.5 } }
