// mandel: exponent 2 with its default colour map, exponents 3, 5 (binomial expansion)
// and 4 with exterior and interior colourings.

background { rgb <1, 1, 1> }
camera { location <0,0,-3> look_at <0,0,0> }
light_source { <1000,1000,-1000> rgb <1,1,1> }
light_source { <0,0,-1000> rgb 0.5 }
sphere { <-0.8,0.65,0>, 0.6 pigment { mandel 50 scale 0.4 translate <-0.9,0.65,0> } }
sphere { <0.8,0.65,0>, 0.6 pigment { mandel 30 exponent 3 color_map { [0 rgb 0] [1 rgb <1,0.8,0.2>] } scale 0.4 translate <0.8,0.65,0> } }
sphere { <-0.8,-0.65,0>, 0.6 pigment { mandel 25 exponent 5 exterior 6, 0.3 interior 1, 2 scale 0.4 translate <-0.8,-0.65,0> } }
sphere { <0.8,-0.65,0>, 0.6 pigment { mandel 40 exponent 4 exterior 7, 5 interior 6, 0.5 scale 0.4 translate <0.8,-0.65,0> } }
