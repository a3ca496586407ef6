// height_field { function W, H { pigment { … } } }: the pigment's grey (in a 16-bit
// colour image, as POV-Ray makes it) gives the heights. The scene's noise_generator 1
// reaches the patterns of the functions read after it: the wrinkles that raise the
// field, and the granite of an isosurface's pattern function.
#version 3.7;
global_settings { assumed_gamma 1 noise_generator 1 }

camera { location <0, 5, -7> look_at <0, 0.3, 0> angle 50 }
light_source { <-6, 12, -8> color rgb 1 }
light_source { <7, 5, -6> color rgb 0.3 shadowless }
plane { y, -0.01 pigment { color rgb 0.7 } }

#declare Crust = pigment {
  pigment_pattern { wrinkles scale 0.2 }
  pigment_map {
    [0.5 wrinkles scale 0.25 color_map { [0 rgb 0.3] [0.6 rgb 0.9] }]
    [0.5 granite scale 0.08 color_map { [0 rgb 0.8] [1 rgb 1] }]
  }
}

height_field {
  function 120, 120 { pigment { Crust } }
  smooth
  pigment { color rgb <0.85, 0.7, 0.5> }
  translate <-0.5, 0, -0.5>
  scale <4, 0.6, 4>
  rotate y * 25
  translate <-1.3, 0, 0.5>
}

#declare Grain = function { pattern { granite scale 0.9 } }
isosurface {
  function { x * x + y * y + z * z - 1 + Grain(x, y, z) * 0.5 }
  contained_by { box { -1.5, 1.5 } }
  max_gradient 6
  pigment { color rgb <0.4, 0.6, 0.9> }
  translate <2.2, 1, 0>
}
