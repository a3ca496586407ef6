// This file and bom.inc begin with a UTF-8 byte order mark (EF BB BF), which POV-Ray skips.
#version 3.7;
global_settings { assumed_gamma 1 }
#include "bom.inc"
camera { location <0, 1, -4> look_at 0 }
light_source { <-3, 5, -4> rgb 1 }
sphere { 0, 1 pigment { Bom_Colour } finish { phong 0.5 } }
