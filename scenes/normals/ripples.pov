// normal { ripples } with frequency and phase

background { rgb <1, 1, 1> }
camera { location <0,0,-3> look_at <0,0,0> }
light_source { <1000,1000,-1000> rgb <1,1,1> }
light_source { <0,0,-1000> rgb 0.5 }
sphere { <0,0,0>, 1 pigment { rgb <0.3,0.5,0.9> } normal { ripples 0.6 frequency 3 phase 0.2 scale 0.5 } finish { phong 0.8 phong_size 20 } }
