// The simple solids: planes, boxes, cylinders, cones and discs, plain and transformed,
// open and closed, seen from outside, along faces and from inside.
#version 3.7;
global_settings { assumed_gamma 1 }

camera { location <0, 3.2, -9> look_at <0, 0.6, 0> angle 50 }
light_source { <-5, 9, -7> rgb 1 }
light_source { <6, 4, -4> rgb 0.35 }

#declare Shine = finish { ambient 0.12 diffuse 0.75 phong 0.5 phong_size 40 }

// A floor and a back wall, the wall moved and turned (a plane keeps no matrix for these).
plane { y, -1 pigment { checker rgb <0.85, 0.85, 0.8> rgb <0.35, 0.4, 0.45> } finish { ambient 0.1 } }
plane { <0, 0, -1>, 0 translate z * 6 rotate y * 15 pigment { rgb <0.55, 0.6, 0.7> } }

// Boxes: corners given in either order, scaled by a negative factor, rotated.
box { <-4, -1, -1>, <-3, 0.5, 0> pigment { rgb <0.9, 0.3, 0.2> } finish { Shine } }
box { <1, 1, 1>, <0, -1, 0> scale <-0.6, 1, 1> translate <-2.2, 0, -0.5> pigment { rgb <0.3, 0.8, 0.3> } finish { Shine } }
box { -0.5, 0.5 rotate <30, 40, 0> scale <1, 1.6, 1> translate <3.6, 0.2, 1> pigment { rgb <0.3, 0.4, 0.9> } finish { Shine } }

// Cylinders: closed, open (the inside shows), along an oblique axis, squashed.
cylinder { <-1.2, -1, -1.5>, <-1.2, 0.6, -1.5>, 0.45 pigment { rgb <0.9, 0.8, 0.2> } finish { Shine } }
cylinder { <0, -1, -2>, <0, 0.2, -2>, 0.5 open pigment { rgb <0.8, 0.5, 0.9> } finish { Shine } }
cylinder { <1, -0.5, -1>, <2.4, 1.2, 0>, 0.3 scale <1, 1, 0.5> pigment { rgb <0.2, 0.8, 0.8> } finish { Shine } }

// Cones: to a point, truncated and open, the small end first, equal radii (a cylinder).
cone { <-2.8, -1, -2.5>, 0.6, <-2.8, 0.4, -2.5>, 0 pigment { rgb <1, 0.6, 0.3> } finish { Shine } }
cone { <1.4, -1, -2.6>, 0.2, <1.4, 0.2, -2.6>, 0.6 open pigment { rgb <0.6, 0.9, 0.4> } finish { Shine } }
cone { <0, 0.4, 0>, 0.7, <0, 1.8, 0.4>, 0.25 rotate z * 10 pigment { rgb <0.9, 0.9, 0.9> } finish { Shine } }
cone { <2.6, -1, -2>, 0.3, <2.6, -0.2, -2>, 0.3 pigment { rgb <0.5, 0.5, 0.2> } finish { Shine } }

// Discs: plain, with a hole, tilted and scaled into an ellipse.
disc { <-3.5, 1.6, 0.5>, <0, 0, -1>, 0.6 pigment { rgb <1, 0.4, 0.6> } finish { Shine } }
disc { <-1.6, 1.9, 0.5>, <0.3, 1, -1>, 0.7, 0.3 pigment { rgb <0.4, 0.6, 1> } finish { Shine } }
disc { <0, 0, 0>, y, 0.5 scale <1.6, 1, 0.6> rotate x * -60 translate <2.2, 2.2, 0.5> pigment { rgb <0.8, 1, 0.6> } finish { Shine } }
