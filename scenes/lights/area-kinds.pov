// Area lights of every kind: a parallel area light, a cylinder area light, an oriented
// spotlight grid, `adaptive 0` and `adaptive 2` grids, an even 2x2 grid, and a light
// group with an area light.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 7, -11> look_at <0, 0.5, 0> angle 55 }
plane { y, 0 pigment { rgb 0.85 } }
sphere { <-3, 1, 0>, 1 pigment { rgb <0.9, 0.4, 0.3> } finish { specular 0.5 } }
cylinder { <0, 0, 0>, <0, 2, 0>, 0.5 pigment { rgb <0.4, 0.8, 0.4> } }
sphere { <3, 1, 0>, 1 pigment { rgbt <0.5, 0.6, 1, 0.6> } }
light_source { <-8, 10, -6> color rgb 0.3 parallel point_at 0 area_light <2, 0, 0>, <0, 0, 2>, 4, 4 }
light_source { <0, 9, 0> color rgb 0.4 cylinder radius 2 falloff 3 point_at 0
  area_light <1, 0, 0>, <0, 0, 1>, 3, 3 adaptive 0 }
light_source { <6, 6, -4> color rgb 0.3 spotlight point_at <3, 0, 0> radius 20 falloff 30
  area_light <1.5, 0, 0>, <0, 1.5, 0>, 5, 5 orient adaptive 2 }
light_source { <-2, 5, -5> color rgb 0.15 area_light <1, 0, 0>, <0, 1, 0>, 2, 2 }
light_group {
  box { <-1, 0, 2>, <1, 0.5, 3> pigment { rgb 1 } }
  light_source { <0, 3, 1> color rgb <1, 0.6, 0.3> area_light <1, 0, 0>, <0, 0, 1>, 3, 3 jitter }
  global_lights
}
