// Polygons: a 2-D star, a square with a square hole and an island (three sub-polygons,
// even-odd rule), a 3-D tilted pentagon left unclosed (closed by the parser, with a
// warning), a letter-like shape rotated and scaled, one seen edge-on at a grazing angle,
// and a polygon used as a clipping-free panel in a union.
#version 3.7;
global_settings { assumed_gamma 1 }

camera {
  location <0, 3.5, -7>
  look_at <0, 0.8, 0>
  right x*image_width/image_height
}
light_source { <-5, 10, -7> color rgb 1 }
light_source { <6, 4, -6> color rgb <0.3, 0.35, 0.4> }

plane { y, 0 pigment { checker color rgb 0.85 color rgb 0.5 scale 0.8 } finish { diffuse 0.8 ambient 0.1 } }

#declare F = finish { ambient 0.12 diffuse 0.75 phong 0.5 phong_size 30 };

// Star in the x-y plane from 2-D points.
polygon { 11,
  <0, 1>, <0.25, 0.35>, <0.95, 0.3>, <0.4, -0.1>, <0.6, -0.8>, <0, -0.35>, <-0.6, -0.8>, <-0.4, -0.1>, <-0.95, 0.3>, <-0.25, 0.35>, <0, 1>
  pigment { color rgb <0.9, 0.3, 0.25> } finish { F } rotate <0, 20, 0> translate <-2.4, 1.2, 0.5> }

// Frame with a hole and an island.
polygon { 15,
  <-1, -1>, <1, -1>, <1, 1>, <-1, 1>, <-1, -1>,
  <-0.6, -0.6>, <0.6, -0.6>, <0.6, 0.6>, <-0.6, 0.6>, <-0.6, -0.6>,
  <-0.25, -0.25>, <0.25, -0.25>, <0, 0.3>, <-0.25, -0.25>, <-0.25, -0.25>
  pigment { color rgb <0.3, 0.6, 0.9> } finish { F } rotate <-20, -15, 0> scale 0.8 translate <0, 1.3, 1.5> }

// A 3-D pentagon, not closed.
polygon { 5,
  <0, 0, 0>, <1, 0.5, 0.25>, <1.3, 1.4, 0.7>, <0.5, 1.8, 0.9>, <-0.3, 1.0, 0.5>
  pigment { color rgb <0.3, 0.8, 0.4> } finish { F } rotate <0, -30, 0> translate <1.2, 0.2, 0.8> }

// An L shape with a notch, scaled and rotated about all axes.
polygon { 7, <0, 0>, <2, 0>, <2, 0.5>, <0.5, 0.5>, <0.5, 2>, <0, 2>, <0, 0>
  pigment { color rgb <0.9, 0.75, 0.3> } finish { F } scale <0.6, 0.7, 1> rotate <70, 30, 10> translate <-1.8, 0.4, -1.8> }

// Seen at a grazing angle: nearly edge-on to the camera.
polygon { 5, <-1, 0, -1>, <1, 0, -1>, <1, 0, 1>, <-1, 0, 1>, <-1, 0, -1>
  pigment { color rgb <0.6, 0.5, 0.9> } finish { F } rotate <0, 0, 2> rotate <-26.5, 0, 0> translate <1.2, 1.2, -2> }

// A matrix-transformed triangle with a hole made from a second sub-polygon.
polygon { 8, <0, 0, 0>, <1, 0, 0>, <0.5, 1, 0>, <0, 0, 0>, <0.3, 0.2, 0>, <0.7, 0.2, 0>, <0.5, 0.6, 0>, <0.3, 0.2, 0>
  pigment { color rgb <0.95, 0.6, 0.3> } finish { F }
  matrix <1, 0, 0, 0.3, 1, 0, 0, 0, 1, 0, 0, 0> translate <2.2, 1.8, 1.2> }
