// leopard: ((sin x + sin y + sin z)/3)^2, with a colour map, turbulence and frequency.

background { rgb <1, 1, 1> }
camera { location <0,0,-3> look_at <0,0,0> }
light_source { <1000,1000,-1000> rgb <1,1,1> }
light_source { <0,0,-1000> rgb 0.5 }
sphere { <-0.8,0.65,0>, 0.6 pigment { leopard scale 0.05 } }
sphere { <0.8,0.65,0>, 0.6 pigment { leopard color_map { [0 rgb <1,0.8,0.3>] [0.4 rgb <1,0.8,0.3>] [0.5 rgb 0] [1 rgb 0] } scale 0.04 } }
sphere { <-0.8,-0.65,0>, 0.6 pigment { leopard turbulence 0.5 scale 0.05 } }
sphere { <0.8,-0.65,0>, 0.6 pigment { leopard frequency 4 scale 0.06 rotate 30 } }
