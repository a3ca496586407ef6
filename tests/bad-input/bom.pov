#version 3.7;
global_settings { assumed_gamma 1 }
#include "bom.inc"
sphere { 0, Size }
