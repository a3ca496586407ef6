// polynomial { N, xyz(i, j, k): c, … }: a torus written term by term (order 4, sturm),
// a sphere whose constant term is written twice (the last one counts), and a monkey
// saddle x³ − 3xy² − z clipped by a box (order 3), each transformed.
#version 3.7;
global_settings { assumed_gamma 1 }

camera {
  location <0, 4, -7>
  look_at <0, 0.6, 0>
  angle 50
}
light_source { <-6, 10, -8> color rgb 1 }
light_source { <6, 4, -6> color rgb 0.35 shadowless }

plane { y, -0.6 pigment { checker color rgb 0.85 color rgb 0.6 } }

// (x² + y² + z² + R² − r²)² − 4R²(x² + z²), R = 1, r = 0.35
polynomial {
  4,
  xyz(4, 0, 0): 1, xyz(0, 4, 0): 1, xyz(0, 0, 4): 1,
  xyz(2, 2, 0): 2, xyz(2, 0, 2): 2, xyz(0, 2, 2): 2,
  xyz(2, 0, 0): -2.245, xyz(0, 2, 0): 1.755, xyz(0, 0, 2): -2.245,
  xyz(0, 0, 0): 0.77000625
  sturm
  pigment { color rgb <0.9, 0.4, 0.2> }
  finish { phong 0.6 }
  rotate <-30, 0, 15>
  translate <-2.2, 0.5, 0.5>
}

polynomial {
  2
  xyz(2, 0, 0): 1 xyz(0, 2, 0): 1 xyz(0, 0, 2): 1
  xyz(0, 0, 0): -4
  xyz(0, 0, 0): -1
  pigment { color rgb <0.2, 0.5, 0.9> }
  finish { specular 0.5 }
  scale <0.8, 1.1, 0.8>
  translate <0.3, 0.6, 1.5>
}

polynomial {
  3,
  xyz(3, 0, 0): 1, xyz(1, 2, 0): -3, xyz(0, 0, 1): -1
  clipped_by { box { -1, 1 } }
  pigment { color rgb <0.3, 0.8, 0.35> }
  rotate <-90, 0, 0>
  scale 0.8
  rotate <0, -30, 0>
  translate <2.3, 0.4, -0.8>
}
