// square, triangular and cubic as normals; square with two of its four colours.

background { rgb <1, 1, 1> }
camera { location <0,0,-3> look_at <0,0,0> }
light_source { <1000,1000,-1000> rgb <1,1,1> }
light_source { <0,0,-1000> rgb 0.5 }
sphere { <-0.8,0.65,0>, 0.6 normal { square 1 scale 0.15 rotate x*-70 } pigment { rgb 1 } }
sphere { <0.8,0.65,0>, 0.6 normal { triangular 0.5 scale 0.15 rotate x*-60 } pigment { rgb 1 } }
sphere { <-0.8,-0.65,0>, 0.6 normal { cubic 1 translate <-0.8,-0.65,0> } pigment { rgb 1 } }
sphere { <0.8,-0.65,0>, 0.6 pigment { square rgb <1,0,0>, rgb <0,1,0> scale 0.2 rotate <-50,20,0> } }
