// Ovus shapes: eggs with a small top, a big top and equal radii, turned, squashed and
// tilted, one solved by Sturm sequences, one cut open in a difference, one in an
// intersection with a box, and one whose top radius makes it a sphere.
#version 3.7;
global_settings { assumed_gamma 1 }

camera {
  location <0, 5.5, -9>
  look_at <0, 0.6, 0>
  right x*image_width/image_height
}
light_source { <-6, 9, -7> color rgb <1, 0.95, 0.9> }
light_source { <5, 5, -6> color rgb <0.35, 0.4, 0.5> }

plane { y, -1 pigment { checker color rgb 0.8 color rgb 0.45 } finish { diffuse 0.8 ambient 0.1 } }

#declare F = finish { ambient 0.12 diffuse 0.75 phong 0.6 phong_size 40 };

// Bottom radius larger than the top one.
ovus { 1, 0.6 pigment { color rgb <0.9, 0.3, 0.2> } finish { F }
  translate <-2.8, 0, 0> }
// Top radius larger than the bottom one, turned over and scaled unevenly.
ovus { 0.6, 0.9 pigment { color rgb <0.2, 0.6, 0.9> } finish { F }
  scale <1, 0.8, 1.2> rotate <30, 20, 160> translate <-0.9, 0.9, -0.8> }
// Equal radii, with Sturm sequences.
ovus { 0.7, 0.7 sturm pigment { color rgb <0.9, 0.8, 0.2> } finish { F }
  rotate <0, 0, -60> translate <1.0, 0.1, -0.4> }
// A thin egg lying down, seen end on.
ovus { 0.5, 0.15 pigment { color rgb <0.3, 0.8, 0.4> } finish { F specular 0.4 }
  scale 1.4 rotate <80, 30, 0> translate <2.8, -0.3, -0.8> }
// Cut open: the inside test decides which parts of the box remain.
difference {
  ovus { 1, 0.8 }
  box { <-2, 0.4, -2>, <2, 3, 0.1> }
  pigment { color rgb <0.95, 0.6, 0.3> } finish { F }
  scale 0.8 rotate <0, -20, 0> translate <3.0, -0.2, 2.8> }
intersection {
  ovus { 0.8, 1.1 }
  box { <-0.5, -1, -2>, <2, 3, 2> }
  pigment { color rgb <0.8, 0.4, 0.9> } finish { F }
  rotate <0, -140, 0> translate <-3.2, 0.2, 3.2> }
// A top radius of twice the bottom one or more makes a sphere at <0, bottom, 0>.
ovus { 0.3, 0.6 pigment { color rgb <0.7, 0.7, 0.75> } finish { F specular 0.5 }
  translate <0.2, -0.7, 3.2> }
