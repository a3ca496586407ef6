// Mesh camera, distribution 0 with 2 rays per pixel: two meshes of one face per pixel
// (the second moved sideways), averaged; the z of the location moves the origins along
// the normals and a negative direction z turns the rays round (the faces point in).
#version 3.7;
#include "mesh-camera.inc"
camera {
  mesh_camera { 2 0
    Pixel_Mesh(160, 120, <0, 2, -9.5>, 1.33, 1, 0)
    Pixel_Mesh(160, 120, <0, 2, -9.5>, 1.33, 1, 0.05)
  }
  location <0, 0, 0.2>
  direction <0, 0, -1>
}
#include "world.inc"
