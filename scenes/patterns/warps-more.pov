// A repeated, jittered, inverse black hole; planar warps with and without orientation;
// a repeat flipping every axis on crackle.

background { rgb <1, 1, 1> }
camera { location <0,0,-3> look_at <0,0,0> }
light_source { <1000,1000,-1000> rgb <1,1,1> }
light_source { <0,0,-1000> rgb 0.5 }
sphere { <-0.8,0.65,0>, 0.6 pigment { bozo scale 0.1 warp { black_hole <0.1,0.1,0.1>, 0.1 repeat <0.3,0.3,0.3> turbulence <0.1,0.1,0.1> inverse } } }
sphere { <0.8,0.65,0>, 0.6 pigment { wood warp { planar } scale 0.1 } }
sphere { <-0.8,-0.65,0>, 0.6 pigment { leopard scale 0.03 warp { planar y, 0.3 } } }
sphere { <0.8,-0.65,0>, 0.6 pigment { crackle scale 0.2 warp { repeat z*0.2 flip <1,1,1> } } }
