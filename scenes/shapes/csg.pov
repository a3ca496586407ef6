// CSG: union (split and kept whole), merge, intersection, difference, inverse, textures
// handed down to children, clipped_by, bounded_by, and a no_image sphere.
#version 3.7;
global_settings { assumed_gamma 1 }

camera { location <0, 3.5, -9> look_at <0, 0.5, 0> angle 52 }
light_source { <-6, 10, -8> rgb 1 }
light_source { <5, 3, -6> rgb 0.3 }

#declare Shine = finish { ambient 0.12 diffuse 0.75 phong 0.4 phong_size 30 }

plane { y, -1 pigment { checker rgb 0.9 rgb <0.4, 0.45, 0.5> scale 0.8 } finish { ambient 0.1 } }

// A union whose children keep their own texture or take the union's.
union {
  sphere { <-3.6, 0, 0>, 0.6 }
  box { <-4.2, -1, -0.6>, <-3, -0.4, 0.6> pigment { rgb <0.9, 0.3, 0.2> } }
  pigment { rgb <0.2, 0.5, 0.9> }
  finish { Shine }
  rotate y * 20
}

// The classic: a cube without a sphere, and with a cylinder drilled through.
difference {
  box { -0.7, 0.7 }
  sphere { 0, 0.9 pigment { rgb <1, 0.85, 0.3> } }
  cylinder { <0, 0, -1>, <0, 0, 1>, 0.35 }
  pigment { rgb <0.3, 0.8, 0.4> }
  finish { Shine }
  rotate <20, 35, 0>
  translate <-1.6, 0, 0>
}

// A lens: the intersection of two spheres, and a box cut by a plane.
intersection {
  sphere { <0, 0, -0.6>, 1 }
  sphere { <0, 0, 0.6>, 1 }
  pigment { rgb <0.9, 0.5, 0.9> }
  finish { Shine }
  rotate y * 60
  translate <0.6, 0.2, -1>
}
intersection {
  box { -0.6, 0.6 }
  plane { <1, 1, 0>, 0.2 }
  pigment { rgb <0.4, 0.8, 0.9> }
  finish { Shine }
  translate <2.1, -0.3, 0.8>
}

// A merge of a sphere and a cone, and an inverted sphere inside an intersection
// (a hollowed cylinder).
merge {
  sphere { <0, 0.9, 0>, 0.45 }
  cone { <0, -1, 0>, 0.5, <0, 0.9, 0>, 0.1 }
  pigment { rgb <1, 0.6, 0.3> }
  finish { Shine }
  translate <3.7, 0, -0.5>
}
intersection {
  cylinder { <0, -1, 0>, <0, 0, 0>, 0.6 }
  sphere { <0, 0, 0>, 0.5 inverse }
  pigment { rgb <0.9, 0.9, 0.5> }
  finish { Shine }
  translate <-0.5, 0, -2.6>
}

// clipped_by keeps the part of a sphere inside a box (open where cut); bounded_by
// around a union kept whole.
sphere {
  <1.8, 0.3, -2.4>, 0.6
  clipped_by { box { <1.2, -0.3, -3>, <2.4, 0.5, -1.8> } }
  pigment { rgb <0.6, 0.4, 1> }
  finish { Shine }
}
union {
  sphere { <-2.6, 1.6, 1>, 0.35 }
  sphere { <-1.9, 1.9, 1>, 0.3 }
  bounded_by { box { <-3, 1.2, 0.6>, <-1.5, 2.3, 1.4> } }
  split_union off
  pigment { rgb <0.9, 0.4, 0.5> }
  finish { Shine }
}

// Unseen by the camera, but casting its shadow on the floor.
sphere { <-3.5, 0.6, -3.8>, 0.4 pigment { rgb 1 } no_image }
