// crackle: the default form <-1,1,0>, form <1,0,0> with metric 1, an offset with
// metric 3, and solid cells coloured by the noise at each cell's point.

background { rgb <1, 1, 1> }
camera { location <0,0,-3> look_at <0,0,0> }
light_source { <1000,1000,-1000> rgb <1,1,1> }
light_source { <0,0,-1000> rgb 0.5 }
sphere { <-0.8,0.65,0>, 0.6 pigment { crackle scale 0.2 } }
sphere { <0.8,0.65,0>, 0.6 pigment { crackle form <1,0,0> metric 1 color_map { [0 rgb <1,0.9,0.3>] [0.5 rgb <0.8,0.2,0.1>] [1 rgb 0] } scale 0.15 } }
sphere { <-0.8,-0.65,0>, 0.6 pigment { crackle offset 0.3 form <-1,1,0.2> metric 3 scale 0.2 } }
sphere { <0.8,-0.65,0>, 0.6 pigment { crackle solid color_map { [0 rgb <1,0,0>] [0.5 rgb <0,1,0>] [1 rgb <0,0,1>] } scale 0.2 } }
