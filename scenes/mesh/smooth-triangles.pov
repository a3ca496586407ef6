// Standalone triangles and smooth triangles, including smooth triangles whose normals
// face away from the face normal: all away (still drawn, shaded from the other side),
// mixed (invisible in POV-Ray), and the same mixed normals inside a mesh (drawn: meshes
// do not check).
#version 3.7;
global_settings { assumed_gamma 1.0 ambient_light rgb 0.8 }
background { rgb <0.95, 0.95, 0.9> }
camera { location <0, 0, -5> look_at <0, 0, 0> }
light_source { <-3, 4, -6> color rgb 1 }

#declare A = <-0.8, -0.7, 0>;
#declare B = <0.8, -0.7, 0>;
#declare C = <0, 0.7, 0>;

// Flat, rotated and scaled.
triangle { A, B, C pigment { rgb <0.8, 0.2, 0.2> } scale <0.8, 0.6, 1> rotate <0, 30, 10> translate <-2.3, 0.9, 0> }

// Smooth, normals towards the camera (the face normal's side).
smooth_triangle { A, <-0.5, -0.5, -1>, B, <0.5, -0.5, -1>, C, <0, 0.6, -1>
  pigment { rgb <0.2, 0.7, 0.3> } finish { phong 0.6 } translate <0, 0.9, 0> }

// Smooth, every normal facing away from the camera.
smooth_triangle { A, <-0.5, -0.5, 1>, B, <0.5, -0.5, 1>, C, <0, 0.6, 1>
  pigment { rgb <0.2, 0.4, 0.9> } finish { phong 0.6 } translate <2.3, 0.9, 0> }

// Smooth, normals on both sides: POV-Ray never hits it.
smooth_triangle { A, <-0.5, -0.5, -1>, B, <0.5, -0.5, 1>, C, <0, 0.6, -1>
  pigment { rgb <0.9, 0.6, 0.1> } translate <-1.2, -0.9, 0> }

// The same mixed normals inside a mesh: drawn.
mesh {
  smooth_triangle { A, <-0.5, -0.5, -1>, B, <0.5, -0.5, 1>, C, <0, 0.6, -1> }
  pigment { rgb <0.7, 0.3, 0.8> } finish { phong 0.4 }
  translate <1.2, -0.9, 0>
}
