// image_map of an RGBA PNG: alpha becomes transmit = 1 - alpha, so the sphere behind
// shows through; nearest texels on the left, bilinear with filter all on the right.

background { rgb <0.2, 0.3, 0.4> }
camera { location <0,0,-3> look_at <0,0,0> }
light_source { <1000,1000,-1000> rgb <1,1,1> }
sphere { <0,0,3>, 2 pigment { rgb <0.9,0.6,0.3> } }
sphere { <-0.8,0,0>, 0.7 pigment { image_map { png "tiles-alpha.png" } translate <-0.5,-0.5,0> scale 1.1 } }
sphere { <0.8,0,0>, 0.7 pigment { image_map { png "tiles-alpha.png" interpolate 2 filter all 0.3 } translate <-0.5,-0.5,0> scale 1.1 } }
