// Orthographic rays leave from the whole image plane, part of which lies inside a glass
// ball: those rays start in its interior (ior 1.5 to air at its surface), the others in
// the air (the image plane stays above the floor, whose inside would overlap the ball).
#version 3.7;
camera {
  orthographic
  location <0, 4.13, -8>
  look_at <0, 4.13, 0>
}
sphere { <1, 2.5, -8>, 2.2
  pigment { color rgbf <0.95, 1, 0.95, 0.9> }
  finish { ambient 0 diffuse 0.05 }
  interior { ior 1.5 } }
#include "world.inc"
