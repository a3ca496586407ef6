// Spotlights: default cone, a tight one, radius/falloff/tightness, point_at after a
// transform, fade on a spot, and a shadowless spot on a glass sphere's shadow.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 6, -9> look_at <0, 0.5, 0> angle 50 }
plane { y, 0 pigment { rgb 0.8 } finish { diffuse 0.8 ambient 0.05 } }
plane { z, 6 pigment { rgb <0.7, 0.75, 0.8> } }
sphere { <-2, 1, 0>, 1 pigment { rgb <0.9, 0.3, 0.2> } finish { phong 0.6 specular 0.3 } }
sphere { <2, 1, 0>, 1 pigment { rgbf <0.6, 0.9, 0.6, 0.7> } }
box { <-0.5, 0, 2>, <0.5, 2, 3> pigment { rgb <0.2, 0.4, 0.9> } }
light_source { <-2, 6, -2> color rgb 1 spotlight point_at <-2, 0, 0> }
light_source { <2, 7, -1> color rgb <1, 0.9, 0.7> spotlight radius 12 falloff 20 tightness 10
  point_at <2, 0, 0.5> }
light_source { <0, 5, -4> color rgb 0.7 spotlight radius 5 falloff 25 tightness 50
  point_at <0, 0, 3> fade_distance 4 fade_power 2 }
light_source { 0 color rgb <0.3, 0.3, 0.5> spotlight point_at <1, -1, 0> radius 20 falloff 30
  translate <-3, 5, 3> }
light_source { <6, 4, -6> color rgb 0.2 shadowless spotlight point_at 0 }
light_source { <-6, 4, -6> color rgb 0.15 spotlight point_at 0 shadowless }
