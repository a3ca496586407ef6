// Jittered area lights, drawing from POV-Ray's random sequence: a plain grid, an
// adaptive one, a circular oriented one and one with area_illumination. Markers without
// diffuse, specular or phong look at no light, so they draw no numbers.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 6, -10> look_at <0, 0.5, 0> angle 55 }
plane { y, 0 pigment { rgb 0.85 } }
sphere { <-2.5, 1, 0>, 1 pigment { rgb <0.9, 0.4, 0.3> } }
box { <-0.7, 0, -0.7>, <0.7, 1.6, 0.7> rotate y * 30 pigment { rgb <0.4, 0.8, 0.4> } }
sphere { <2.5, 1, 0>, 1 pigment { rgbf <0.5, 0.6, 1, 0.6> } }
light_source { <-5, 7, -4> color rgb 0.5 area_light <3, 0, 0>, <0, 0, 3>, 4, 4 jitter }
light_source { <5, 6, -3> color rgb 0.35 area_light <2, 0, 0>, <0, 2, 0>, 5, 5 adaptive 1 jitter }
light_source { <0, 8, 3> color rgb 0.3 area_light <2, 0, 0>, <0, 0, 2>, 3, 3 circular orient jitter }
light_source { <2, 3, -3> color rgb 0.2 area_light <1, 0, 0>, <0, 1, 0>, 2, 2 jitter area_illumination }
// A blob whose components have textures of their own: each point is lit once per
// texture, and each light shadow-tested once per point.
blob { threshold 0.5
  sphere { <-0.4, 0, 0>, 0.9, 1 pigment { rgb <1, 0.8, 0.2> } }
  sphere { <0.4, 0, 0>, 0.9, 1 pigment { rgb <0.2, 0.8, 1> } }
  translate <0, 0.6, -2.5> }
sphere { <-5, 7, -4>, 0.3 pigment { rgb <1, 1, 0.5> } finish { diffuse 0 ambient 1 } no_shadow }
sphere { <0, 2.8, -1.5>, 0.3 pigment { rgb <0.5, 1, 1> } finish { diffuse 0 ambient 0.8 } no_shadow }
