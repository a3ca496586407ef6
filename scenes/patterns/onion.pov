// onion: concentric spheres, with a colour map, turbulence and a triangle wave.

background { rgb <1, 1, 1> }
camera { location <0,0,-3> look_at <0,0,0> }
light_source { <1000,1000,-1000> rgb <1,1,1> }
light_source { <0,0,-1000> rgb 0.5 }
sphere { <-0.8,0.65,0>, 0.6 pigment { onion scale 0.2 } }
sphere { <0.8,0.65,0>, 0.6 pigment { onion color_map { [0 rgb <0.8,0.2,0.2>] [1 rgb <1,1,0.6>] } scale 0.1 translate <0.3,0.2,0> } }
sphere { <-0.8,-0.65,0>, 0.6 pigment { onion turbulence 0.3 scale 0.15 } }
sphere { <0.8,-0.65,0>, 0.6 pigment { onion triangle_wave frequency 2 scale 0.4 } }
