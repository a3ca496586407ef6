// radial with frequency, cells with accuracy, gradient with a scallop wave, and
// wrinkles with turbulence.

background { rgb <1, 1, 1> }
camera { location <0,0,-3> look_at <0,0,0> }
light_source { <1000,1000,-1000> rgb <1,1,1> }
light_source { <0,0,-1000> rgb 0.5 }
sphere { <-0.8,0.65,0>, 0.6 pigment { rgb <0.9,0.8,0.6> } normal { radial 0.5 frequency 8 } finish { phong 0.6 } }
sphere { <0.8,0.65,0>, 0.6 pigment { rgb <0.6,0.8,0.9> } normal { cells 0.6 scale 0.15 accuracy 0.05 } finish { phong 0.6 } }
sphere { <-0.8,-0.65,0>, 0.6 pigment { rgb <0.9,0.6,0.6> } normal { gradient y 0.8 scallop_wave scale 0.3 } finish { phong 0.6 } }
sphere { <0.8,-0.65,0>, 0.6 pigment { rgb <0.7,0.9,0.6> } normal { wrinkles 0.8 scale 0.3 turbulence 0.2 } finish { phong 0.6 } }
