// bumps, dents, ripples and waves used as pigment patterns.

background { rgb <1, 1, 1> }
camera { location <0,0,-3> look_at <0,0,0> }
light_source { <1000,1000,-1000> rgb <1,1,1> }
light_source { <0,0,-1000> rgb 0.5 }
sphere { <-0.8,0.65,0>, 0.6 pigment { bumps scale 0.2 } }
sphere { <0.8,0.65,0>, 0.6 pigment { dents scale 0.2 } }
sphere { <-0.8,-0.65,0>, 0.6 pigment { ripples scale 0.3 } }
sphere { <0.8,-0.65,0>, 0.6 pigment { waves frequency 2 scale 0.3 } }
