// Julia fractals: the default quaternion square, a quaternion cube with a tilted slice,
// hypercomplex square, reciprocal and sine, one turned and scaled, one cut by a box in
// an intersection (all its crossings), and few iterations with a coarse precision.
#version 3.7;
global_settings { assumed_gamma 1 }

camera {
  location <0, 6, -10>
  look_at <0, 0.4, 0>
  right x*image_width/image_height
}
light_source { <-6, 9, -7> color rgb <1, 0.95, 0.9> }
light_source { <5, 5, -6> color rgb <0.35, 0.4, 0.5> }

plane { y, -1 pigment { checker color rgb 0.8 color rgb 0.45 } finish { diffuse 0.8 ambient 0.1 } }

#declare F = finish { ambient 0.12 diffuse 0.75 phong 0.6 phong_size 40 };

// Defaults: quaternion, sqr, 20 iterations, precision 20.
julia_fractal { <-0.083, 0.0, -0.83, -0.025>
  pigment { color rgb <0.9, 0.3, 0.2> } finish { F }
  translate <-3.4, 0.2, -1.2> }
// Quaternion cube, a tilted slice.
julia_fractal { <-0.5, 0.3, 0.2, 0.1> quaternion cube
  max_iteration 8 precision 40 slice <0.3, 0, 0, 1>, 0.1
  pigment { color rgb <0.2, 0.6, 0.9> } finish { F }
  rotate <20, 30, 0> translate <-1.0, 0.2, -1.4> }
// Hypercomplex square, turned and squashed.
julia_fractal { <-0.162, 0.163, 0.560, -0.599> hypercomplex sqr
  max_iteration 10 precision 30
  pigment { color rgb <0.9, 0.8, 0.2> } finish { F }
  scale <0.8, 0.6, 0.8> rotate <0, -30, 40> translate <1.2, 0.1, -1.4> }
// Hypercomplex reciprocal.
julia_fractal { <0.2, 0.3, -0.4, 0.1> hypercomplex reciprocal
  max_iteration 6 precision 20
  pigment { color rgb <0.3, 0.8, 0.4> } finish { F specular 0.4 }
  scale 0.3 translate <3.6, 0, -1.0> }
// Hypercomplex sine, cut by a box: every crossing of the ray counts.
intersection {
  julia_fractal { <1, 0.1, 0, 0> hypercomplex sin max_iteration 6 precision 20
    scale 0.6 }
  box { <-3, -0.5, -3>, <3, 3, 0.2> }
  pigment { color rgb <0.8, 0.4, 0.9> } finish { F }
  rotate <0, 30, 0> translate <-2.2, 0.3, 2.5> }
// Few iterations and a coarse precision.
julia_fractal { <-0.4, 0.6, 0, 0> max_iteration 3 precision 5
  pigment { color rgb <0.95, 0.6, 0.3> } finish { F }
  rotate <90, 0, 0> translate <1.9, 0.2, 2.5> }
