// spotted with a colour map using color, rgb and rgbf entries.

background { rgb <1, 1, 1> }
camera { location <0,0,-3> look_at <0,0,0> }
light_source { <1000,1000,-1000> rgb <1,1,1> }
light_source { <0,0,-1000> rgb 0.5 }
sphere { <0,0,0>, 1 pigment { spotted color_map { [0.0 color rgb <0.1,0.1,0.4>] [0.45 rgb <0.2,0.5,0.9>] [0.55 color red 1 green 1 blue 0.8] [1.0 rgb <1,0.6,0>] } scale 0.2 } }
