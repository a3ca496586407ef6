// Every texture, pigment, normal, finish, material and interior that woods.inc
// declares, one ball each, in declaration order from the top left, row by row.
// Made by scenes/libraries/generate.py; the names are listed in README.md.
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 10 }
#include "colors.inc"
#include "woods.inc"
background { rgb <0.35, 0.38, 0.45> }
camera { location <4.5, -3.5, -60.0> look_at <4.5, -3.5, 0> angle 10.159216 right x*image_width/image_height }
light_source { <-40, 60, -80> color rgb 1 }
light_source { <60, 20, -60> color rgb 0.35 shadowless }
// A checkered wall behind the balls, for what they reflect and let through.
plane { z, 1 pigment { checker rgb 0.25 rgb 0.45 scale 0.5 } }
sphere { <0, 0, 0>, 0.45 pigment { P_WoodGrain1A } } // P_WoodGrain1A
sphere { <1, 0, 0>, 0.45 pigment { P_WoodGrain1B } } // P_WoodGrain1B
sphere { <2, 0, 0>, 0.45 pigment { P_WoodGrain2A } } // P_WoodGrain2A
sphere { <3, 0, 0>, 0.45 pigment { P_WoodGrain2B } } // P_WoodGrain2B
sphere { <4, 0, 0>, 0.45 pigment { P_WoodGrain3A } } // P_WoodGrain3A
sphere { <5, 0, 0>, 0.45 pigment { P_WoodGrain3B } } // P_WoodGrain3B
sphere { <6, 0, 0>, 0.45 pigment { P_WoodGrain4A } } // P_WoodGrain4A
sphere { <7, 0, 0>, 0.45 pigment { P_WoodGrain4B } } // P_WoodGrain4B
sphere { <8, 0, 0>, 0.45 pigment { P_WoodGrain5A } } // P_WoodGrain5A
sphere { <9, 0, 0>, 0.45 pigment { P_WoodGrain5B } } // P_WoodGrain5B
sphere { <0, -1, 0>, 0.45 pigment { P_WoodGrain6A } } // P_WoodGrain6A
sphere { <1, -1, 0>, 0.45 pigment { P_WoodGrain6B } } // P_WoodGrain6B
sphere { <2, -1, 0>, 0.45 pigment { P_WoodGrain7A } } // P_WoodGrain7A
sphere { <3, -1, 0>, 0.45 pigment { P_WoodGrain7B } } // P_WoodGrain7B
sphere { <4, -1, 0>, 0.45 pigment { P_WoodGrain8A } } // P_WoodGrain8A
sphere { <5, -1, 0>, 0.45 pigment { P_WoodGrain8B } } // P_WoodGrain8B
sphere { <6, -1, 0>, 0.45 pigment { P_WoodGrain9A } } // P_WoodGrain9A
sphere { <7, -1, 0>, 0.45 pigment { P_WoodGrain9B } } // P_WoodGrain9B
sphere { <8, -1, 0>, 0.45 pigment { P_WoodGrain10A } } // P_WoodGrain10A
sphere { <9, -1, 0>, 0.45 pigment { P_WoodGrain10B } } // P_WoodGrain10B
sphere { <0, -2, 0>, 0.45 pigment { P_WoodGrain11A } } // P_WoodGrain11A
sphere { <1, -2, 0>, 0.45 pigment { P_WoodGrain11B } } // P_WoodGrain11B
sphere { <2, -2, 0>, 0.45 pigment { P_WoodGrain12A } } // P_WoodGrain12A
sphere { <3, -2, 0>, 0.45 pigment { P_WoodGrain12B } } // P_WoodGrain12B
sphere { <4, -2, 0>, 0.45 pigment { P_WoodGrain13A } } // P_WoodGrain13A
sphere { <5, -2, 0>, 0.45 pigment { P_WoodGrain13B } } // P_WoodGrain13B
sphere { <6, -2, 0>, 0.45 pigment { P_WoodGrain14A } } // P_WoodGrain14A
sphere { <7, -2, 0>, 0.45 pigment { P_WoodGrain14B } } // P_WoodGrain14B
sphere { <8, -2, 0>, 0.45 pigment { P_WoodGrain15A } } // P_WoodGrain15A
sphere { <9, -2, 0>, 0.45 pigment { P_WoodGrain15B } } // P_WoodGrain15B
sphere { <0, -3, 0>, 0.45 pigment { P_WoodGrain16A } } // P_WoodGrain16A
sphere { <1, -3, 0>, 0.45 pigment { P_WoodGrain16B } } // P_WoodGrain16B
sphere { <2, -3, 0>, 0.45 pigment { P_WoodGrain17A } } // P_WoodGrain17A
sphere { <3, -3, 0>, 0.45 pigment { P_WoodGrain17B } } // P_WoodGrain17B
sphere { <4, -3, 0>, 0.45 pigment { P_WoodGrain18A } } // P_WoodGrain18A
sphere { <5, -3, 0>, 0.45 pigment { P_WoodGrain18B } } // P_WoodGrain18B
sphere { <6, -3, 0>, 0.45 pigment { P_WoodGrain19A } } // P_WoodGrain19A
sphere { <7, -3, 0>, 0.45 pigment { P_WoodGrain19B } } // P_WoodGrain19B
sphere { <8, -3, 0>, 0.45 texture { T_Wood1 } } // T_Wood1
sphere { <9, -3, 0>, 0.45 texture { T_Wood2 } } // T_Wood2
sphere { <0, -4, 0>, 0.45 texture { T_Wood3 } } // T_Wood3
sphere { <1, -4, 0>, 0.45 texture { T_Wood4 } } // T_Wood4
sphere { <2, -4, 0>, 0.45 texture { T_Wood5 } } // T_Wood5
sphere { <3, -4, 0>, 0.45 texture { T_Wood6 } } // T_Wood6
sphere { <4, -4, 0>, 0.45 texture { T_Wood7 } } // T_Wood7
sphere { <5, -4, 0>, 0.45 texture { T_Wood8 } } // T_Wood8
sphere { <6, -4, 0>, 0.45 texture { T_Wood9 } } // T_Wood9
sphere { <7, -4, 0>, 0.45 texture { T_Wood10 } } // T_Wood10
sphere { <8, -4, 0>, 0.45 texture { T_Wood11 } } // T_Wood11
sphere { <9, -4, 0>, 0.45 texture { T_Wood12 } } // T_Wood12
sphere { <0, -5, 0>, 0.45 texture { T_Wood13 } } // T_Wood13
sphere { <1, -5, 0>, 0.45 texture { T_Wood14 } } // T_Wood14
sphere { <2, -5, 0>, 0.45 texture { T_Wood15 } } // T_Wood15
sphere { <3, -5, 0>, 0.45 texture { T_Wood16 } } // T_Wood16
sphere { <4, -5, 0>, 0.45 texture { T_Wood17 } } // T_Wood17
sphere { <5, -5, 0>, 0.45 texture { T_Wood18 } } // T_Wood18
sphere { <6, -5, 0>, 0.45 texture { T_Wood19 } } // T_Wood19
sphere { <7, -5, 0>, 0.45 texture { T_Wood20 } } // T_Wood20
sphere { <8, -5, 0>, 0.45 texture { T_Wood21 } } // T_Wood21
sphere { <9, -5, 0>, 0.45 texture { T_Wood22 } } // T_Wood22
sphere { <0, -6, 0>, 0.45 texture { T_Wood23 } } // T_Wood23
sphere { <1, -6, 0>, 0.45 texture { T_Wood24 } } // T_Wood24
sphere { <2, -6, 0>, 0.45 texture { T_Wood25 } } // T_Wood25
sphere { <3, -6, 0>, 0.45 texture { T_Wood26 } } // T_Wood26
sphere { <4, -6, 0>, 0.45 texture { T_Wood27 } } // T_Wood27
sphere { <5, -6, 0>, 0.45 texture { T_Wood28 } } // T_Wood28
sphere { <6, -6, 0>, 0.45 texture { T_Wood29 } } // T_Wood29
sphere { <7, -6, 0>, 0.45 texture { T_Wood30 } } // T_Wood30
sphere { <8, -6, 0>, 0.45 texture { T_Wood31 } } // T_Wood31
sphere { <9, -6, 0>, 0.45 texture { T_Wood32 } } // T_Wood32
sphere { <0, -7, 0>, 0.45 texture { T_Wood33 } } // T_Wood33
sphere { <1, -7, 0>, 0.45 texture { T_Wood34 } } // T_Wood34
sphere { <2, -7, 0>, 0.45 texture { T_Wood35 } } // T_Wood35
