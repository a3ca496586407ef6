// gradient with a colour map, frequency and phase, sine_wave on the second sphere.

background { rgb <1, 1, 1> }
camera { location <0,0,-3> look_at <0,0,0> }
light_source { <1000,1000,-1000> rgb <1,1,1> }
light_source { <0,0,-1000> rgb 0.5 }
sphere { <-1.1,0,0>, 1 pigment { gradient x color_map { [0 rgb <1,0,0>] [0.5 rgb <1,1,0>] [0.5 rgb <0,0,1>] [1 rgb <0,1,1>] } frequency 2 phase 0.25 } }
sphere { <1.1,0,0>, 1 pigment { gradient <1,1,0> color_map { [0 rgb 0.1] [1 rgb 0.9] } sine_wave scale 0.5 } }
