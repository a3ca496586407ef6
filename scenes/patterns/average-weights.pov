// average pigment_map entries without weights (1), a declared pigment as an entry, and
// `[2, colour]`.

background { rgb <1, 1, 1> }
camera { location <0,0,-3> look_at <0,0,0> }
light_source { <1000,1000,-1000> rgb <1,1,1> }
#declare P = pigment { granite scale 0.3 }
sphere { <-0.8,0,0>, 0.7 pigment { average pigment_map { [gradient x color_map { [0 rgb <1,0,0>] [1 rgb <0,0,1>] } scale 0.3] [P] [2, rgb <0,1,0>] } } }
sphere { <0.8,0,0>, 0.7 pigment { average pigment_map { [wood scale 0.05] [0.5 P] } } }
