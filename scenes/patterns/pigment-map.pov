// pigment_map entries holding pigment bodies (a checker, a bozo, a colour), pigment lists
// of checker and hexagon (a missing third entry is the default pigment), with turbulence
// and a warp on the outer pattern.

background { rgb <1, 1, 1> }
camera { location <0,0,-3> look_at <0,0,0> }
light_source { <1000,1000,-1000> rgb <1,1,1> }
light_source { <0,0,-1000> rgb 0.5 }
sphere { <-0.8,0.65,0>, 0.6 pigment { gradient y pigment_map { [0 checker rgb 1 rgb 0 scale 0.1] [0.5 bozo scale 0.1] [1 rgb <1,0,0>] } scale 0.6 translate <0,0.3,0> } }
sphere { <0.8,0.65,0>, 0.6 pigment { checker pigment { wood scale 0.05 }, pigment { granite scale 0.3 } scale 0.3 } }
sphere { <-0.8,-0.65,0>, 0.6 pigment { leopard pigment_map { [0.2 rgb <0,0,1>] [0.6 onion color_map { [0 rgb 1] [1 rgb <1,0.5,0>] } scale 0.05] } turbulence 0.3 scale 0.05 } }
sphere { <0.8,-0.65,0>, 0.6 pigment { hexagon pigment { rgb <1,0,0> }, pigment { crackle scale 0.1 } scale 0.2 rotate x*-70 warp { turbulence 0.2 } } }
