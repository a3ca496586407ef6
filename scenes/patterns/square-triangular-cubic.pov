// square, triangular (a full colour list) and cubic with their default colours.

background { rgb <1, 1, 1> }
camera { location <0,0,-3> look_at <0,0,0> }
light_source { <1000,1000,-1000> rgb <1,1,1> }
light_source { <0,0,-1000> rgb 0.5 }
sphere { <-0.8,0.65,0>, 0.6 pigment { square scale 0.15 rotate x*-70 } }
sphere { <0.8,0.65,0>, 0.6 pigment { triangular rgb 1, rgb 0.5, rgb 0, rgb <1,0.5,0>, rgb <0,0.5,1>, rgb <0.5,1,0.5> scale 0.15 rotate x*-60 } }
sphere { <-0.8,-0.65,0>, 0.6 pigment { cubic translate <-0.8,-0.65,0> } }
sphere { <0.8,-0.65,0>, 0.6 pigment { triangular scale 0.2 rotate <-50,20,0> } }
