// Edge cases: a spotlight with radius > falloff and negative tightness 0 cut, a
// spot whose point_at is its location, a 1x1 area light, a cylinder seen from
// behind, fade on a point light, double_illuminate under a spot, and a declared light
// reused with a transform.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 6, -9> look_at <0, 0.5, 0> angle 55 }
plane { y, 0 pigment { rgb 0.8 } }
sphere { <-2.5, 1, 0>, 1 pigment { rgb <0.8, 0.6, 0.4> } }
disc { <2.5, 1, 0>, <0, 0, 1>, 1 pigment { rgb <0.4, 0.8, 0.6> } double_illuminate }
box { <-0.5, 0, -0.5>, <0.5, 1, 0.5> pigment { rgb <0.6, 0.6, 0.9> } }
light_source { <-2.5, 5, -2> color rgb 0.8 spotlight radius 30 falloff 20 point_at <-2.5, 0, 0> }
light_source { <0, 4, 0> color rgb 0.3 spotlight point_at <0, 4, 0> }
light_source { <2, 5, -3> color rgb 0.4 area_light <1, 0, 0>, <0, 0, 1>, 1, 1 }
light_source { <2.5, 1, 3> color rgb <0.5, 0.5, 0.2> cylinder point_at <2.5, 1, 5> }
#declare L = light_source { <0, 3, -3> color rgb 0.5 fade_distance 2 fade_power 3 }
light_source { L }
light_source { L translate <-3, 0, 0> }
light_source { <2.5, 1, 4> color rgb <0.4, 0.2, 0.6> spotlight point_at <2.5, 1, 0> tightness 5 }
