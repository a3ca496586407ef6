#version 3.7;
global_settings { assumed_gamma 1 }
// Kugel mit Durchmesser 2 µm, café
sphere { 0, 1 pigment { rgb 1 } } /* été */
