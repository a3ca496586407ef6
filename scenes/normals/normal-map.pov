// normal_map: a pattern picks and blends the normals of its map; average weighs its
// normals; block patterns take a list of normals. Transforms of the outer normal move the
// normals of the map with it.
#version 3.7;
global_settings { assumed_gamma 1.0 }
background { rgb <1, 1, 1> }
camera { location <0,0,-3.2> look_at <0,0,0> }
light_source { <1000,1000,-1000> rgb <1,1,1> }
light_source { <-500,200,-1000> rgb 0.4 }
#declare Dimples = normal { dents 0.9 scale 0.08 }
sphere { <-1.1,0.65,0>, 0.55 pigment { rgb <0.9,0.8,0.6> } finish { phong 0.6 }
  normal { gradient x normal_map { [0.3 bumps 0.8 scale 0.05] [0.5 Dimples] [0.7 ripples 1.2 frequency 8] } scale 0.7 }
}
sphere { <0,0.65,0>, 0.55 pigment { rgb <0.6,0.8,0.9> } finish { phong 0.6 }
  normal { average normal_map { [1 gradient x 0.8 scale 0.2] [2 gradient y 0.6 scale 0.15] [wrinkles 0.7 scale 0.3] } }
}
sphere { <1.1,0.65,0>, 0.55 pigment { rgb <0.9,0.6,0.6> } finish { phong 0.6 }
  normal { checker normal { bumps 1 scale 0.05 }, normal { quilted 0.8 scale 0.1 } scale 0.3 rotate <30, 20, 0> }
}
sphere { <-1.1,-0.65,0>, 0.55 pigment { rgb <0.7,0.9,0.6> } finish { phong 0.6 }
  normal { hexagon normal { waves 1 frequency 6 }, normal { granite 0.6 scale 0.4 } normal { Dimples } scale 0.15 rotate x*-70 }
}
sphere { <0,-0.65,0>, 0.55 pigment { rgb <0.8,0.7,0.9> } finish { phong 0.6 }
  normal { brick normal { bumps 0.5 scale 0.02 } normal { dents 0.8 scale 0.05 } brick_size <0.3,0.15,0.2> mortar 0.03 }
}
sphere { <1.1,-0.65,0>, 0.55 pigment { rgb <0.9,0.9,0.6> } finish { phong 0.6 }
  normal { spotted turbulence 0.4 normal_map { [0 leopard 0.6 scale 0.05] [0.5 onion 0.7 scale 0.1] [0.5 bumps 0.3 scale 0.03] [1 facets size 0.1] } scale 0.5 }
}
