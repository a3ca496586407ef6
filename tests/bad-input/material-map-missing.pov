#version 3.7;
global_settings { assumed_gamma 1 }
camera { location -3*z look_at 0 }
light_source { <5, 5, -5> rgb 1 }
// a material_map image that does not exist
sphere { 0, 1 texture { material_map { png "no-such-materials.png" texture { pigment { rgb 1 } } } } }
