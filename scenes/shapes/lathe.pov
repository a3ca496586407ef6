// Lathes with every spline kind: a linear stepped tower, a quadratic bowl, a cubic vase
// tilted and squashed, a Bezier bell, and a cubic solid cut by a box in a difference and
// by a plane in an intersection; a grazing Bezier ring lies flat in front. The bowl
// uses the Sturm solver.
#version 3.7;
global_settings { assumed_gamma 1 }

camera {
  location <0, 3, -8>
  look_at <0, 0.8, 0>
  right x*image_width/image_height
}
light_source { <-5, 9, -7> color rgb 1 }
light_source { <6, 3, -6> color rgb <0.3, 0.35, 0.4> }

plane { y, 0 pigment { checker color rgb 0.85 color rgb 0.5 scale 0.8 } finish { diffuse 0.8 ambient 0.1 } }

#declare F = finish { ambient 0.12 diffuse 0.75 phong 0.5 phong_size 30 };

lathe { linear_spline 8, <0, 0>, <0.8, 0>, <0.8, 0.5>, <0.5, 0.5>, <0.5, 1.4>, <0.3, 1.4>, <0.3, 2>, <0, 2.2>
  pigment { color rgb <0.8, 0.3, 0.25> } finish { F } rotate <0, 20, 0> translate <-2.8, 0, 0.8> }
lathe { quadratic_spline 6, <0, -0.3>, <0.1, 0>, <0.8, 0.3>, <1, 0.9>, <0.9, 1>, <0.7, 1.1> sturm
  pigment { color rgb <0.3, 0.6, 0.9> } finish { F } translate <-0.6, 0, 1.8> }
lathe { cubic_spline 7, <0, -0.5>, <0, 0>, <0.6, 0.2>, <0.3, 1.0>, <0.5, 1.6>, <0.2, 2.0>, <0, 2.5>
  pigment { color rgb <0.3, 0.8, 0.4> } finish { F }
  scale <1.2, 0.8, 0.7> rotate <0, 0, -30> translate <2.2, 0.5, 0.8> }
lathe { bezier_spline 8, <0, 1.6>, <0.3, 1.6>, <0.2, 0.9>, <0.7, 0.3>, <0.7, 0.3>, <0.8, 0.1>, <0.8, 0>, <0, 0>
  pigment { color rgb <0.9, 0.75, 0.3> } finish { F } translate <0.9, 0, 1.4> }
lathe { bezier_spline 4, <0.5, 0>, <0.6, 0.4>, <1.0, 0.4>, <1.1, 0>
  pigment { color rgb <0.9, 0.5, 0.7> } finish { F } scale <1, 0.3, 1> translate <0.3, 0, -2.2> }
difference {
  lathe { cubic_spline 6, <0, -0.2>, <0, 0>, <0.7, 0.3>, <0.6, 1.1>, <0, 1.4>, <0, 1.6> }
  box { <-1, 0.5, -1>, <0, 2, 0> }
  pigment { color rgb <0.7, 0.4, 0.9> } finish { F }
  rotate <0, 40, 0> translate <-1.9, 0, -1.5>
}
intersection {
  lathe { linear_spline 4, <0, 0>, <0.7, 0>, <0.4, 1.2>, <0, 1.2> }
  plane { <1, 0.5, -0.4>, 0.1 }
  pigment { color rgb <0.95, 0.6, 0.3> } finish { F }
  translate <2.3, 0, -1.6>
}
