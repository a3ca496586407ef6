// normal { wrinkles }

background { rgb <1, 1, 1> }
camera { location <0,0,-3> look_at <0,0,0> }
light_source { <1000,1000,-1000> rgb <1,1,1> }
light_source { <0,0,-1000> rgb 0.5 }
sphere { <0,0,0>, 1 pigment { rgb <0.4,0.7,0.9> } normal { wrinkles 0.7 scale 0.3 } finish { phong 0.8 phong_size 20 } }
