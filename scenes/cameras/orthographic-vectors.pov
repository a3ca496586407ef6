// Orthographic camera with right and up given and no angle: they are the image plane's
// own size (8 × 6 units, not resized); `angle` alone (0) would resize it.
#version 3.7;
camera {
  orthographic
  location <0, 12, 0>
  direction <0, 0, 1>
  right <8, 0, 0>
  up <0, 6, 0>
  look_at <0, 0, 0>
  sky z
}
#include "world.inc"
