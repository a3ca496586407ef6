// Fog on the way from a light: a bright light with `media_attenuation` reaches the
// floor dimmed by a constant fog and a ground fog along its shadow rays, through a hollow
// glass ball (fogged inside) and a solid one (not fogged inside); a second light without
// it reaches the floor undimmed, and so does a small area light.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 4, -12> look_at <0, 1, 0> right x*image_width/image_height }
fog { color rgb <0.5, 0.55, 0.6> distance 40 }
fog { fog_type 2 color rgbf <0.6, 0.5, 0.4, 0.3> distance 8 fog_offset 0.5 fog_alt 1 }
plane { y, 0 pigment { checker rgb <1, 1, 0.2> rgb <0.2, 0.8, 0.3> } finish { ambient 0.1 diffuse 0.8 } hollow }
plane { z, 8 pigment { rgb 0.7 } hollow }
sphere { <-2, 1.5, 0>, 1.2 pigment { rgbf <1, 1, 1, 0.9> } interior { ior 1.05 } hollow }
sphere { <2, 1.5, 0>, 1.2 pigment { rgbf <1, 1, 1, 0.9> } interior { ior 1.05 } }
sphere { <0, 0.6, -2>, 0.6 pigment { rgb <0.9, 0.2, 0.1> } }
light_source { <10, 30, -20> color rgb 60 media_attenuation on }
light_source { <-15, 10, -10> color rgb 0.3 }
light_source { <0, 6, -6> color rgb 3 area_light x, z, 3, 3 }
