#version 3.7;
global_settings { assumed_gamma 1 }
camera { location -3*z look_at 0 }
light_source { <5, 5, -5> rgb 1 }
// altitude with point_at in a slope pattern
sphere { 0, 1 pigment { slope { point_at <1, 2, 3> altitude y } } }
