// wood: the default colour map and triangle wave, turbulence (wood's own sine
// displacement, not the turbulence warp), a per-axis turbulence and a ramp wave.

background { rgb <1, 1, 1> }
camera { location <0,0,-3> look_at <0,0,0> }
light_source { <1000,1000,-1000> rgb <1,1,1> }
light_source { <0,0,-1000> rgb 0.5 }
sphere { <-0.8,0.65,0>, 0.6 pigment { wood scale 0.1 } }
sphere { <0.8,0.65,0>, 0.6 pigment { wood turbulence 0.3 scale 0.1 rotate <20,30,0> } }
sphere { <-0.8,-0.65,0>, 0.6 pigment { wood turbulence <0.1,0.4,0.2> octaves 3 color_map { [0 rgb <0.9,0.7,0.4>] [0.5 rgb <0.6,0.3,0.1>] [1 rgb <0.3,0.1,0.05>] } scale 0.05 rotate x*80 } }
sphere { <0.8,-0.65,0>, 0.6 pigment { wood ramp_wave frequency 2 color_map { [0 rgb 0] [1 rgb <1,0.8,0.5>] } scale 0.2 } }
