// Superellipsoids: rounded boxes, a pillow, a star-like shape and a sphere, turned and
// squashed, one cut by a plane inside an intersection and one hollowed by a box.
#version 3.7;
global_settings { assumed_gamma 1 }

camera {
  location <0, 3.2, -7>
  look_at <0, 0.3, 0>
  right x*image_width/image_height
}
light_source { <-6, 9, -7> color rgb <1, 0.95, 0.9> }
light_source { <6, 4, -5> color rgb <0.35, 0.4, 0.5> }

plane { y, -1 pigment { checker color rgb 0.8 color rgb 0.45 } finish { diffuse 0.8 ambient 0.1 } }

#declare F = finish { ambient 0.12 diffuse 0.75 phong 0.6 phong_size 40 };

superellipsoid { <0.2, 0.2> pigment { color rgb <0.9, 0.3, 0.2> } finish { F }
  rotate <20, 35, 0> translate <-2.6, 0.2, 0> }
superellipsoid { <1, 0.25> pigment { color rgb <0.2, 0.6, 0.9> } finish { F }
  scale <1, 0.5, 0.8> rotate <-30, 10, 15> translate <0, 0.0, -0.6> }
superellipsoid { <2.5, 2.5> pigment { color rgb <0.9, 0.8, 0.2> } finish { F }
  scale 0.8 rotate <10, 45, 5> translate <2.5, 0.1, 0> }
superellipsoid { <1, 1> pigment { color rgb <0.3, 0.8, 0.4> } finish { F specular 0.4 }
  scale <0.6, 0.3, 0.6> translate <-1.2, 1.7, 1.5> }
intersection {
  superellipsoid { <0.5, 0.8> scale 0.7 rotate <0, 30, 0> }
  plane { <1, 1, -1>, 0.2 }
  pigment { color rgb <0.8, 0.4, 0.9> } finish { F }
  translate <1.2, 1.6, 1.8>
}
difference {
  superellipsoid { <0.3, 0.6> }
  box { <-0.6, -0.6, -2>, <0.6, 0.6, 0> }
  pigment { color rgb <0.95, 0.6, 0.3> } finish { F }
  scale 0.6 rotate <-20, -30, 0> translate <-0.2, 1.3, 3>
}
