// A rainbow with jitter: POV-Ray draws the jitter from its per-thread random sequence,
// povrs from a hash of the ray direction, so the grain differs.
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
plane { y, 0 pigment { rgb 0.4 } }
