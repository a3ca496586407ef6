// bozo: the default colour map (white, green, blue, red bands) and the default noise generator (2).

background { rgb <1, 1, 1> }
camera { location <0,0,-3> look_at <0,0,0> }
light_source { <1000,1000,-1000> rgb <1,1,1> }
light_source { <0,0,-1000> rgb 0.5 }
sphere { <0,0,0>, 1 pigment { bozo scale 0.3 } finish { phong 0.5 } }
