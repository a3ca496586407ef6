// Lights written inside CSGs: a union of lights turned as one, a lamp (a union of a
// looks_like bulb light and a shade) moved as one, a light inside a difference, and a
// declared light used as an object.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 5, -10> look_at <0, 1, 0> angle 55 }
plane { y, 0 pigment { rgb 0.8 } }
sphere { <-2, 1, 1>, 1 pigment { rgb <0.9, 0.5, 0.4> } }
box { <1, 0, 0>, <2.5, 1.5, 1.5> pigment { rgb <0.5, 0.8, 0.5> } }
union {
  light_source { <-1, 0, 0> color rgb 0.25 }
  light_source { <1, 0, 0> color rgb <0.2, 0.2, 0.35> }
  translate <0, 8, -6> rotate y * 25
}
#declare Lamp = union {
  light_source { 0 color rgb <0.6, 0.5, 0.3> looks_like { sphere { 0, 0.2 pigment { rgb 1 } finish { ambient 1 } } } }
  cone { <0, 0.1, 0>, 0.6, <0, 0.6, 0>, 0.2 open pigment { rgb <0.3, 0.3, 0.6> } }
}
object { Lamp translate <0, 3, -1> }
difference {
  box { <-3.5, 0, -2.5>, <-2.5, 0.6, -1.5> }
  sphere { <-3, 0.6, -2>, 0.4 }
  light_source { <0, 4, 0> color rgb 0.2 spotlight point_at <0, 0, 0> radius 30 falloff 40 }
  pigment { rgb <0.8, 0.8, 0.3> }
  translate <0, 0, 0.5>
}
#declare L = light_source { <5, 6, -4> color rgb 0.3 }
object { L translate <-1, 0, 0> }
