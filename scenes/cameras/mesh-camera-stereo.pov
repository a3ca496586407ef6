// Mesh camera, distribution 2: two meshes side by side, each serving half the image's
// width (POV-Ray's face index for the right half keeps the full x), with fewer faces than
// pixels so the last rows are not traced.
#version 3.7;
#include "mesh-camera.inc"
camera {
  mesh_camera { 1 2
    Pixel_Mesh(80, 100, <-0.3, 2, -9.5>, 0.7, 1, 0)
    Pixel_Mesh(80, 100, <0.3, 2, -9.5>, 0.7, 1, 0)
  }
}
#include "world.inc"
