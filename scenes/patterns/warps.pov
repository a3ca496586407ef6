// warp { repeat } with flip, warp { turbulence } before a rotation, a black hole, and
// marble with a warp turbulence, its classic turbulence and a repeat with offset: the
// list order of POV-Ray's warps and transforms.

background { rgb <1, 1, 1> }
camera { location <0,0,-3> look_at <0,0,0> }
light_source { <1000,1000,-1000> rgb <1,1,1> }
light_source { <0,0,-1000> rgb 0.5 }
sphere { <-0.8,0.65,0>, 0.6 pigment { gradient x color_map { [0 rgb <1,0,0>] [1 rgb <0,0,1>] } warp { repeat x*0.3 flip x } scale 0.5 } }
sphere { <0.8,0.65,0>, 0.6 pigment { checker rgb 1 rgb <0.2,0.5,0.2> scale 0.2 warp { turbulence 0.4 octaves 3 } rotate 20 } }
sphere { <-0.8,-0.65,0>, 0.6 pigment { onion scale 0.1 warp { black_hole <-0.8,-0.65,-0.5>, 0.6 strength 1.5 falloff 3 } } }
sphere { <0.8,-0.65,0>, 0.6 pigment { marble warp { turbulence <0.5,0.2,0.1> } turbulence 0.3 scale 0.3 warp { repeat y*0.4 offset <0.1,0,0> } } }
