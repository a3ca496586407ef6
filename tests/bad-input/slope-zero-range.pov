#version 3.7;
global_settings { assumed_gamma 1 }
camera { location -3*z look_at 0 }
light_source { <5, 5, -5> rgb 1 }
// a slope range of zero width: POV-Ray warns and ignores it
sphere { 0, 1 pigment { slope { y, 0.5, 0.5 } } }
