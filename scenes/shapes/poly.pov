// Polynomial surfaces: a quartic superellipsoid, a cubic, a poly of order 2 and
// one of order 6, a quartic torus clipped by a box (sturm on and off), seen from
// outside, from inside and transformed.
#version 3.7;

global_settings { assumed_gamma 1 }

background { color rgb <0.2, 0.22, 0.3> }

camera {
  location <0, 4.5, -10>
  look_at <0, 0.4, 0>
  right x*image_width/image_height
}

light_source { <-8, 11, -7> color rgb 1 }
light_source { <7, 5, -8> color rgb <0.3, 0.32, 0.35> }

plane { y, -1.5 pigment { checker color rgb 0.8 color rgb 0.45 } finish { ambient 0.1 diffuse 0.8 } }

// x⁴ + y⁴ + z⁴ = 1, squashed and turned.
quartic {
  <1, 0, 0, 0, 0, 0, 0, 0, 0, 0,
   0, 0, 0, 0, 0, 0, 0, 0, 0, 0,
   1, 0, 0, 0, 0, 0, 0, 0, 0, 0,
   1, 0, 0, 0, -1>
  scale <0.9, 0.6, 0.9>
  rotate <20, 35, 0>
  translate <-3.3, 0, 1.5>
  pigment { color rgb <0.9, 0.35, 0.3> }
  finish { ambient 0.1 diffuse 0.7 phong 0.6 phong_size 40 }
}

// The same with Sturm sequences.
quartic {
  <1, 0, 0, 0, 0, 0, 0, 0, 0, 0,
   0, 0, 0, 0, 0, 0, 0, 0, 0, 0,
   1, 0, 0, 0, 0, 0, 0, 0, 0, 0,
   1, 0, 0, 0, -1>
  sturm
  scale 0.7
  rotate <-30, 15, 10>
  translate <-1.2, 0.9, 3>
  pigment { color rgb <0.95, 0.6, 0.2> }
  finish { ambient 0.1 diffuse 0.7 phong 0.6 phong_size 40 }
}

// A torus of radii 1 and 0.35 as a quartic:
// (x² + y² + z²)² − 2(R² + r²)(x² + z²) + 2(R² − r²)y² + (R² − r²)² = 0,
// cut by a box (quartics are unbounded), turned up.
#declare R2 = 1;
#declare r2 = 0.35 * 0.35;
intersection {
  quartic {
    <1, 0, 0, 0, 2, 0, 0, 2, 0, -2 * (R2 + r2),
     0, 0, 0, 0, 0, 0, 0, 0, 0, 0,
     1, 0, 0, 2, 0, 2 * (R2 - r2), 0, 0, 0, 0,
     1, 0, -2 * (R2 + r2), 0, (R2 - r2) * (R2 - r2)>
  }
  box { <-1.5, -0.5, -1.5>, <1.5, 0.5, 1.5> }
  rotate <-70, 0, 0>
  translate <1.2, 0.6, 3>
  pigment { color rgb <0.35, 0.8, 0.4> }
  finish { ambient 0.1 diffuse 0.8 specular 0.5 roughness 0.03 }
}

// A cubic: the solid above the sheet y = x³ − x, inside a box.
intersection {
  cubic {
    <1, 0, 0, 0, 0, 0, 0, 0, 0, -1,
     0, 0, 0, 0, 0, -1, 0, 0, 0, 0>
  }
  box { <-1.4, -1.2, -0.8>, <1.4, 1.2, 0.8> }
  scale <0.8, 0.7, 1>
  translate <3.4, 0, 0.5>
  pigment { color rgb <0.3, 0.5, 0.95> }
  finish { ambient 0.1 diffuse 0.8 phong 0.4 }
}

// A sphere as a poly of order 2, stretched, seen through a cut from the front.
difference {
  poly { 2, <1, 0, 0, 0, 1, 0, 0, 1, 0, -1> }
  box { <-2, -0.2, -2>, <2, 2, 0> }
  scale <1.2, 0.8, 0.8>
  translate <-1.3, -0.6, -1.8>
  pigment { color rgb <0.85, 0.45, 0.85> }
  finish { ambient 0.1 diffuse 0.8 phong 0.4 }
}

// x⁶ + y⁶ + z⁶ + 6x²y²z² = 0.5 as a poly of order 6 (always Sturm), with a bite out of it.
difference {
  poly { 6,
    <1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0,
     0, 0, 6, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0,
     0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0, 0,
     0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0, -0.5> }
  sphere { <0.5, 0.5, -0.5>, 0.5 }
  translate <1.5, -0.5, -1.6>
  pigment { color rgb <0.4, 0.9, 0.9> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 }
}
