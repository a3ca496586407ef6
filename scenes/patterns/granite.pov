// granite with a colour map.

background { rgb <1, 1, 1> }
camera { location <0,0,-3> look_at <0,0,0> }
light_source { <1000,1000,-1000> rgb <1,1,1> }
light_source { <0,0,-1000> rgb 0.5 }
sphere { <0,0,0>, 1 pigment { granite color_map { [0 rgb <0.9,0.85,0.8>] [0.3 rgb <0.5,0.45,0.4>] [0.6 rgb <0.15,0.1,0.1>] [1 rgb 0] } scale 0.8 } }
