// Every texture, pigment, normal, finish, material and interior that golds.inc
// declares, one ball each, in declaration order from the top left, row by row.
// Made by scenes/libraries/generate.py; the names are listed in README.md.
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 10 }
#include "colors.inc"
#include "golds.inc"
background { rgb <0.35, 0.38, 0.45> }
camera { location <4.0, -3.0, -60.0> look_at <4.0, -3.0, 0> angle 8.894770 right x*image_width/image_height }
light_source { <-40, 60, -80> color rgb 1 }
light_source { <60, 20, -60> color rgb 0.35 shadowless }
// A checkered wall behind the balls, for what they reflect and let through.
plane { z, 1 pigment { checker rgb 0.25 rgb 0.45 scale 0.5 } }
sphere { <0, 0, 0>, 0.45 pigment { rgb <0.8, 0.45, 0.2> } finish { F_MetalA } } // F_MetalA
sphere { <1, 0, 0>, 0.45 pigment { rgb <0.8, 0.45, 0.2> } finish { F_MetalB } } // F_MetalB
sphere { <2, 0, 0>, 0.45 pigment { rgb <0.8, 0.45, 0.2> } finish { F_MetalC } } // F_MetalC
sphere { <3, 0, 0>, 0.45 pigment { rgb <0.8, 0.45, 0.2> } finish { F_MetalD } } // F_MetalD
sphere { <4, 0, 0>, 0.45 pigment { rgb <0.8, 0.45, 0.2> } finish { F_MetalE } } // F_MetalE
sphere { <5, 0, 0>, 0.45 texture { T_Gold_1A } } // T_Gold_1A
sphere { <6, 0, 0>, 0.45 texture { T_Gold_1B } } // T_Gold_1B
sphere { <7, 0, 0>, 0.45 texture { T_Gold_1C } } // T_Gold_1C
sphere { <8, 0, 0>, 0.45 texture { T_Gold_1D } } // T_Gold_1D
sphere { <0, -1, 0>, 0.45 texture { T_Gold_1E } } // T_Gold_1E
sphere { <1, -1, 0>, 0.45 texture { T_Gold_2A } } // T_Gold_2A
sphere { <2, -1, 0>, 0.45 texture { T_Gold_2B } } // T_Gold_2B
sphere { <3, -1, 0>, 0.45 texture { T_Gold_2C } } // T_Gold_2C
sphere { <4, -1, 0>, 0.45 texture { T_Gold_2D } } // T_Gold_2D
sphere { <5, -1, 0>, 0.45 texture { T_Gold_2E } } // T_Gold_2E
sphere { <6, -1, 0>, 0.45 texture { T_Gold_3A } } // T_Gold_3A
sphere { <7, -1, 0>, 0.45 texture { T_Gold_3B } } // T_Gold_3B
sphere { <8, -1, 0>, 0.45 texture { T_Gold_3C } } // T_Gold_3C
sphere { <0, -2, 0>, 0.45 texture { T_Gold_3D } } // T_Gold_3D
sphere { <1, -2, 0>, 0.45 texture { T_Gold_3E } } // T_Gold_3E
sphere { <2, -2, 0>, 0.45 texture { T_Gold_4A } } // T_Gold_4A
sphere { <3, -2, 0>, 0.45 texture { T_Gold_4B } } // T_Gold_4B
sphere { <4, -2, 0>, 0.45 texture { T_Gold_4C } } // T_Gold_4C
sphere { <5, -2, 0>, 0.45 texture { T_Gold_4D } } // T_Gold_4D
sphere { <6, -2, 0>, 0.45 texture { T_Gold_4E } } // T_Gold_4E
sphere { <7, -2, 0>, 0.45 texture { T_Gold_5A } } // T_Gold_5A
sphere { <8, -2, 0>, 0.45 texture { T_Gold_5B } } // T_Gold_5B
sphere { <0, -3, 0>, 0.45 texture { T_Gold_5C } } // T_Gold_5C
sphere { <1, -3, 0>, 0.45 texture { T_Gold_5D } } // T_Gold_5D
sphere { <2, -3, 0>, 0.45 texture { T_Gold_5E } } // T_Gold_5E
sphere { <3, -3, 0>, 0.45 texture { T01 } } // T01
sphere { <4, -3, 0>, 0.45 texture { T02 } } // T02
sphere { <5, -3, 0>, 0.45 texture { T03 } } // T03
sphere { <6, -3, 0>, 0.45 texture { T04 } } // T04
sphere { <7, -3, 0>, 0.45 texture { T05 } } // T05
sphere { <8, -3, 0>, 0.45 texture { T06 } } // T06
sphere { <0, -4, 0>, 0.45 texture { T07 } } // T07
sphere { <1, -4, 0>, 0.45 texture { T08 } } // T08
sphere { <2, -4, 0>, 0.45 texture { T09 } } // T09
sphere { <3, -4, 0>, 0.45 texture { T10 } } // T10
sphere { <4, -4, 0>, 0.45 texture { T11 } } // T11
sphere { <5, -4, 0>, 0.45 texture { T12 } } // T12
sphere { <6, -4, 0>, 0.45 texture { T13 } } // T13
sphere { <7, -4, 0>, 0.45 texture { T14 } } // T14
sphere { <8, -4, 0>, 0.45 texture { T15 } } // T15
sphere { <0, -5, 0>, 0.45 texture { T16 } } // T16
sphere { <1, -5, 0>, 0.45 texture { T17 } } // T17
sphere { <2, -5, 0>, 0.45 texture { T18 } } // T18
sphere { <3, -5, 0>, 0.45 texture { T19 } } // T19
sphere { <4, -5, 0>, 0.45 texture { T20 } } // T20
sphere { <5, -5, 0>, 0.45 texture { T21 } } // T21
sphere { <6, -5, 0>, 0.45 texture { T22 } } // T22
sphere { <7, -5, 0>, 0.45 texture { T23 } } // T23
sphere { <8, -5, 0>, 0.45 texture { T24 } } // T24
sphere { <0, -6, 0>, 0.45 texture { T25 } } // T25
