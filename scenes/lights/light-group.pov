// light_group: a group lit only by its own light, a group with global_lights, a
// transformed group, and a nested group.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 5, -11> look_at <0, 1, 0> angle 55 }
plane { y, 0 pigment { rgb 0.8 } }
light_source { <0, 10, -10> color rgb 0.6 }
light_group {
  sphere { <-3, 1, 0>, 1 pigment { rgb 1 } }
  light_source { <-6, 3, -3> color rgb <1, 0.3, 0.3> }
}
light_group {
  sphere { <0, 1, 0>, 1 pigment { rgb 1 } }
  light_source { <3, 3, -3> color rgb <0.3, 0.3, 1> }
  global_lights on
}
light_group {
  box { <-0.8, 0, -0.8>, <0.8, 1.6, 0.8> pigment { rgb <0.9, 0.9, 0.6> } }
  light_source { <0, 4, -3> color rgb <0.3, 1, 0.3> spotlight point_at 0 radius 20 falloff 30 }
  light_group {
    sphere { <0, 2.2, 0>, 0.6 pigment { rgb 1 } }
    light_source { <-2, 4, -2> color rgb <1, 0.6, 0.2> }
  }
  rotate y * 30 translate <3, 0, 0>
}
