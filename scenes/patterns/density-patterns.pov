// planar, spherical, cylindrical and boxed: 1 - distance inside distance 1.

background { rgb <1, 1, 1> }
camera { location <0,0,-3> look_at <0,0,0> }
light_source { <1000,1000,-1000> rgb <1,1,1> }
light_source { <0,0,-1000> rgb 0.5 }
sphere { <-0.8,0.65,0>, 0.6 pigment { planar scale 0.3 } }
sphere { <0.8,0.65,0>, 0.6 pigment { spherical scale 0.7 translate <0.8,0.65,-0.6> } }
sphere { <-0.8,-0.65,0>, 0.6 pigment { cylindrical color_map { [0 rgb <0,0,0.4>] [1 rgb <1,1,0.5>] } scale 0.5 translate <-0.8,0,0> } }
sphere { <0.8,-0.65,0>, 0.6 pigment { boxed scale 0.45 rotate 30 translate <0.8,-0.65,0> } }
