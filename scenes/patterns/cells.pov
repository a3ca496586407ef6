// cells: one random value per unit cube, negative cubes included.

background { rgb <1, 1, 1> }
camera { location <0,0,-3> look_at <0,0,0> }
light_source { <1000,1000,-1000> rgb <1,1,1> }
light_source { <0,0,-1000> rgb 0.5 }
sphere { <-0.8,0.65,0>, 0.6 pigment { cells scale 0.2 } }
sphere { <0.8,0.65,0>, 0.6 pigment { cells color_map { [0 rgb <1,0,0>] [0.5 rgb <0,1,0>] [1 rgb <0,0,1>] } scale 0.1 } }
sphere { <-0.8,-0.65,0>, 0.6 pigment { cells turbulence 0.3 scale 0.15 } }
sphere { <0.8,-0.65,0>, 0.6 pigment { cells scale 0.3 translate <-2.3,-1.1,0.7> } }
