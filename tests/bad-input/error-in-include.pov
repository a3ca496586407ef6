#version 3.7;
global_settings { assumed_gamma 1 }
#include "broken.inc"
sphere { 0, 1 }
