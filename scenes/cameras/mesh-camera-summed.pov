// Mesh camera, distribution 1: the faces of both meshes in turn (the top half of the image
// from one eye, the bottom half from another), 2 rays per pixel of which POV-Ray traces
// only the first, and a camera normal perturbing the rays.
#version 3.7;
#include "mesh-camera.inc"
camera {
  mesh_camera { 2 1
    Pixel_Mesh(160, 60, <-1, 2.5, -9.5>, 1.33, 0.5, 0)
    Pixel_Mesh(160, 60, <1, 1, -9.5>, 1.33, 0.5, 0)
  }
  direction -z
  normal { bumps 0.05 scale 0.1 }
}
#include "world.inc"
