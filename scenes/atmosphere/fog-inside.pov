// Edge cases: the camera inside a solid clear box (no fog until rays leave it) and a
// ground fog whose layer (fog_offset 2.5) holds the camera, seen up into a sky_sphere;
// a fog of zero distance (no effect); a hollow ball with a mirror ball in it.
#version 3.7;
global_settings { assumed_gamma 1 }

camera { location <0, 1, -6> look_at <0, 2.5, 0> angle 75 }
light_source { <-5, 10, -6> rgb 1 }

sky_sphere {
  pigment { gradient y color_map { [0 rgb <0.9, 0.8, 0.6>] [0.4 rgb <0.3, 0.5, 0.9>] } }
}

fog { fog_type 2 distance 6 color rgb <0.8, 0.85, 0.9> fog_offset 2.5 fog_alt 1.5 up <0, 1, 0.1> }
fog { distance 0 color rgb <1, 0, 0> }

// The camera's box: solid, so camera rays run without fog until they leave it.
box { <-1, 0.5, -7>, <1, 1.5, -5> pigment { rgbt <1, 1, 1, 1> } }

plane { y, 0 pigment { checker rgb 0.8 rgb 0.3 } }
sphere { <2.5, 1.5, 4>, 1.5 pigment { rgbt <1, 1, 1, 0.95> } hollow }
sphere { <2.5, 1.5, 4>, 0.6 pigment { rgb 0.1 } finish { reflection 0.8 } }
sphere { <-2.5, 4, 6>, 1 pigment { rgb <0.9, 0.3, 0.2> } }
