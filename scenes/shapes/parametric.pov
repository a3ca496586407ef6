// Parametric surfaces: a dome in a sphere container, a wavy ribbon in a box with
// precomputed bounds, and a bent cone stretched and turned.
#version 3.7;
global_settings { assumed_gamma 1 }

camera {
  location <0, 3.2, -7.5>
  look_at <0, 0.8, 0>
  right x*image_width/image_height
}
light_source { <-5, 9, -7> color rgb 1 }
light_source { <6, 3, -6> color rgb <0.3, 0.35, 0.4> }

plane { y, 0 pigment { checker color rgb 0.85 color rgb 0.5 scale 0.8 } finish { diffuse 0.8 ambient 0.1 } }

#declare F = finish { ambient 0.12 diffuse 0.75 phong 0.5 phong_size 30 };

parametric {
  function { 0.6*cos(u)*sin(v) }
  function { 0.6*cos(v) }
  function { 0.6*sin(u)*sin(v) }
  <0, 0>, <2*pi, 0.5*pi>
  contained_by { sphere { 0, 0.65 } }
  max_gradient 0.7
  accuracy 0.005
  precompute 12, x, y, z
  pigment { color rgb <0.8, 0.3, 0.25> } finish { F }
  rotate <-20, 0, 0> translate <-2.1, 0.3, 0.6>
}

parametric {
  function { u }
  function { 0.25*sin(3*u)*cos(2*v) }
  function { v }
  <-1, -0.6>, <1, 0.6>
  contained_by { box { <-1, -0.3, -0.6>, <1, 0.3, 0.6> } }
  precompute 10, x, y, z
  max_gradient 1.6
  pigment { color rgb <0.3, 0.8, 0.4> } finish { F }
  translate <0.4, 0.6, 1.8>
}

parametric {
  function { (0.2 + 0.4*v)*cos(u) + 0.3*v*v }, function { 1.6*v }, function { (0.2 + 0.4*v)*sin(u) }
  <0, 0>, <2*pi, 1>
  contained_by { box { <-0.7, 0, -0.7>, <1, 1.7, 0.7> } }
  max_gradient 1.7
  precompute 12, x, y, z
  pigment { color rgb <0.3, 0.6, 0.9> } finish { F }
  scale <1, 0.8, 1.3> rotate <0, 40, 0> translate <2.3, 0, 0.2>
}
