// looks_like and projected_through: visible light bulbs (no shadow from them), one
// moved by a rotate after the block, and a light projected through a ring.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 5, -10> look_at <0, 1, 0> angle 50 }
plane { y, 0 pigment { rgb 0.8 } }
plane { z, 4 pigment { rgb <0.8, 0.8, 0.7> } }
#declare Bulb = sphere { 0, 0.3 pigment { rgb <1, 1, 0.8> } finish { ambient 1 diffuse 0 } }
light_source { <-2, 2, -1> color rgb 0.7 looks_like { Bulb } }
light_source { <0, 2.5, 0> color rgb <0.5, 0.6, 1> looks_like { sphere { 0, 0.2 pigment { rgb <0.5, 0.6, 1> }
  finish { ambient 1 } } scale <1, 2, 1> } translate x * 1 rotate y * 20 }
light_source { <3, 3, -1> color rgb <1, 0.8, 0.6>
  projected_through { torus { 0.5, 0.1 rotate x * 90 translate <2.6, 2.4, 0> } } }
sphere { <2, 0.7, 1.5>, 0.7 pigment { rgb <0.5, 0.9, 0.5> } }
box { <-3, 0, 1>, <-1.5, 1.2, 2> pigment { rgb <0.9, 0.5, 0.5> } }
