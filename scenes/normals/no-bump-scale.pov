// normal { ... no_bump_scale }: the same bumps at two scales, the bump height kept
// independent of the scale, on the left with a uniform scale, on the right non-uniform.

background { rgb <1, 1, 1> }
camera { location <0,0,-3> look_at <0,0,0> }
light_source { <1000,1000,-1000> rgb <1,1,1> }
light_source { <0,0,-1000> rgb 0.5 }
sphere { <-1.1,0,0>, 1 pigment { rgb <0.8,0.8,0.9> } normal { bumps 0.5 scale 0.2 no_bump_scale } finish { phong 0.5 } }
sphere { <1.1,0,0>, 1 pigment { rgb <0.8,0.8,0.9> } normal { wrinkles 0.4 no_bump_scale scale <0.3,0.5,0.2> } finish { phong 0.5 } }
