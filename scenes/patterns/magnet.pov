// magnet 2 mandel, magnet 1 julia, mandel as a normal, julia of exponent 7.

background { rgb <1, 1, 1> }
camera { location <0,0,-3> look_at <0,0,0> }
light_source { <1000,1000,-1000> rgb <1,1,1> }
light_source { <0,0,-1000> rgb 0.5 }
sphere { <-0.8,0.65,0>, 0.6 pigment { magnet 2 mandel 40 scale 0.6 translate <-0.8,0.65,0> } }
sphere { <0.8,0.65,0>, 0.6 pigment { magnet 1 julia <1.2,0.3>, 30 scale 0.6 translate <0.8,0.65,0> } }
sphere { <-0.8,-0.65,0>, 0.6 normal { mandel 30 1 scale 0.4 translate <-0.8,-0.65,0> } pigment { rgb 1 } }
sphere { <0.8,-0.65,0>, 0.6 pigment { julia <-0.8,0.156>, 60 exponent 7 interior 4, 3 scale 0.5 translate <0.8,-0.65,0> } }
