#version 3.7;
global_settings { assumed_gamma 1 }
rainbow { angle 42.5 width 5 direction z falloff_angle 90 arc_angle 60 }
