#version 3.7;
global_settings { assumed_gamma 1 }
camera { location -3*z look_at 0 }
light_source { <5, 5, -5> rgb 1 }
// a pigment after a material_map (only transforms may follow it)
sphere { 0, 1 texture { material_map { png "../../scenes/patterns/materials.png" texture { pigment { rgb 1 } } } pigment { rgb 0 } } }
