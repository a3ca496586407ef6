// agate: the default colour map (agate always has turbulence); on the right with a
// turbulence warp and agate_turb.

background { rgb <1, 1, 1> }
camera { location <0,0,-3> look_at <0,0,0> }
light_source { <1000,1000,-1000> rgb <1,1,1> }
light_source { <0,0,-1000> rgb 0.5 }
sphere { <-1.1,0,0>, 1 pigment { agate scale 0.5 } }
sphere { <1.1,0,0>, 1 pigment { agate agate_turb 0.6 turbulence 0.4 scale 0.5 } }
