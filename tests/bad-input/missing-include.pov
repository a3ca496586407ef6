#version 3.7;
global_settings { assumed_gamma 1 }
#include "no-such-file.inc"
sphere { 0, 1 }
