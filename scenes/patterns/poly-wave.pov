// poly_wave with exponents 3, 0.5, the default 1 and 2.

background { rgb <1, 1, 1> }
camera { location <0,0,-3> look_at <0,0,0> }
light_source { <1000,1000,-1000> rgb <1,1,1> }
light_source { <0,0,-1000> rgb 0.5 }
sphere { <-0.8,0.65,0>, 0.6 pigment { gradient x poly_wave 3 scale 0.5 } }
sphere { <0.8,0.65,0>, 0.6 pigment { onion poly_wave 0.5 scale 0.3 } }
sphere { <-0.8,-0.65,0>, 0.6 pigment { bozo poly_wave scale 0.2 } }
sphere { <0.8,-0.65,0>, 0.6 pigment { leopard poly_wave 2 frequency 2 scale 0.05 } }
