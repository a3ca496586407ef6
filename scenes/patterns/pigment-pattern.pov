// pigment_pattern: the grey of a checker, of turbulent wood (with the outer pattern's
// frequency and turbulence), of a gradient driving a pigment_map, and as a normal.

background { rgb <1, 1, 1> }
camera { location <0,0,-3> look_at <0,0,0> }
light_source { <1000,1000,-1000> rgb <1,1,1> }
light_source { <0,0,-1000> rgb 0.5 }
sphere { <-0.8,0.65,0>, 0.6 pigment { pigment_pattern { checker rgb <1,0,0> rgb <0,0,1> scale 0.2 } color_map { [0 rgb <1,1,0>] [0.3 rgb 0] [1 rgb 1] } } }
sphere { <0.8,0.65,0>, 0.6 pigment { pigment_pattern { wood scale 0.1 turbulence 0.2 } frequency 3 turbulence 0.1 } }
sphere { <-0.8,-0.65,0>, 0.6 pigment { pigment_pattern { gradient x color_map { [0 rgb 0] [1 rgb <0,1,0>] } scale 0.3 } pigment_map { [0 rgb <0,0,1>] [0.5 crackle scale 0.1] } } }
sphere { <0.8,-0.65,0>, 0.6 pigment { rgb 1 } normal { pigment_pattern { leopard scale 0.04 } 1 } }
