// Rainbows: a full bow and a second one cut to an arc with a soft falloff
// (arc_angle, falloff_angle), a colour map with transmit, an up vector not at right
// angles to the direction; fog and a sky behind them. (A rainbow copied from a declared
// one shares its colour map in POV-Ray 3.7, which then frees it twice at exit, so the
// common part is a macro here.)
#version 3.7;
global_settings { assumed_gamma 1 }

camera { location <0, 1, -5> look_at <0, 3, 10> angle 90 }
light_source { <5, 10, -6> rgb 1 }

sky_sphere { pigment { gradient y color_map { [0 rgb <0.5, 0.6, 0.7>] [1 rgb <0.1, 0.2, 0.5>] } } }

#macro Bow()
  angle 42.5
  width 5
  distance 1.0e7
  direction <-0.2, -0.2, 1>
  color_map {
    [0.000 rgbt <1.0, 0.5, 1.0, 1.0>]
    [0.100 rgbt <1.0, 0.5, 1.0, 0.4>]
    [0.214 rgbt <0.5, 0.5, 1.0, 0.4>]
    [0.328 rgbt <0.2, 0.2, 1.0, 0.4>]
    [0.442 rgbt <0.2, 1.0, 1.0, 0.4>]
    [0.556 rgbt <0.2, 1.0, 0.2, 0.4>]
    [0.670 rgbt <1.0, 1.0, 0.2, 0.4>]
    [0.784 rgbt <1.0, 0.5, 0.2, 0.4>]
    [0.900 rgbt <1.0, 0.2, 0.2, 0.4>]
    [1.000 rgbt <1.0, 0.2, 0.2, 1.0>]
  }
#end
rainbow { Bow() }
rainbow {
  Bow()
  angle 52 width 4
  arc_angle 120 falloff_angle 60
  up <0.3, 1, 0.2>
  distance 40
}

fog { distance 300 color rgbt <0.7, 0.7, 0.75, 0.2> }
plane { y, 0 pigment { checker rgb 0.7 rgb 0.3 scale 2 } }
sphere { <3, 1, 8>, 1 pigment { rgb <0.9, 0.4, 0.2> } finish { reflection 0.3 } }
