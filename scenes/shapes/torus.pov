// Tori: upright, tilted and squashed, edge-on (grazing rays), with and without
// sturm, and cut open by CSG so the inside test shows.
#version 3.7;

global_settings { assumed_gamma 1 }

background { color rgb <0.2, 0.25, 0.35> }

camera {
  location <0, 5, -11>
  look_at <0, 0.6, 0>
  right x*image_width/image_height
}

light_source { <-8, 12, -6> color rgb 1 }
light_source { <6, 5, -9> color rgb <0.35, 0.35, 0.4> }

plane { y, -1.2 pigment { checker color rgb 0.85 color rgb 0.45 } finish { ambient 0.1 diffuse 0.8 } }

// Lying flat.
torus { 1.1, 0.35
  translate <-3.2, -0.4, 1.5>
  pigment { color rgb <0.9, 0.35, 0.25> }
  finish { ambient 0.1 diffuse 0.75 phong 0.6 phong_size 40 }
}

// Tilted and squashed, solved by Sturm sequences.
torus { 1.0, 0.3 sturm
  scale <1, 0.6, 1.4>
  rotate <60, 0, 25>
  translate <0, 0.6, 2>
  pigment { color rgb <0.3, 0.8, 0.35> }
  finish { ambient 0.1 diffuse 0.75 specular 0.5 roughness 0.02 }
}

// Edge-on: its plane holds the view direction, so the rays graze the tube.
torus { 0.9, 0.25
  rotate <20.66, 0, 0>
  translate <3.1, 0.4, 1.2>
  pigment { color rgb <0.3, 0.45, 0.95> }
  finish { ambient 0.1 diffuse 0.8 phong 0.4 }
}

// A fat torus whose hole has closed (major < minor), sturm off.
torus { 0.35, 0.5
  translate <-1.6, -0.7, -1.6>
  pigment { color rgb <0.95, 0.8, 0.3> }
  finish { ambient 0.1 diffuse 0.8 phong 0.5 }
}

// Cut open by a box: the cut faces are the box's, inside the torus.
difference {
  torus { 1.0, 0.4 rotate <-30, 0, 0> }
  box { <-2, -0.1, -2>, <2, 2, -0.2> }
  translate <1.6, -0.6, -1.8>
  pigment { color rgb <0.85, 0.4, 0.85> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 }
}

// The part of a sphere inside a torus (sturm on), and a torus clipped by a plane.
intersection {
  torus { 0.7, 0.45 sturm rotate <90, 0, 0> }
  sphere { <0.6, 0, 0>, 0.7 }
  translate <-0.2, -0.3, -2.6>
  pigment { color rgb <0.4, 0.9, 0.9> }
  finish { ambient 0.1 diffuse 0.8 }
}
