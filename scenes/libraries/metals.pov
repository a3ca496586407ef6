// Every texture, pigment, normal, finish, material and interior that metals.inc
// declares, one ball each, in declaration order from the top left, row by row.
// Made by scenes/libraries/generate.py; the names are listed in README.md.
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 10 }
#include "colors.inc"
#include "metals.inc"
background { rgb <0.35, 0.38, 0.45> }
camera { location <5.5, -4.0, -60.0> look_at <5.5, -4.0, 0> angle 11.421186 right x*image_width/image_height }
light_source { <-40, 60, -80> color rgb 1 }
light_source { <60, 20, -60> color rgb 0.35 shadowless }
// A checkered wall behind the balls, for what they reflect and let through.
plane { z, 1 pigment { checker rgb 0.25 rgb 0.45 scale 0.5 } }
sphere { <0, 0, 0>, 0.45 pigment { rgb <0.8, 0.45, 0.2> } finish { F_MetalA } } // F_MetalA
sphere { <1, 0, 0>, 0.45 pigment { rgb <0.8, 0.45, 0.2> } finish { F_MetalB } } // F_MetalB
sphere { <2, 0, 0>, 0.45 pigment { rgb <0.8, 0.45, 0.2> } finish { F_MetalC } } // F_MetalC
sphere { <3, 0, 0>, 0.45 pigment { rgb <0.8, 0.45, 0.2> } finish { F_MetalD } } // F_MetalD
sphere { <4, 0, 0>, 0.45 pigment { rgb <0.8, 0.45, 0.2> } finish { F_MetalE } } // F_MetalE
sphere { <5, 0, 0>, 0.45 texture { T_Brass_1A } } // T_Brass_1A
sphere { <6, 0, 0>, 0.45 texture { T_Brass_1B } } // T_Brass_1B
sphere { <7, 0, 0>, 0.45 texture { T_Brass_1C } } // T_Brass_1C
sphere { <8, 0, 0>, 0.45 texture { T_Brass_1D } } // T_Brass_1D
sphere { <9, 0, 0>, 0.45 texture { T_Brass_1E } } // T_Brass_1E
sphere { <10, 0, 0>, 0.45 texture { T_Brass_2A } } // T_Brass_2A
sphere { <11, 0, 0>, 0.45 texture { T_Brass_2B } } // T_Brass_2B
sphere { <0, -1, 0>, 0.45 texture { T_Brass_2C } } // T_Brass_2C
sphere { <1, -1, 0>, 0.45 texture { T_Brass_2D } } // T_Brass_2D
sphere { <2, -1, 0>, 0.45 texture { T_Brass_2E } } // T_Brass_2E
sphere { <3, -1, 0>, 0.45 texture { T_Brass_3A } } // T_Brass_3A
sphere { <4, -1, 0>, 0.45 texture { T_Brass_3B } } // T_Brass_3B
sphere { <5, -1, 0>, 0.45 texture { T_Brass_3C } } // T_Brass_3C
sphere { <6, -1, 0>, 0.45 texture { T_Brass_3D } } // T_Brass_3D
sphere { <7, -1, 0>, 0.45 texture { T_Brass_3E } } // T_Brass_3E
sphere { <8, -1, 0>, 0.45 texture { T_Brass_4A } } // T_Brass_4A
sphere { <9, -1, 0>, 0.45 texture { T_Brass_4B } } // T_Brass_4B
sphere { <10, -1, 0>, 0.45 texture { T_Brass_4C } } // T_Brass_4C
sphere { <11, -1, 0>, 0.45 texture { T_Brass_4D } } // T_Brass_4D
sphere { <0, -2, 0>, 0.45 texture { T_Brass_4E } } // T_Brass_4E
sphere { <1, -2, 0>, 0.45 texture { T_Brass_5A } } // T_Brass_5A
sphere { <2, -2, 0>, 0.45 texture { T_Brass_5B } } // T_Brass_5B
sphere { <3, -2, 0>, 0.45 texture { T_Brass_5C } } // T_Brass_5C
sphere { <4, -2, 0>, 0.45 texture { T_Brass_5D } } // T_Brass_5D
sphere { <5, -2, 0>, 0.45 texture { T_Brass_5E } } // T_Brass_5E
sphere { <6, -2, 0>, 0.45 texture { T_Copper_1A } } // T_Copper_1A
sphere { <7, -2, 0>, 0.45 texture { T_Copper_1B } } // T_Copper_1B
sphere { <8, -2, 0>, 0.45 texture { T_Copper_1C } } // T_Copper_1C
sphere { <9, -2, 0>, 0.45 texture { T_Copper_1D } } // T_Copper_1D
sphere { <10, -2, 0>, 0.45 texture { T_Copper_1E } } // T_Copper_1E
sphere { <11, -2, 0>, 0.45 texture { T_Copper_2A } } // T_Copper_2A
sphere { <0, -3, 0>, 0.45 texture { T_Copper_2B } } // T_Copper_2B
sphere { <1, -3, 0>, 0.45 texture { T_Copper_2C } } // T_Copper_2C
sphere { <2, -3, 0>, 0.45 texture { T_Copper_2D } } // T_Copper_2D
sphere { <3, -3, 0>, 0.45 texture { T_Copper_2E } } // T_Copper_2E
sphere { <4, -3, 0>, 0.45 texture { T_Copper_3A } } // T_Copper_3A
sphere { <5, -3, 0>, 0.45 texture { T_Copper_3B } } // T_Copper_3B
sphere { <6, -3, 0>, 0.45 texture { T_Copper_3C } } // T_Copper_3C
sphere { <7, -3, 0>, 0.45 texture { T_Copper_3D } } // T_Copper_3D
sphere { <8, -3, 0>, 0.45 texture { T_Copper_3E } } // T_Copper_3E
sphere { <9, -3, 0>, 0.45 texture { T_Copper_4A } } // T_Copper_4A
sphere { <10, -3, 0>, 0.45 texture { T_Copper_4B } } // T_Copper_4B
sphere { <11, -3, 0>, 0.45 texture { T_Copper_4C } } // T_Copper_4C
sphere { <0, -4, 0>, 0.45 texture { T_Copper_4D } } // T_Copper_4D
sphere { <1, -4, 0>, 0.45 texture { T_Copper_4E } } // T_Copper_4E
sphere { <2, -4, 0>, 0.45 texture { T_Copper_5A } } // T_Copper_5A
sphere { <3, -4, 0>, 0.45 texture { T_Copper_5B } } // T_Copper_5B
sphere { <4, -4, 0>, 0.45 texture { T_Copper_5C } } // T_Copper_5C
sphere { <5, -4, 0>, 0.45 texture { T_Copper_5D } } // T_Copper_5D
sphere { <6, -4, 0>, 0.45 texture { T_Copper_5E } } // T_Copper_5E
sphere { <7, -4, 0>, 0.45 texture { T_Chrome_1A } } // T_Chrome_1A
sphere { <8, -4, 0>, 0.45 texture { T_Chrome_1B } } // T_Chrome_1B
sphere { <9, -4, 0>, 0.45 texture { T_Chrome_1C } } // T_Chrome_1C
sphere { <10, -4, 0>, 0.45 texture { T_Chrome_1D } } // T_Chrome_1D
sphere { <11, -4, 0>, 0.45 texture { T_Chrome_1E } } // T_Chrome_1E
sphere { <0, -5, 0>, 0.45 texture { T_Chrome_2A } } // T_Chrome_2A
sphere { <1, -5, 0>, 0.45 texture { T_Chrome_2B } } // T_Chrome_2B
sphere { <2, -5, 0>, 0.45 texture { T_Chrome_2C } } // T_Chrome_2C
sphere { <3, -5, 0>, 0.45 texture { T_Chrome_2D } } // T_Chrome_2D
sphere { <4, -5, 0>, 0.45 texture { T_Chrome_2E } } // T_Chrome_2E
sphere { <5, -5, 0>, 0.45 texture { T_Chrome_3A } } // T_Chrome_3A
sphere { <6, -5, 0>, 0.45 texture { T_Chrome_3B } } // T_Chrome_3B
sphere { <7, -5, 0>, 0.45 texture { T_Chrome_3C } } // T_Chrome_3C
sphere { <8, -5, 0>, 0.45 texture { T_Chrome_3D } } // T_Chrome_3D
sphere { <9, -5, 0>, 0.45 texture { T_Chrome_3E } } // T_Chrome_3E
sphere { <10, -5, 0>, 0.45 texture { T_Chrome_4A } } // T_Chrome_4A
sphere { <11, -5, 0>, 0.45 texture { T_Chrome_4B } } // T_Chrome_4B
sphere { <0, -6, 0>, 0.45 texture { T_Chrome_4C } } // T_Chrome_4C
sphere { <1, -6, 0>, 0.45 texture { T_Chrome_4D } } // T_Chrome_4D
sphere { <2, -6, 0>, 0.45 texture { T_Chrome_4E } } // T_Chrome_4E
sphere { <3, -6, 0>, 0.45 texture { T_Chrome_5A } } // T_Chrome_5A
sphere { <4, -6, 0>, 0.45 texture { T_Chrome_5B } } // T_Chrome_5B
sphere { <5, -6, 0>, 0.45 texture { T_Chrome_5C } } // T_Chrome_5C
sphere { <6, -6, 0>, 0.45 texture { T_Chrome_5D } } // T_Chrome_5D
sphere { <7, -6, 0>, 0.45 texture { T_Chrome_5E } } // T_Chrome_5E
sphere { <8, -6, 0>, 0.45 texture { T_Silver_1A } } // T_Silver_1A
sphere { <9, -6, 0>, 0.45 texture { T_Silver_1B } } // T_Silver_1B
sphere { <10, -6, 0>, 0.45 texture { T_Silver_1C } } // T_Silver_1C
sphere { <11, -6, 0>, 0.45 texture { T_Silver_1D } } // T_Silver_1D
sphere { <0, -7, 0>, 0.45 texture { T_Silver_1E } } // T_Silver_1E
sphere { <1, -7, 0>, 0.45 texture { T_Silver_2A } } // T_Silver_2A
sphere { <2, -7, 0>, 0.45 texture { T_Silver_2B } } // T_Silver_2B
sphere { <3, -7, 0>, 0.45 texture { T_Silver_2C } } // T_Silver_2C
sphere { <4, -7, 0>, 0.45 texture { T_Silver_2D } } // T_Silver_2D
sphere { <5, -7, 0>, 0.45 texture { T_Silver_2E } } // T_Silver_2E
sphere { <6, -7, 0>, 0.45 texture { T_Silver_3A } } // T_Silver_3A
sphere { <7, -7, 0>, 0.45 texture { T_Silver_3B } } // T_Silver_3B
sphere { <8, -7, 0>, 0.45 texture { T_Silver_3C } } // T_Silver_3C
sphere { <9, -7, 0>, 0.45 texture { T_Silver_3D } } // T_Silver_3D
sphere { <10, -7, 0>, 0.45 texture { T_Silver_3E } } // T_Silver_3E
sphere { <11, -7, 0>, 0.45 texture { T_Silver_4A } } // T_Silver_4A
sphere { <0, -8, 0>, 0.45 texture { T_Silver_4B } } // T_Silver_4B
sphere { <1, -8, 0>, 0.45 texture { T_Silver_4C } } // T_Silver_4C
sphere { <2, -8, 0>, 0.45 texture { T_Silver_4D } } // T_Silver_4D
sphere { <3, -8, 0>, 0.45 texture { T_Silver_4E } } // T_Silver_4E
sphere { <4, -8, 0>, 0.45 texture { T_Silver_5A } } // T_Silver_5A
sphere { <5, -8, 0>, 0.45 texture { T_Silver_5B } } // T_Silver_5B
sphere { <6, -8, 0>, 0.45 texture { T_Silver_5C } } // T_Silver_5C
sphere { <7, -8, 0>, 0.45 texture { T_Silver_5D } } // T_Silver_5D
sphere { <8, -8, 0>, 0.45 texture { T_Silver_5E } } // T_Silver_5E
