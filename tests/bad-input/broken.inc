// Included by error-in-include.pov.
#declare Size = 1;
sphere { 0, Size pigment { rgb <1, 0, 0 } }
