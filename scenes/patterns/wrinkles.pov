// wrinkles as a pigment: ten octaves of noise, with noise generators 1 and 3,
// turbulence and a sine wave.

background { rgb <1, 1, 1> }
camera { location <0,0,-3> look_at <0,0,0> }
light_source { <1000,1000,-1000> rgb <1,1,1> }
light_source { <0,0,-1000> rgb 0.5 }
sphere { <-0.8,0.65,0>, 0.6 pigment { wrinkles scale 0.3 } }
sphere { <0.8,0.65,0>, 0.6 pigment { wrinkles noise_generator 1 color_map { [0 rgb <0.2,0.3,0.8>] [1 rgb <1,0.9,0.6>] } scale 0.2 } }
sphere { <-0.8,-0.65,0>, 0.6 pigment { wrinkles noise_generator 3 turbulence 0.2 scale 0.25 } }
sphere { <0.8,-0.65,0>, 0.6 pigment { wrinkles frequency 3 sine_wave scale 0.5 } }
