// Mesh camera, distribution 3 with smooth normals: each pixel's uv coordinates pick a point
// on a curved mesh2 strip (8 × 6 quads) and the ray leaves it along the interpolated
// normal, with a longest ray distance of 40 (the sky is further). POV-Ray reads a mesh
// camera's meshes with the mesh syntax, so the mesh2 is declared and used by name.
#version 3.7;
#declare NU = 8;
#declare NV = 6;
#declare Strip = mesh2 {
      vertex_vectors { (NU + 1) * (NV + 1)
        #declare J = 0;
        #while (J <= NV)
          #declare I = 0;
          #while (I <= NU)
            #declare A = radians(-50 + 100 * I / NU);
            , <sin(A) * 2, 0.5 + 2 * J / NV, -7 + (1 - cos(A)) * 2>
            #declare I = I + 1;
          #end
          #declare J = J + 1;
        #end
      }
      normal_vectors { (NU + 1) * (NV + 1)
        #declare J = 0;
        #while (J <= NV)
          #declare I = 0;
          #while (I <= NU)
            #declare A = radians(-50 + 100 * I / NU);
            #declare B = radians(-25 + 50 * J / NV);
            , vnormalize(<sin(A), sin(B), cos(A)>)
            #declare I = I + 1;
          #end
          #declare J = J + 1;
        #end
      }
      uv_vectors { (NU + 1) * (NV + 1)
        #declare J = 0;
        #while (J <= NV)
          #declare I = 0;
          #while (I <= NU)
            , <I / NU, J / NV>
            #declare I = I + 1;
          #end
          #declare J = J + 1;
        #end
      }
      face_indices { NU * NV * 2
        #declare J = 0;
        #while (J < NV)
          #declare I = 0;
          #while (I < NU)
            #declare K = J * (NU + 1) + I;
            , <K, K + 1, K + NU + 2>, <K, K + NU + 2, K + NU + 1>
            #declare I = I + 1;
          #end
          #declare J = J + 1;
        #end
      }
    }
camera {
  mesh_camera { 1 3 40
    mesh { Strip }
    smooth
  }
}
#include "world.inc"
