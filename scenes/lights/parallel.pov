// Parallel lights: a low sun casting long parallel shadows, a parallel light with
// fade, and a parallel spotlight.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 8, -10> look_at <0, 0, 0> angle 55 }
plane { y, 0 pigment { rgb <0.8, 0.75, 0.7> } }
#declare I = 0;
#while (I < 5)
  cylinder { <-4 + 2 * I, 0, 0>, <-4 + 2 * I, 1.5 + 0.3 * I, 0>, 0.3
    pigment { rgb <0.3 + 0.1 * I, 0.5, 0.8 - 0.1 * I> } finish { specular 0.4 } }
  #declare I = I + 1;
#end
sphere { <0, 1, 3>, 1 pigment { rgbt <0.8, 0.8, 1, 0.5> } }
light_source { <10, 3, -4> color rgb 0.8 parallel point_at <0, 0, 0> }
light_source { <-5, 10, -5> color rgb 0.4 parallel point_at <-1, 0, 1> fade_distance 8 fade_power 1 }
light_source { <0, 10, -2> color rgb 0.5 spotlight parallel point_at <0, 0, 2> radius 10 falloff 14 }
