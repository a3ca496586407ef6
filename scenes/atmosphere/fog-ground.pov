// Ground fog (fog_type 2: fog_offset, fog_alt, turbulence, an up vector turned by a
// rotation) with a constant fog on top of it; a hollow glass box where the fog goes
// on inside and a solid one where it does not; sky_sphere behind.
#version 3.7;
global_settings { assumed_gamma 1 }

camera { location <0, 2, -8> look_at <0, 1, 0> angle 60 }
light_source { <-5, 10, -6> rgb 1 }

sky_sphere { pigment { gradient y color_map { [0 rgb <0.8, 0.8, 0.9>] [1 rgb <0.2, 0.3, 0.7>] } } }

#declare Mist = fog {
  fog_type 2
  distance 5
  color rgbf <0.9, 0.9, 1, 0.2>
  fog_offset 0.2
  fog_alt 0.4
  turbulence 0.8
  turb_depth 0.3
}
fog { Mist rotate z * 8 }
fog { distance 150 color rgbt <0.6, 0.5, 0.4, 0.1> }

plane { y, 0 pigment { checker rgb 0.8 rgb 0.25 } }
box { <-3, 0, -1>, <-1, 2.5, 1> pigment { rgbt <1, 1, 1, 0.9> } hollow }
box { <1, 0, -1>, <3, 2.5, 1> pigment { rgbt <1, 1, 1, 0.9> } }
sphere { <0, 0.6, 6>, 0.6 pigment { rgb <0.9, 0.3, 0.2> } }
sphere { <-4, 0.6, 12>, 0.6 pigment { rgb <0.2, 0.8, 0.3> } }
