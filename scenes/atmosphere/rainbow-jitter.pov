// Rainbows with jitter: each ray that falls in a jittered bow draws the next number of
// POV-Ray's random sequence, so the grain depends on the order rays are traced in,
// reflected rays included.
#version 3.7;
global_settings { assumed_gamma 1 }

camera { location <0, 1, -5> look_at <0, 3, 10> angle 90 }
background { rgb <0.2, 0.3, 0.5> }
rainbow {
  angle 42 width 8 jitter 0.02
  direction <0, -0.3, 1>
  color_map {
    [0.0 rgbt <1, 0, 1, 1>] [0.2 rgbt <0, 0, 1, 0.5>] [0.4 rgbt <0, 1, 0, 0.5>]
    [0.6 rgbt <1, 1, 0, 0.5>] [0.8 rgbt <1, 0, 0, 0.5>] [1 rgbt <1, 0, 0, 1>]
  }
}
rainbow {
  angle 50 width 3 jitter 0.1
  direction <0.1, -0.3, 1>
  arc_angle 100
  color_map { [0 rgbt <1, 1, 1, 1>] [0.5 rgbt <1, 1, 1, 0.3>] [1 rgbt <1, 1, 1, 1>] }
}
light_source { <5, 10, -6> rgb 1 }
plane { y, 0 pigment { rgb 0.4 } }
sphere { <-1.5, 1.5, 3>, 1.5 pigment { rgb 0.1 } finish { reflection 0.8 } }
