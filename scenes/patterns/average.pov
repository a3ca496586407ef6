// average: weighted means of pigment_map entries (gradients, wood/bozo/white, a warped
// checker and leopard, a transmitting colour and crackle).

background { rgb <1, 1, 1> }
camera { location <0,0,-3> look_at <0,0,0> }
light_source { <1000,1000,-1000> rgb <1,1,1> }
light_source { <0,0,-1000> rgb 0.5 }
sphere { <-0.8,0.65,0>, 0.6 pigment { average pigment_map { [1 gradient x color_map { [0 rgb <1,0,0>] [1 rgb <0,0,1>] } scale 0.3] [1 gradient y color_map { [0 rgb 0] [1 rgb <0,1,0>] } scale 0.2] } } }
sphere { <0.8,0.65,0>, 0.6 pigment { average pigment_map { [3 wood scale 0.05] [1 bozo scale 0.1] [0.5 rgb 1] } rotate x*30 } }
sphere { <-0.8,-0.65,0>, 0.6 pigment { average pigment_map { [1 checker rgb 1 rgb 0 scale 0.2] [2 leopard scale 0.03] } warp { turbulence 0.3 } scale 1.2 } }
sphere { <0.8,-0.65,0>, 0.6 pigment { average pigment_map { [0.3 rgbt <1,0,0,0.5>] [0.7 crackle scale 0.2] } } }
