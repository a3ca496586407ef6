// area_illumination on a close, large area light: each grid light lights from its
// own direction; with orient and a fade.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 4, -7> look_at <0, 0.7, 0> angle 50 }
plane { y, 0 pigment { rgb 0.8 } finish { phong 0.3 } }
sphere { <-1.5, 1, 0>, 1 pigment { rgb <0.8, 0.5, 0.3> } finish { phong 0.8 phong_size 40 } }
sphere { <1.5, 1, 0>, 1 pigment { rgb <0.3, 0.5, 0.8> } finish { specular 0.6 roughness 0.02 } }
light_source { <0, 3, -1> color rgb 0.8 area_light <4, 0, 0>, <0, 0, 2>, 6, 3 area_illumination
  fade_distance 3 fade_power 2 }
light_source { <-4, 2, -3> color rgb 0.4 area_light <2, 0, 0>, <0, 2, 0>, 3, 3 circular orient
  area_illumination on }
