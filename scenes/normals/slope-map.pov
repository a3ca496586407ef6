// slope_map on generic normals: a triangle and a sine wave the hard way (gradient, onion),
// a falling ramp on crackle, and entries inside (0, 1) on leopard.

background { rgb <1, 1, 1> }
camera { location <0,0,-3> look_at <0,0,0> }
light_source { <1000,1000,-1000> rgb <1,1,1> }
light_source { <0,0,-1000> rgb 0.5 }
sphere { <-0.8,0.65,0>, 0.6 pigment { rgb 1 } normal { gradient y 2 slope_map { [0 <0, 1>] [0.5 <1, 1>] [0.5 <1,-1>] [1 <0,-1>] } scale 0.2 } }
sphere { <0.8,0.65,0>, 0.6 pigment { rgb 1 } normal { onion 1 slope_map { [0 <0.5, 1>] [0.25 <1.0, 0>] [0.5 <0.5,-1>] [0.75 <0.0, 0>] [1 <0.5, 1>] } scale 0.15 } }
sphere { <-0.8,-0.65,0>, 0.6 pigment { rgb 1 } normal { crackle 1 slope_map { [0 <1,-1>] [1 <0,-1>] } scale 0.2 } }
sphere { <0.8,-0.65,0>, 0.6 pigment { rgb 1 } normal { leopard 1.5 slope_map { [0.2 <0, 0>] [0.5 <1, 3>] [0.8 <0.2,-1>] } scale 0.05 } }
