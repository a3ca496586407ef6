// Every texture, pigment, normal, finish, material and interior that stones1.inc
// declares, one ball each, in declaration order from the top left, row by row.
// Made by scenes/libraries/generate.py; the names are listed in README.md.
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 10 }
#include "colors.inc"
#include "stones1.inc"
background { rgb <0.35, 0.38, 0.45> }
camera { location <5.0, -3.5, -60.0> look_at <5.0, -3.5, 0> angle 10.474952 right x*image_width/image_height }
light_source { <-40, 60, -80> color rgb 1 }
light_source { <60, 20, -60> color rgb 0.35 shadowless }
// A checkered wall behind the balls, for what they reflect and let through.
plane { z, 1 pigment { checker rgb 0.25 rgb 0.45 scale 0.5 } }
sphere { <0, 0, 0>, 0.45 texture { T_Grnt0 } } // T_Grnt0
sphere { <1, 0, 0>, 0.45 texture { T_Grnt1 } } // T_Grnt1
sphere { <2, 0, 0>, 0.45 texture { T_Grnt2 } } // T_Grnt2
sphere { <3, 0, 0>, 0.45 texture { T_Grnt3 } } // T_Grnt3
sphere { <4, 0, 0>, 0.45 texture { T_Grnt4 } } // T_Grnt4
sphere { <5, 0, 0>, 0.45 texture { T_Grnt5 } } // T_Grnt5
sphere { <6, 0, 0>, 0.45 texture { T_Grnt6 } } // T_Grnt6
sphere { <7, 0, 0>, 0.45 texture { T_Grnt7 } } // T_Grnt7
sphere { <8, 0, 0>, 0.45 texture { T_Grnt8 } } // T_Grnt8
sphere { <9, 0, 0>, 0.45 texture { T_Grnt9 } } // T_Grnt9
sphere { <10, 0, 0>, 0.45 texture { T_Grnt10 } } // T_Grnt10
sphere { <0, -1, 0>, 0.45 texture { T_Grnt11 } } // T_Grnt11
sphere { <1, -1, 0>, 0.45 texture { T_Grnt12 } } // T_Grnt12
sphere { <2, -1, 0>, 0.45 texture { T_Grnt13 } } // T_Grnt13
sphere { <3, -1, 0>, 0.45 texture { T_Grnt14 } } // T_Grnt14
sphere { <4, -1, 0>, 0.45 texture { T_Grnt15 } } // T_Grnt15
sphere { <5, -1, 0>, 0.45 texture { T_Grnt16 } } // T_Grnt16
sphere { <6, -1, 0>, 0.45 texture { T_Grnt17 } } // T_Grnt17
sphere { <7, -1, 0>, 0.45 texture { T_Grnt18 } } // T_Grnt18
sphere { <8, -1, 0>, 0.45 texture { T_Grnt19 } } // T_Grnt19
sphere { <9, -1, 0>, 0.45 texture { T_Grnt20 } } // T_Grnt20
sphere { <10, -1, 0>, 0.45 texture { T_Grnt21 } } // T_Grnt21
sphere { <0, -2, 0>, 0.45 texture { T_Grnt22 } } // T_Grnt22
sphere { <1, -2, 0>, 0.45 texture { T_Grnt23 } } // T_Grnt23
sphere { <2, -2, 0>, 0.45 texture { T_Grnt24 } } // T_Grnt24
sphere { <3, -2, 0>, 0.45 texture { T_Grnt25 } } // T_Grnt25
sphere { <4, -2, 0>, 0.45 texture { T_Grnt26 } } // T_Grnt26
sphere { <5, -2, 0>, 0.45 texture { T_Grnt27 } } // T_Grnt27
sphere { <6, -2, 0>, 0.45 texture { T_Grnt28 } } // T_Grnt28
sphere { <7, -2, 0>, 0.45 texture { T_Grnt29 } } // T_Grnt29
sphere { <8, -2, 0>, 0.45 texture { T_Grnt0a } } // T_Grnt0a
sphere { <9, -2, 0>, 0.45 texture { T_Grnt1a } } // T_Grnt1a
sphere { <10, -2, 0>, 0.45 texture { T_Grnt2a } } // T_Grnt2a
sphere { <0, -3, 0>, 0.45 texture { T_Grnt3a } } // T_Grnt3a
sphere { <1, -3, 0>, 0.45 texture { T_Grnt4a } } // T_Grnt4a
sphere { <2, -3, 0>, 0.45 texture { T_Grnt5a } } // T_Grnt5a
sphere { <3, -3, 0>, 0.45 texture { T_Grnt6a } } // T_Grnt6a
sphere { <4, -3, 0>, 0.45 texture { T_Grnt7a } } // T_Grnt7a
sphere { <5, -3, 0>, 0.45 texture { T_Grnt8a } } // T_Grnt8a
sphere { <6, -3, 0>, 0.45 texture { T_Grnt9a } } // T_Grnt9a
sphere { <7, -3, 0>, 0.45 texture { T_Grnt10a } } // T_Grnt10a
sphere { <8, -3, 0>, 0.45 texture { T_Grnt11a } } // T_Grnt11a
sphere { <9, -3, 0>, 0.45 texture { T_Grnt12a } } // T_Grnt12a
sphere { <10, -3, 0>, 0.45 texture { T_Grnt13a } } // T_Grnt13a
sphere { <0, -4, 0>, 0.45 texture { T_Grnt14a } } // T_Grnt14a
sphere { <1, -4, 0>, 0.45 texture { T_Grnt15a } } // T_Grnt15a
sphere { <2, -4, 0>, 0.45 texture { T_Grnt16a } } // T_Grnt16a
sphere { <3, -4, 0>, 0.45 texture { T_Grnt17a } } // T_Grnt17a
sphere { <4, -4, 0>, 0.45 texture { T_Grnt18a } } // T_Grnt18a
sphere { <5, -4, 0>, 0.45 texture { T_Grnt19a } } // T_Grnt19a
sphere { <6, -4, 0>, 0.45 texture { T_Grnt20a } } // T_Grnt20a
sphere { <7, -4, 0>, 0.45 texture { T_Grnt21a } } // T_Grnt21a
sphere { <8, -4, 0>, 0.45 texture { T_Grnt22a } } // T_Grnt22a
sphere { <9, -4, 0>, 0.45 texture { T_Grnt23a } } // T_Grnt23a
sphere { <10, -4, 0>, 0.45 texture { T_Grnt24a } } // T_Grnt24a
sphere { <0, -5, 0>, 0.45 texture { T_Crack1 } } // T_Crack1
sphere { <1, -5, 0>, 0.45 texture { T_Crack2 } } // T_Crack2
sphere { <2, -5, 0>, 0.45 texture { T_Crack3 } } // T_Crack3
sphere { <3, -5, 0>, 0.45 texture { T_Crack4 } } // T_Crack4
sphere { <4, -5, 0>, 0.45 texture { T_Stone1 } } // T_Stone1
sphere { <5, -5, 0>, 0.45 texture { T_Stone2 } } // T_Stone2
sphere { <6, -5, 0>, 0.45 texture { T_Stone3 } } // T_Stone3
sphere { <7, -5, 0>, 0.45 texture { T_Stone4 } } // T_Stone4
sphere { <8, -5, 0>, 0.45 texture { T_Stone5 } } // T_Stone5
sphere { <9, -5, 0>, 0.45 texture { T_Stone6 } } // T_Stone6
sphere { <10, -5, 0>, 0.45 texture { T_Stone7 } } // T_Stone7
sphere { <0, -6, 0>, 0.45 texture { T_Stone8 } } // T_Stone8
sphere { <1, -6, 0>, 0.45 texture { T_Stone9 } } // T_Stone9
sphere { <2, -6, 0>, 0.45 texture { T_Stone10 } } // T_Stone10
sphere { <3, -6, 0>, 0.45 texture { T_Stone11 } } // T_Stone11
sphere { <4, -6, 0>, 0.45 texture { T_Stone12 } } // T_Stone12
sphere { <5, -6, 0>, 0.45 texture { T_Stone13 } } // T_Stone13
sphere { <6, -6, 0>, 0.45 texture { T_Stone14 } } // T_Stone14
sphere { <7, -6, 0>, 0.45 texture { T_Stone15 } } // T_Stone15
sphere { <8, -6, 0>, 0.45 texture { T_Stone16 } } // T_Stone16
sphere { <9, -6, 0>, 0.45 texture { T_Stone17 } } // T_Stone17
sphere { <10, -6, 0>, 0.45 texture { T_Stone18 } } // T_Stone18
sphere { <0, -7, 0>, 0.45 texture { T_Stone19 } } // T_Stone19
sphere { <1, -7, 0>, 0.45 texture { T_Stone20 } } // T_Stone20
sphere { <2, -7, 0>, 0.45 texture { T_Stone21 } } // T_Stone21
sphere { <3, -7, 0>, 0.45 texture { T_Stone22 } } // T_Stone22
sphere { <4, -7, 0>, 0.45 texture { T_Stone23 } } // T_Stone23
sphere { <5, -7, 0>, 0.45 texture { T_Stone24 } } // T_Stone24
