// Warps in normals: the transforms between warps map the normal too.

background { rgb <1, 1, 1> }
camera { location <0,0,-3> look_at <0,0,0> }
light_source { <1000,1000,-1000> rgb <1,1,1> }
light_source { <0,0,-1000> rgb 0.5 }
sphere { <-0.8,0.65,0>, 0.6 normal { bumps 0.8 scale 0.1 warp { repeat x*0.3 } scale 2 } pigment { rgb 1 } }
sphere { <0.8,0.65,0>, 0.6 normal { wrinkles 1 warp { turbulence 0.3 } scale <0.2,0.1,0.3> } pigment { rgb 1 } }
sphere { <-0.8,-0.65,0>, 0.6 normal { gradient x 1 scale 0.2 warp { cylindrical } } pigment { rgb 1 } }
sphere { <0.8,-0.65,0>, 0.6 normal { onion 1 warp { black_hole <-0.8,-0.65,-0.5>, 0.5 } scale 0.1 } pigment { rgb 1 } }
