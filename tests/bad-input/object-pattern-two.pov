#version 3.7;
global_settings { assumed_gamma 1 }
camera { location -3*z look_at 0 }
light_source { <5, 5, -5> rgb 1 }
// two objects in an object pattern
sphere { 0, 1 pigment { object { sphere { 0, 0.5 } box { -0.5, 0.5 } rgb 1 rgb 0 } } }
