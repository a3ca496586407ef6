// quilted: control0/control1 shapes, frequency (quilted starts with frequency 0)
// and turbulence.

background { rgb <1, 1, 1> }
camera { location <0,0,-3> look_at <0,0,0> }
light_source { <1000,1000,-1000> rgb <1,1,1> }
light_source { <0,0,-1000> rgb 0.5 }
sphere { <-0.8,0.65,0>, 0.6 pigment { quilted scale 0.2 } }
sphere { <0.8,0.65,0>, 0.6 pigment { quilted control0 0 control1 1 scale 0.15 } }
sphere { <-0.8,-0.65,0>, 0.6 pigment { quilted control0 -0.5 control1 2 frequency 2 color_map { [0 rgb <0.2,0,0.4>] [1 rgb <1,0.9,0.9>] } scale 0.25 } }
sphere { <0.8,-0.65,0>, 0.6 pigment { quilted turbulence 0.3 scale 0.2 } }
