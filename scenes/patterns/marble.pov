// marble: the default colour map and triangle wave, with turbulence.

background { rgb <1, 1, 1> }
camera { location <0,0,-3> look_at <0,0,0> }
light_source { <1000,1000,-1000> rgb <1,1,1> }
light_source { <0,0,-1000> rgb 0.5 }
sphere { <0,0,0>, 1 pigment { marble turbulence 0.8 scale 0.5 } }
