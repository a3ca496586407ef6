// Inside one normal's normal_map the entries see each other's normals (POV-Ray's PNormal):
// in an average each entry sees the one before it, in a map the entry below the value sees
// the one above it, which is perturbed first; a slope pigment over it all sees the result.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 0.6, -5> look_at <0, 0.3, 0> angle 48 }
light_source { <10, 20, -20> rgb 1 }
light_source { <-12, 6, -8> rgb 0.4 }
background { rgb <0.2, 0.2, 0.3> }
// An average: the second entry's slope picks dents or quilts by the bumps of the first.
sphere { <-1.15, 0, 0>, 1
  pigment { rgb <0.8, 0.75, 0.7> }
  normal { average
    normal_map {
      [1 bumps 1.2 scale 0.12]
      [1 slope y normal_map { [0.45 dents 2 scale 0.3] [0.55 quilted 1 scale 0.1] }]
    }
  }
}
// A map: where two entries blend, the slope normal below the value (an altitude under a
// sine wave) sees the bumps of the entry above it.
sphere { <1.15, 0, 0>, 1
  pigment { slope { y, 0.3, 1 } color_map { [0 rgb <0.9, 0.3, 0.1>] [1 rgb <0.2, 0.5, 0.9>] } }
  normal { gradient x scale 2 translate -x
    normal_map {
      [0.15 slope { y altitude y, -1, 1 } 1.5 sine_wave frequency 6]
      [0.85 bumps 1.5 scale 0.1]
    }
  }
}
// A slope pigment on the chained average, layered over a plain texture.
sphere { <0, 1.45, 0.6>, 0.55
  texture { pigment { rgb <0.4, 0.6, 0.4> } }
  texture {
    pigment { slope y color_map { [0 rgbt <1, 0, 1, 0.2>] [0.6 rgbt <1, 1, 0, 0.6>] [1 rgbt <0, 1, 1, 0.1>] } }
    normal { average
      normal_map {
        [1 wrinkles 1 scale 0.2]
        [2 slope x normal_map { [0.4 bumps 2 scale 0.05] [0.6 ripples 1 frequency 8] }]
      }
    }
  }
}
plane { y, -1 pigment { checker rgb 0.3 rgb 0.6 } }
