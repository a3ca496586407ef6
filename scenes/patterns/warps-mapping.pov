// The mapping warps: spherical, cylindrical (orientation y, dist_exp 1), toroidal
// (major_radius, dist_exp) and cubic.

background { rgb <1, 1, 1> }
camera { location <0,0,-3> look_at <0,0,0> }
light_source { <1000,1000,-1000> rgb <1,1,1> }
light_source { <0,0,-1000> rgb 0.5 }
sphere { <-0.8,0.65,0>, 0.6 pigment { checker rgb 1 rgb 0 scale <0.1,0.05,0.1> warp { spherical } translate <-0.8,0.65,0> } }
sphere { <0.8,0.65,0>, 0.6 pigment { gradient y color_map { [0 rgb 0] [1 rgb <1,1,0>] } frequency 4 warp { cylindrical orientation y dist_exp 1 } translate <0.8,0.65,0> } }
sphere { <-0.8,-0.65,0>, 0.6 pigment { checker scale 0.1 warp { toroidal major_radius 0.4 dist_exp 0.5 } translate <-0.8,-0.65,0> } }
sphere { <0.8,-0.65,0>, 0.6 pigment { checker scale 0.1 warp { cubic } translate <0.8,-0.65,0> } }
