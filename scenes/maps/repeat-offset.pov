// image_map, image_pattern and bump_map with repeat and offset: the image repeated 2 by
// 3 times per unit square and shifted by a quarter and a tenth, a spherical map repeated
// 3 times around with bilinear interpolation, a cylindrical map with once (the offset
// moves the single copy), an image_pattern repeated with a float, and a bump_map
// repeated and offset.

background { rgb <1, 1, 1> }
camera { location <0, 0.4, -4> look_at <0, 0, 0> }
light_source { <1000, 1000, -1000> rgb <1, 1, 1> }
light_source { <0, 0, -1000> rgb 0.5 }

box {
  <-2.2, -1.5, 0.5>, <2.2, 1.5, 0.6>
  pigment { image_map { png "tiles.png" repeat <2, 3> offset <0.25, 0.1> } scale 1.3 }
}
sphere {
  <-1.3, 0.6, -0.5>, 0.6
  pigment { image_map { png "tiles.png" map_type 1 interpolate 2 repeat <3, 1> } rotate y * 20 }
}
cylinder {
  <0, -0.2, -0.5>, <0, 1.2, -0.5>, 0.45
  pigment {
    image_map { png "tiles.png" map_type 2 once repeat <1, 2> offset <0.3, -0.2> }
    translate y * -0.2 scale <1, 1.4, 1>
  }
}
sphere {
  <1.3, 0.6, -0.5>, 0.6
  pigment {
    image_pattern { png "tiles.png" repeat 2 offset <0.5, 0> }
    color_map { [0 rgb <0.1, 0, 0.3>] [1 rgb <1, 0.9, 0.4>] }
    scale 0.8
  }
}
box {
  <-1.8, -1.2, -0.6>, <1.8, -0.62, -0.5>
  pigment { rgb <0.7, 0.8, 0.9> }
  normal { bump_map { png "tiles.png" repeat <4, 1> offset <0.1, 0.5> bump_size 2 } scale 0.7 }
}
