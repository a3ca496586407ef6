// Every texture, pigment, normal, finish, material and interior that glass.inc
// declares, one ball each, in declaration order from the top left, row by row.
// Made by scenes/libraries/generate.py; the names are listed in README.md.
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 10 }
#include "colors.inc"
#include "glass.inc"
background { rgb <0.35, 0.38, 0.45> }
camera { location <2.0, -1.5, -60.0> look_at <2.0, -1.5, 0> angle 5.089609 right x*image_width/image_height }
light_source { <-40, 60, -80> color rgb 1 }
light_source { <60, 20, -60> color rgb 0.35 shadowless }
// A checkered wall behind the balls, for what they reflect and let through.
plane { z, 1 pigment { checker rgb 0.25 rgb 0.45 scale 0.5 } }
sphere { <0, 0, 0>, 0.45 pigment { rgb <0.8, 0.45, 0.2> } finish { F_Glass5 } } // F_Glass5
sphere { <1, 0, 0>, 0.45 pigment { rgb <0.8, 0.45, 0.2> } finish { F_Glass6 } } // F_Glass6
sphere { <2, 0, 0>, 0.45 pigment { rgb <0.8, 0.45, 0.2> } finish { F_Glass7 } } // F_Glass7
sphere { <3, 0, 0>, 0.45 pigment { rgb <0.8, 0.45, 0.2> } finish { F_Glass8 } } // F_Glass8
sphere { <4, 0, 0>, 0.45 pigment { rgb <0.8, 0.45, 0.2> } finish { F_Glass9 } } // F_Glass9
sphere { <0, -1, 0>, 0.45 pigment { rgb <0.8, 0.45, 0.2> } finish { F_Glass10 } } // F_Glass10
sphere { <1, -1, 0>, 0.45 pigment { rgbf <1, 1, 1, 0.95> } interior { I_Glass1 } } // I_Glass1
sphere { <2, -1, 0>, 0.45 pigment { rgbf <1, 1, 1, 0.95> } interior { I_Glass2 } } // I_Glass2
sphere { <3, -1, 0>, 0.45 pigment { rgbf <1, 1, 1, 0.95> } interior { I_Glass3 } } // I_Glass3
sphere { <4, -1, 0>, 0.45 pigment { rgbf <1, 1, 1, 0.95> } interior { I_Glass4 } } // I_Glass4
sphere { <0, -2, 0>, 0.45 pigment { rgbf <1, 1, 1, 0.95> } interior { I_Glass_Fade_Sqr1 } } // I_Glass_Fade_Sqr1
sphere { <1, -2, 0>, 0.45 pigment { rgbf <1, 1, 1, 0.95> } interior { I_Glass_Fade_Exp1 } } // I_Glass_Fade_Exp1
sphere { <2, -2, 0>, 0.45 pigment { rgbf <1, 1, 1, 0.95> } interior { I_Glass_Fade_Exp2 } } // I_Glass_Fade_Exp2
sphere { <3, -2, 0>, 0.45 pigment { rgbf <1, 1, 1, 0.95> } interior { I_Glass_Fade_Exp3 } } // I_Glass_Fade_Exp3
sphere { <4, -2, 0>, 0.45 pigment { rgbf <1, 1, 1, 0.95> } interior { I_Glass_Dispersion1 } } // I_Glass_Dispersion1
sphere { <0, -3, 0>, 0.45 pigment { rgbf <1, 1, 1, 0.95> } interior { I_Glass_Dispersion2 } } // I_Glass_Dispersion2
sphere { <1, -3, 0>, 0.45 pigment { rgbf <1, 1, 1, 0.95> } interior { I_Glass_Caustics1 } } // I_Glass_Caustics1
sphere { <2, -3, 0>, 0.45 pigment { rgbf <1, 1, 1, 0.95> } interior { I_Glass_Caustics2 } } // I_Glass_Caustics2
