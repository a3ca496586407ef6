// Layered textures: several `texture { }` on one object, the last on top. Upper layers
// with filter and transmit show the ones below, each layer lit with its own finish and
// normal; a declared layered texture reused with a transform and a changed top pigment;
// reflections from two layers; a layered glass ball refracting; shadows filtered by
// every layer.
#version 3.7;
global_settings { assumed_gamma 1.0 }
background { rgb <0.25, 0.3, 0.4> }
camera { location <0, 3, -7> look_at <0, 0.8, 0> right x*image_width/image_height }
light_source { <-5, 9, -6> color rgb 1 }
light_source { <6, 4, -2> color rgb <0.4, 0.4, 0.5> }

#declare Spotty =
  texture { pigment { checker rgb <0.8, 0.2, 0.1> rgb <0.9, 0.8, 0.3> scale 0.5 } finish { phong 0.6 } }
  texture {
    pigment { bozo color_map { [0.4 rgbt <0.1, 0.3, 0.9, 0>] [0.6 rgbt <1, 1, 1, 1>] } scale 0.3 }
    normal { bumps 0.6 scale 0.2 }
    finish { specular 0.7 roughness 0.02 }
  }

plane { y, 0
  texture { pigment { rgb <0.6, 0.6, 0.55> } }
  texture { pigment { gradient x color_map { [0.5 rgbf <0.2, 0.5, 0.2, 0.7>] [0.5 rgbt 1] } } }
  texture { pigment { gradient z color_map { [0.7 rgbt 1] [0.7 rgbf <0.8, 0.2, 0.2, 0.4>] } } finish { reflection 0.2 } }
}
sphere { <-2, 1, 0.5>, 1 texture { Spotty } }
sphere { <0.2, 0.8, 0.8>, 0.8 texture { Spotty rotate <0, 40, 20> scale 1.5 } }
sphere { <2.1, 0.9, 0>, 0.9
  texture { Spotty pigment { rgbt <0.2, 0.9, 0.3, 0.5> } }
  texture { pigment { rgbf <1, 1, 1, 0.9> } finish { reflection 0.4 } }
}
// A ball whose layers let light through to an interior.
sphere { <-0.6, 0.45, -1.8>, 0.45
  texture { pigment { rgbf <0.9, 0.9, 1, 0.9> } finish { reflection 0.1 } }
  texture { pigment { radial frequency 6 color_map { [0.5 rgbt 1] [0.5 rgbf <1, 0.5, 0, 0.6>] } } }
  interior { ior 1.5 }
}
// An opaque top layer hides the one below except where it is clear.
box { <0.7, 0, -2.2>, <1.5, 0.8, -1.4>
  texture { pigment { rgb <0.1, 0.2, 0.7> } finish { reflection 0.3 } }
  texture { pigment { checker rgb <0.9, 0.9, 0.9> rgbt 1 scale 0.2 } normal { dents 0.5 scale 0.1 } }
  rotate y*20
}
