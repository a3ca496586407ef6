// radial: the default colour map, frequency, turbulence and a sine wave.

background { rgb <1, 1, 1> }
camera { location <0,0,-3> look_at <0,0,0> }
light_source { <1000,1000,-1000> rgb <1,1,1> }
light_source { <0,0,-1000> rgb 0.5 }
sphere { <-0.8,0.65,0>, 0.6 pigment { radial } }
sphere { <0.8,0.65,0>, 0.6 pigment { radial frequency 6 rotate x*-60 } }
sphere { <-0.8,-0.65,0>, 0.6 pigment { radial color_map { [0 rgb 0] [0.5 rgb <1,0.5,0>] [1 rgb 1] } frequency 10 turbulence 0.2 } }
sphere { <0.8,-0.65,0>, 0.6 pigment { radial sine_wave frequency 3 rotate <40,0,20> } }
