// turbulence on a gradient, with octaves, omega and lambda; left: defaults, right: octaves 3 omega 0.7 lambda 3.

background { rgb <1, 1, 1> }
camera { location <0,0,-3> look_at <0,0,0> }
light_source { <1000,1000,-1000> rgb <1,1,1> }
light_source { <0,0,-1000> rgb 0.5 }
sphere { <-1.1,0,0>, 1 pigment { gradient y color_map { [0 rgb <0.2,0.3,0.9>] [1 rgb 1] } turbulence 0.5 scale 0.5 } }
sphere { <1.1,0,0>, 1 pigment { gradient y color_map { [0 rgb <0.2,0.3,0.9>] [1 rgb 1] } turbulence <0.3,0.8,0.2> octaves 3 omega 0.7 lambda 3 scale 0.5 } }
