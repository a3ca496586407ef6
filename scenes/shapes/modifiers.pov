// Object modifiers that change what is drawn: double_illuminate (lit from behind),
// interior_texture (seen through an open cylinder and on a cut sphere), no_image (unseen,
// still casting a shadow), and inverse on a CSG (turned into an intersection).
#version 3.7;
global_settings { assumed_gamma 1 }

camera { location <0, 2.5, -6> look_at <0, 0.3, 0> angle 50 }
light_source { <0, 2, 7> rgb 0.9 }
light_source { <-5, 6, -6> rgb 0.5 }

plane { y, -1 pigment { checker rgb 0.85 rgb 0.55 } }

// Two discs lit from behind: only the double_illuminate one shows it.
disc { <-2.6, 0.6, 1>, z, 0.7 pigment { rgb <1, 0.5, 0.2> } double_illuminate }
disc { <-1.0, 0.6, 1>, z, 0.7 pigment { rgb <0.2, 0.5, 1> } }

// An open tube: its inside wears the interior texture.
cylinder {
  <0, -1, 0>, <0, 0.4, 0>, 0.5 open
  texture { pigment { rgb <0.3, 0.8, 0.4> } finish { phong 0.4 } }
  interior_texture { pigment { rgb <0.9, 0.3, 0.6> } }
  rotate x * -25
  translate <1.3, 0, -0.8>
}

// A sphere cut open by clipped_by: the far inside shows the interior texture.
sphere {
  <2.9, 0.3, 0.3>, 0.7
  clipped_by { plane { <0, 0.3, -1>, 0.1 translate <2.9, 0.3, 0.3> } }
  texture { pigment { rgb <0.9, 0.8, 0.3> } }
  interior_texture { pigment { rgb <0.3, 0.6, 0.9> } }
}

// A solid hemisphere (a sphere less a box): the flat face is the box's, inverted.
difference {
  sphere { 0, 0.6 }
  box { <-1, 0, -1>, <1, 1, 1> }
  texture { pigment { rgb <0.8, 0.8, 0.8> } }
  interior_texture { pigment { rgb <1, 0, 0> } }
  rotate x * -60
  translate <-0.5, -0.1, -2>
}

// The inverse of a union of two spheres, intersected with a box: a box with two bites.
intersection {
  box { -0.5, 0.5 }
  union { sphere { <0.5, 0.5, -0.5>, 0.45 } sphere { <-0.5, -0.5, -0.5>, 0.45 } inverse }
  pigment { rgb <0.6, 0.4, 0.9> }
  rotate y * 30
  translate <-2.1, -0.5, -1.6>
}

// Unseen by the camera, its shadow on the floor.
sphere { <0.6, 1.6, -2.5>, 0.3 pigment { rgb 1 } no_image }
