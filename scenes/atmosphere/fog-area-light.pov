// Fog on the way from area lights with `media_attenuation`: POV-Ray averages the grid's
// shadow rays first and fogs the average once, over the distance the last grid ray it
// traced had left to the light (after the blockers it passed) and along the ray its
// grid walk left behind. An adaptive 5 × 5 light over glass balls (so the walk splits
// and the last rays pass through glass) and a 3 × 3 one without adaptive sampling.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 4, -12> look_at <0, 1, 0> right x*image_width/image_height }
fog { color rgb <0.5, 0.55, 0.6> distance 25 }
plane { y, 0 pigment { checker rgb <1, 1, 0.2> rgb <0.2, 0.8, 0.3> } finish { ambient 0.1 diffuse 0.8 } hollow }
plane { z, 8 pigment { rgb 0.7 } hollow }
sphere { <-2, 1.5, 0>, 1.2 pigment { rgbf <1, 1, 1, 0.9> } interior { ior 1.05 } hollow }
sphere { <2, 1.5, 0>, 1.2 pigment { rgbf <0.9, 1, 0.8, 0.8> } interior { ior 1.05 } }
sphere { <0, 0.6, -2>, 0.6 pigment { rgb <0.9, 0.2, 0.1> } }
light_source { <0, 9, -4> color rgb 40
  area_light <4, 0, 0>, <0, 0, 4>, 5, 5 adaptive 1
  media_attenuation on }
light_source { <-12, 14, -10> color rgb 30
  area_light <2, 0, 0>, <0, 2, 0>, 3, 3
  media_attenuation on }
