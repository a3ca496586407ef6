// Cylinder lights: default radius/falloff, a soft wide beam, tightness, and a beam
// through a filtering sphere, plus a parallel point light.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 7, -10> look_at <0, 0.5, 0> angle 50 }
plane { y, 0 pigment { checker rgb 0.85 rgb 0.6 scale 1 } }
sphere { <-2.5, 1, 0>, 1 pigment { rgb <0.9, 0.8, 0.2> } finish { phong 0.5 } }
sphere { <0, 1.5, 0>, 0.8 pigment { rgbf <1, 0.4, 0.4, 0.8> } }
cone { <2.5, 0, 0>, 1, <2.5, 2, 0>, 0 pigment { rgb <0.3, 0.8, 0.9> } }
light_source { <-2.5, 8, -2> color rgb 1 cylinder point_at <-2.5, 0, 0> }
light_source { <0, 9, 0> color rgb <1, 0.9, 0.8> cylinder radius 1.2 falloff 2.5 tightness 3
  point_at <0, 0, 0> }
light_source { <6, 6, -3> color rgb 0.6 cylinder radius 0.5 falloff 1.5 point_at <2.5, 0.5, 0> }
light_source { <-20, 30, -20> color rgb 0.35 parallel point_at 0 }
