// transmit all and filter all on an image with an alpha channel: the transmit adds to the
// alpha channel's (a palette image's is replaced instead, as in maps/once).

background { rgb <0.2, 0.6, 0.3> }
camera { location <0,0,-3> look_at <0,0,0> }
light_source { <1000,1000,-1000> rgb <1,1,1> }
plane { z, 0 pigment { image_map { png "tiles-alpha.png" transmit all 0.3 filter all 0.2 } translate <-0.5,-0.5,0> scale 2 } }
