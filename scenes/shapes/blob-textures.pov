// Blob components with textures of their own: the surface blends them by the
// components' fields. A component with a texture, one with only a pigment (on the
// default texture), one with a finish, components with none (the blob's texture), a
// patterned texture moved by the component's transform, a negative component, a
// cylinder, a transformed blob, and a blob with a partly transparent component.
#version 3.7;
global_settings { assumed_gamma 1 }

camera {
  location <0, 4.5, -9>
  look_at <0, 0.7, 0>
  angle 50
}
light_source { <-7, 11, -8> color rgb 1 }
light_source { <6, 5, -7> color rgb 0.35 }

plane { y, -0.6 pigment { checker color rgb 0.85 color rgb 0.55 } }

blob {
  threshold 0.5
  sphere { <-0.7, 0, 0>, 1.1, 1 texture { pigment { color rgb <0.9, 0.2, 0.15> } finish { phong 0.7 } } }
  sphere { <0.7, 0, 0>, 1.1, 1 pigment { color rgb <0.2, 0.4, 0.95> } }
  sphere { <0, 0.9, 0>, 1.0, 1 }
  cylinder { <0, -0.2, -0.9>, <0, -0.2, 0.9>, 0.6, 1.2
    pigment { checker color rgb <1, 0.9, 0.2> color rgb <0.2, 0.6, 0.3> scale 0.25 }
    rotate y * 30
  }
  sphere { <0, 0.4, -0.6>, 0.5, -0.8 }
  pigment { color rgb 0.8 }
  finish { specular 0.4 }
  translate <-2.3, 0.5, 0.5>
}

blob {
  threshold 0.4
  sphere { <0, 0, 0>, 1, 1 finish { ambient 0.4 diffuse 0.4 } }
  sphere { <0.9, 0.3, 0>, 0.9, 1 texture { pigment { color rgbt <0.3, 0.9, 0.4, 0.6> } } }
  sphere { <0.3, 1, 0.2>, 0.8, 1 pigment { bozo color_map { [0 color rgb 1] [1 color rgb <0.6, 0.1, 0.6>] } scale 0.3 } translate x * 0.2 }
  pigment { color rgb <0.95, 0.6, 0.2> }
  scale <1.2, 1, 1>
  rotate <0, -25, 10>
  translate <1.6, 0.1, -0.5>
}
