// Quadrics: an ellipsoid, a hyperboloid and a paraboloid clipped to boxes, a
// cylinder with a mixed term, a cone, transformed (rotate, non-uniform scale) and
// one seen from inside.
#version 3.7;

global_settings { assumed_gamma 1 }

background { color rgb <0.25, 0.25, 0.3> }

camera {
  location <0, 4, -10>
  look_at <0, 0.5, 0>
  right x*image_width/image_height
}

light_source { <-7, 10, -8> color rgb 1 }
light_source { <8, 4, -6> color rgb <0.3, 0.3, 0.35> }

plane { y, -1.5 pigment { checker color rgb 0.8 color rgb 0.5 scale 1.5 } finish { ambient 0.1 diffuse 0.8 } }

// Ellipsoid x²/4 + y² + z² = 1, rotated and squashed.
quadric { <0.25, 1, 1>, <0, 0, 0>, <0, 0, 0>, -1
  scale <1, 0.7, 1.3>
  rotate <0, 30, 20>
  translate <-3.2, 0, 1>
  pigment { color rgb <0.9, 0.3, 0.3> }
  finish { ambient 0.1 diffuse 0.7 phong 0.7 phong_size 60 }
}

// Hyperboloid of one sheet x² − y² + z² = 0.25, cut to a box.
intersection {
  quadric { <1, -1, 1>, <0, 0, 0>, <0, 0, 0>, -0.25 }
  box { <-2, -1.2, -2>, <2, 1.2, 2> }
  scale 0.8
  translate <0, -0.3, 2.5>
  pigment { color rgb <0.3, 0.8, 0.4> }
  finish { ambient 0.1 diffuse 0.8 specular 0.4 }
}

// Paraboloid y = x² + z² (linear term), below y = 1.5, hollow look from above.
intersection {
  quadric { <1, 0, 1>, <0, 0, 0>, <0, -1, 0>, 0 }
  plane { y, 1.5 }
  scale <0.7, 0.8, 0.7>
  translate <3, -1.2, 1.5>
  pigment { color rgb <0.3, 0.5, 0.95> }
  finish { ambient 0.1 diffuse 0.8 phong 0.5 }
}

// A slanted elliptic cylinder (mixed xy term), cut by two planes.
intersection {
  quadric { <1, 1, 0>, <0.8, 0, 0>, <0, 0, 0>, -0.3 }
  plane { z, 0.8 }
  plane { -z, 0.8 }
  rotate <0, -40, 0>
  translate <-1.2, -0.5, -1.5>
  pigment { color rgb <0.95, 0.8, 0.3> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 }
}

// A double cone x² + z² = y², minus a sphere, inverted cut.
difference {
  intersection {
    quadric { <1, -1, 1>, <0, 0, 0>, <0, 0, 0>, 0 }
    box { <-1, -1, -1>, <1, 1, 1> }
  }
  sphere { <0.5, 0.6, -0.5>, 0.5 }
  scale 0.9
  translate <1.6, -0.4, -1.8>
  pigment { color rgb <0.85, 0.45, 0.85> }
  finish { ambient 0.1 diffuse 0.8 phong 0.4 }
}

// A small ellipsoid opened at the front: its inside shows through the cut.
difference {
  quadric { <1, 4, 1>, <0, 0, 0>, <0, 0, 0>, -1 }
  box { <-2, 0, -2>, <0, 2, 0> }
  scale <0.6, 1, 0.6>
  translate <0.2, -0.9, -0.2>
  pigment { color rgb <0.4, 0.9, 0.9> }
  finish { ambient 0.15 diffuse 0.7 }
}

// A sky dome around the camera, x² + 4y² + z² = 1600, seen from inside, tilted.
quadric { <1, 4, 1>, <0, 0, 0>, <0, 0, 0>, -1600
  rotate <0, 0, 8>
  pigment { color rgb <0.45, 0.55, 0.8> }
  finish { ambient 0.6 diffuse 0.3 }
}
