// spiral1 and spiral2 with their triangle wave, turbulence (both the warp and the
// pattern's own) and a ramp wave.

background { rgb <1, 1, 1> }
camera { location <0,0,-3> look_at <0,0,0> }
light_source { <1000,1000,-1000> rgb <1,1,1> }
light_source { <0,0,-1000> rgb 0.5 }
sphere { <-0.8,0.65,0>, 0.6 pigment { spiral1 3 scale 0.3 } }
sphere { <0.8,0.65,0>, 0.6 pigment { spiral2 5 scale 0.3 } }
sphere { <-0.8,-0.65,0>, 0.6 pigment { spiral1 2 turbulence 0.3 color_map { [0 rgb <0,0,0.5>] [1 rgb <1,1,0>] } scale 0.2 rotate x*60 } }
sphere { <0.8,-0.65,0>, 0.6 pigment { spiral2 3 ramp_wave turbulence 0.2 scale 0.25 rotate y*40 } }
