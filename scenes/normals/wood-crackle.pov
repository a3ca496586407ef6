// wood and crackle as normals: the generic slope of the pattern value.

background { rgb <1, 1, 1> }
camera { location <0,0,-3> look_at <0,0,0> }
light_source { <1000,1000,-1000> rgb <1,1,1> }
light_source { <0,0,-1000> rgb 0.5 }
sphere { <-0.8,0.65,0>, 0.6 pigment { rgb <0.9,0.8,0.6> } normal { wood 0.5 scale 0.1 } finish { phong 0.6 } }
sphere { <0.8,0.65,0>, 0.6 pigment { rgb <0.6,0.8,0.9> } normal { wood 1 turbulence 0.3 scale 0.1 rotate <20,30,0> } finish { phong 0.6 } }
sphere { <-0.8,-0.65,0>, 0.6 pigment { rgb <0.9,0.6,0.6> } normal { crackle 0.8 scale 0.2 } finish { phong 0.6 } }
sphere { <0.8,-0.65,0>, 0.6 pigment { rgb <0.7,0.9,0.6> } normal { crackle 1 solid scale 0.2 } finish { phong 0.6 } }
