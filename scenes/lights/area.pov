// Area lights without jitter: a grid, adaptive, orient, circular, area_illumination,
// a 1-wide line light, and one shining through a filtering box.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 7, -11> look_at <0, 0.5, 0> angle 55 }
plane { y, 0 pigment { rgb 0.85 } }
sphere { <-3, 1, 0>, 1 pigment { rgb <0.9, 0.4, 0.3> } finish { phong 0.5 } }
box { <-0.7, 0, -0.7>, <0.7, 1.6, 0.7> rotate y * 30 pigment { rgb <0.4, 0.8, 0.4> } }
sphere { <3, 1.2, 0>, 1.2 pigment { rgbf <0.5, 0.6, 1, 0.8> } }
torus { 0.8, 0.25 translate <0, 0.25, 3> pigment { rgb <0.9, 0.8, 0.3> } }
light_source { <-6, 8, -4> color rgb 0.5 area_light <3, 0, 0>, <0, 0, 3>, 5, 5 }
light_source { <5, 6, -5> color rgb 0.35 area_light <2, 0, 0>, <0, 2, 0>, 9, 9 adaptive 1 }
light_source { <0, 9, 2> color rgb 0.3 area_light <2, 0, 0>, <0, 0, 2>, 4, 4 circular orient }
light_source { <-1, 5, -6> color rgb 0.2 area_light <4, 0, 0>, <0, 0, 1>, 6, 1 }
light_source { <3, 7, 2> color rgb 0.25 area_light <1.5, 0, 0>, <0, 0, 1.5>, 3, 3 area_illumination
  spotlight point_at <3, 0, 0> radius 25 falloff 40 }
