// Sphere sweeps of the three spline kinds: a linear zigzag with growing radii, a
// Catmull-Rom arch turned and moved (its spheres move, no matrix), a B-spline coil
// squashed by a non-uniform scale and tilted (a matrix), a uniformly scaled linear
// tube, and a cubic sweep cut by a box in a difference.
#version 3.7;
global_settings { assumed_gamma 1 }

camera {
  location <0, 3.2, -8>
  look_at <0, 0.9, 0>
  right x*image_width/image_height
}
light_source { <-5, 9, -7> color rgb 1 }
light_source { <6, 3, -6> color rgb <0.3, 0.35, 0.4> }

plane { y, 0 pigment { checker color rgb 0.85 color rgb 0.5 scale 0.8 } finish { diffuse 0.8 ambient 0.1 } }

#declare F = finish { ambient 0.12 diffuse 0.75 phong 0.5 phong_size 30 };

sphere_sweep { linear_spline 5,
  <-3.6, 0.3, 0.5>, 0.15, <-2.9, 1.4, 0.3>, 0.25, <-2.2, 0.4, 0.8>, 0.3, <-1.6, 1.7, 0.6>, 0.2,
  <-1.2, 0.5, 1.2>, 0.35
  pigment { color rgb <0.8, 0.3, 0.25> } finish { F } }

sphere_sweep { cubic_spline 6,
  <-1.2, -0.5, 0>, 0.1, <-0.9, 0.2, 0>, 0.2, <-0.3, 1.6, 0>, 0.25, <0.5, 1.8, 0>, 0.15,
  <1.0, 0.3, 0>, 0.3, <1.3, -0.5, 0>, 0.1
  tolerance 1e-4
  pigment { color rgb <0.3, 0.8, 0.4> } finish { F }
  rotate <0, -25, 0> translate <0.2, 0, 1.8> }

sphere_sweep { b_spline 8,
  <1, 0, 0>, 0.2, <0, 0.3, 1>, 0.2, <-1, 0.6, 0>, 0.25, <0, 0.9, -1>, 0.3,
  <1, 1.2, 0>, 0.3, <0, 1.5, 1>, 0.25, <-1, 1.8, 0>, 0.2, <0, 2.1, -1>, 0.15
  pigment { color rgb <0.3, 0.6, 0.9> } finish { F }
  scale <0.7, 1, 0.5> rotate <15, 0, -10> translate <2.6, 0, 0.9> }

sphere_sweep { linear_spline 3, <0, 0, 0>, 0.3, <1, 0.2, 0>, 0.2, <2, 0, 0.3>, 0.25
  pigment { color rgb <0.9, 0.75, 0.3> } finish { F }
  scale 0.8 translate <-0.6, 0.25, -2.4> }

difference {
  sphere_sweep { cubic_spline 5, <0, -0.5, 0>, 0.4, <0, 0.2, 0>, 0.45, <0.4, 0.9, 0>, 0.3,
    <1.1, 1.2, 0>, 0.35, <1.8, 1.0, 0>, 0.2 }
  box { <-1, 0.5, -1>, <3, 2, 0> }
  pigment { color rgb <0.7, 0.4, 0.9> } finish { F }
  rotate <0, 30, 0> translate <-2.6, 0, -1.6>
}
