// onion, leopard, gradient (amount after a comma) and spiral1 as normals.

background { rgb <1, 1, 1> }
camera { location <0,0,-3> look_at <0,0,0> }
light_source { <1000,1000,-1000> rgb <1,1,1> }
light_source { <0,0,-1000> rgb 0.5 }
sphere { <-0.8,0.65,0>, 0.6 pigment { rgb <0.9,0.8,0.6> } normal { onion 0.6 scale 0.15 } finish { phong 0.6 } }
sphere { <0.8,0.65,0>, 0.6 pigment { rgb <0.6,0.8,0.9> } normal { leopard 0.5 scale 0.05 } finish { phong 0.6 } }
sphere { <-0.8,-0.65,0>, 0.6 pigment { rgb <0.9,0.6,0.6> } normal { gradient x, 2 scale 0.24 } finish { phong 0.6 } }
sphere { <0.8,-0.65,0>, 0.6 pigment { rgb <0.7,0.9,0.6> } normal { spiral1 3, 0.8 scale 0.3 } finish { phong 0.6 } }
