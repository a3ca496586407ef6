// Surfaces of revolution: a vase, an open goblet seen from above, a squashed and tilted
// bottle, and a vase cut by a box in a difference and by a plane in an intersection.
#version 3.7;
global_settings { assumed_gamma 1 }

camera {
  location <0, 3.5, -8>
  look_at <0, 0.8, 0>
  right x*image_width/image_height
}
light_source { <-5, 10, -8> color rgb 1 }
light_source { <7, 3, -4> color rgb <0.3, 0.3, 0.4> }

plane { y, 0 pigment { checker color rgb 0.85 color rgb 0.5 scale 0.8 } finish { diffuse 0.8 ambient 0.1 } }

#declare F = finish { ambient 0.12 diffuse 0.75 phong 0.5 phong_size 30 };

sor { 7, <0, -0.1>, <0.6, 0>, <0.9, 0.5>, <0.5, 1.2>, <0.35, 1.6>, <0.5, 2.0>, <0.6, 2.1>
  pigment { color rgb <0.8, 0.3, 0.25> } finish { F } translate <-2.6, 0, 0.5> }
sor { 6, <0.1, -0.2>, <0.4, 0>, <0.2, 0.4>, <0.2, 0.8>, <0.8, 1.4>, <0.9, 1.6> open
  pigment { color rgb <0.3, 0.6, 0.9> } finish { F } translate <0, 0, 1.5> }
sor { 8, <0, 0>, <0.5, 0.01>, <0.6, 0.4>, <0.6, 1.0>, <0.25, 1.3>, <0.2, 1.7>, <0.22, 1.9>, <0.3, 2.0>
  pigment { color rgb <0.3, 0.8, 0.4> } finish { F }
  scale <1.2, 0.7, 0.8> rotate <0, 0, -35> translate <2.4, 0.8, 0> }
difference {
  sor { 6, <0, 0>, <0.7, 0.01>, <0.8, 0.6>, <0.4, 1.2>, <0.5, 1.5>, <0.6, 1.6> }
  box { <-1, 0.4, -1>, <0, 2, 0> }
  pigment { color rgb <0.9, 0.75, 0.3> } finish { F }
  rotate <0, 30, 0> translate <-0.9, 0, -1.6>
}
intersection {
  sor { 5, <0, 0>, <0.6, 0.01>, <0.7, 0.7>, <0.3, 1.4>, <0.2, 1.6> }
  plane { <1, 0.3, -0.5>, 0.1 }
  pigment { color rgb <0.7, 0.4, 0.9> } finish { F }
  rotate <-15, 0, 0> translate <1.1, 0, -1.8>
}
