// julia with exponents 2 and 3, magnet 1 mandel and magnet 2 julia with colourings.

background { rgb <1, 1, 1> }
camera { location <0,0,-3> look_at <0,0,0> }
light_source { <1000,1000,-1000> rgb <1,1,1> }
light_source { <0,0,-1000> rgb 0.5 }
sphere { <-0.8,0.65,0>, 0.6 pigment { julia <-0.4, 0.6>, 50 scale 0.4 translate <-0.8,0.65,0> } }
sphere { <0.8,0.65,0>, 0.6 pigment { julia <0.3, 0.5>, 30 exponent 3 exterior 2, 0.5 scale 0.4 translate <0.8,0.65,0> } }
sphere { <-0.8,-0.65,0>, 0.6 pigment { magnet 1 mandel 30 scale 0.6 translate <-0.8,-0.65,0> } }
sphere { <0.8,-0.65,0>, 0.6 pigment { magnet 2 julia <0.5,0.2>, 30 exterior 8, 3 interior 3, 1 scale 0.5 translate <0.8,-0.65,0> } }
