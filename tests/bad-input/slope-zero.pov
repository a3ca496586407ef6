#version 3.7;
global_settings { assumed_gamma 1 }
camera { location -3*z look_at 0 }
light_source { <5, 5, -5> rgb 1 }
// slope with zero vectors (POV-Ray: "Zero length for both slope and gradient.")
sphere { 0, 1 pigment { slope <0, 0, 0> } }
