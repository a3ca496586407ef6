// global_settings number_of_waves: ripples and waves with three wave sources,
// as pigments and as normals.

global_settings { number_of_waves 3 }
background { rgb <1, 1, 1> }
camera { location <0,0,-3> look_at <0,0,0> }
light_source { <1000,1000,-1000> rgb <1,1,1> }
light_source { <0,0,-1000> rgb 0.5 }
sphere { <-0.8,0.65,0>, 0.6 pigment { ripples scale 0.5 } }
sphere { <0.8,0.65,0>, 0.6 pigment { waves scale 0.5 } }
sphere { <-0.8,-0.65,0>, 0.6 normal { ripples 0.6 scale 0.3 } pigment { rgb 1 } }
sphere { <0.8,-0.65,0>, 0.6 normal { waves 0.6 scale 0.3 } pigment { rgb 1 } }
