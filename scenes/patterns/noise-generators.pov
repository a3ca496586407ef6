// bozo with noise_generator 1, 2 and 3 (per pattern) and granite with the scene's generator set in global_settings.

background { rgb <1, 1, 1> }
camera { location <0,0,-3> look_at <0,0,0> }
light_source { <1000,1000,-1000> rgb <1,1,1> }
light_source { <0,0,-1000> rgb 0.5 }
global_settings { noise_generator 1 }
sphere { <-1.6,0.8,0>, 0.7 pigment { bozo noise_generator 1 scale 0.25 } }
sphere { <0,0.8,0>, 0.7 pigment { bozo noise_generator 2 scale 0.25 } }
sphere { <1.6,0.8,0>, 0.7 pigment { bozo noise_generator 3 scale 0.25 } }
sphere { <0,-0.9,0>, 0.8 pigment { granite } }
