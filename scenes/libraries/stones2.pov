// Every texture, pigment, normal, finish, material and interior that stones2.inc
// declares, one ball each, in declaration order from the top left, row by row.
// Made by scenes/libraries/generate.py; the names are listed in README.md.
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 10 }
#include "colors.inc"
#include "stones2.inc"
background { rgb <0.35, 0.38, 0.45> }
camera { location <2.5, -1.5, -60.0> look_at <2.5, -1.5, 0> angle 5.724810 right x*image_width/image_height }
light_source { <-40, 60, -80> color rgb 1 }
light_source { <60, 20, -60> color rgb 0.35 shadowless }
// A checkered wall behind the balls, for what they reflect and let through.
plane { z, 1 pigment { checker rgb 0.25 rgb 0.45 scale 0.5 } }
sphere { <0, 0, 0>, 0.45 texture { T_Stone25 } } // T_Stone25
sphere { <1, 0, 0>, 0.45 texture { T_Stone26 } } // T_Stone26
sphere { <2, 0, 0>, 0.45 texture { T_Stone27 } } // T_Stone27
sphere { <3, 0, 0>, 0.45 texture { T_Stone28 } } // T_Stone28
sphere { <4, 0, 0>, 0.45 texture { T_Stone29 } } // T_Stone29
sphere { <5, 0, 0>, 0.45 texture { T_Stone30 } } // T_Stone30
sphere { <0, -1, 0>, 0.45 texture { T_Stone31 } } // T_Stone31
sphere { <1, -1, 0>, 0.45 texture { T_Stone32 } } // T_Stone32
sphere { <2, -1, 0>, 0.45 texture { T_Stone33 } } // T_Stone33
sphere { <3, -1, 0>, 0.45 texture { T_Stone34 } } // T_Stone34
sphere { <4, -1, 0>, 0.45 texture { T_Stone35 } } // T_Stone35
sphere { <5, -1, 0>, 0.45 texture { T_Stone36 } } // T_Stone36
sphere { <0, -2, 0>, 0.45 texture { T_Stone37 } } // T_Stone37
sphere { <1, -2, 0>, 0.45 texture { T_Stone38 } } // T_Stone38
sphere { <2, -2, 0>, 0.45 texture { T_Stone39 } } // T_Stone39
sphere { <3, -2, 0>, 0.45 texture { T_Stone40 } } // T_Stone40
sphere { <4, -2, 0>, 0.45 texture { T_Stone41 } } // T_Stone41
sphere { <5, -2, 0>, 0.45 texture { T_Stone42 } } // T_Stone42
sphere { <0, -3, 0>, 0.45 texture { T_Stone43 } } // T_Stone43
sphere { <1, -3, 0>, 0.45 texture { T_Stone44 } } // T_Stone44
