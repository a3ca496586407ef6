// hexagon, checker and brick as normals without normal lists: the slope of their
// colour index (frequency 0 unless given).

background { rgb <1, 1, 1> }
camera { location <0,0,-3> look_at <0,0,0> }
light_source { <1000,1000,-1000> rgb <1,1,1> }
light_source { <0,0,-1000> rgb 0.5 }
sphere { <-0.8,0.65,0>, 0.6 pigment { rgb <0.9,0.8,0.6> } normal { hexagon 1.6 scale 0.1 rotate x*-60 } finish { phong 0.6 } }
sphere { <0.8,0.65,0>, 0.6 pigment { rgb <0.6,0.8,0.9> } normal { checker 1 scale 0.2 } finish { phong 0.6 } }
sphere { <-0.8,-0.65,0>, 0.6 pigment { rgb <0.9,0.6,0.6> } normal { brick 0.8 brick_size <0.3,0.15,0.2> mortar 0.02 } finish { phong 0.6 } }
sphere { <0.8,-0.65,0>, 0.6 pigment { rgb <0.7,0.9,0.6> } normal { checker 0.6 frequency 2 scale 0.3 } finish { phong 0.6 } }
