// sky_sphere: three layered pigments (a gradient, clouds with transmit, a filtering
// tint band), turned and squashed as a whole, with emission; a declared sky reused and
// added to; a mirror ball and a glass ball that see the sky.
#version 3.7;
global_settings { assumed_gamma 1 }

camera { location <0, 1.2, -6> look_at <0, 1.4, 0> angle 70 }
light_source { <-5, 8, -6> rgb 1 }

#declare Base = sky_sphere {
  pigment {
    gradient y
    color_map { [0 rgb <0.9, 0.7, 0.5>] [0.3 rgb <0.3, 0.5, 0.9>] [1 rgb <0.05, 0.1, 0.4>] }
  }
}

sky_sphere {
  Base
  pigment {
    bozo turbulence 0.6 octaves 5
    color_map {
      [0.0 rgbt <1, 1, 1, 1>]
      [0.5 rgbt <1, 1, 1, 1>]
      [0.7 rgbt <0.95, 0.95, 1, 0.3>]
      [1.0 rgbt <0.8, 0.8, 0.85, 0>]
    }
    scale <0.4, 0.15, 0.4>
  }
  pigment {
    gradient x
    color_map { [0 rgbf <1, 0.4, 0.4, 1>] [0.5 rgbft <0.6, 1, 0.6, 0.6, 0.2>] [1 rgbf <1, 0.4, 0.4, 1>] }
    scale 2
    translate -1
  }
  emission rgb <1.1, 1, 0.95>
  rotate <10, 25, 0>
  scale <1, 0.8, 1>
}

plane { y, 0 pigment { checker rgb 0.8 rgb 0.3 } finish { reflection 0.2 } }
sphere { <-1.3, 1, 0>, 1 pigment { rgb 0.1 } finish { reflection 0.9 ambient 0 diffuse 0.1 } }
sphere { <1.3, 1, 0>, 1 pigment { rgbf <0.9, 1, 0.9, 0.9> } interior { ior 1.4 } }
