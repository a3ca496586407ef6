// Cylinder camera 3 whose eye is outside a glass slab while the lower ray origins (moved
// down the up axis) are inside it: each ray starts in the interiors that contain its own
// origin.
#version 3.7;
camera {
  cylinder 3
  angle 160
  location <0, 1.5, -6>
  look_at <0, 1.2, 0>
  up y * 3
}
box { <-6, -1, -7>, <6, 0.9, -5>
  pigment { color rgbf <0.9, 0.95, 1, 0.9> }
  finish { ambient 0 diffuse 0.05 }
  interior { ior 1.33 }
  rotate <0, 0, 8> }
#include "world.inc"
