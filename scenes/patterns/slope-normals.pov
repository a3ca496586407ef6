// slope sees the normal as the normal patterns left it (POV-Ray's PNormal): in a
// texture_map the entry below the value is lit after the one above and its slope sees the
// bumps that one left; an entry's own normal is seen in the texture_map's space; a lower
// layer sees the bumps of the layer above.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1, -5> look_at 0 angle 45 }
light_source { <10, 20, -20> rgb 1 }
background { rgb <0.2, 0.2, 0.3> }
sphere { <-1.1, 0, 0>, 1
  texture { gradient x scale 2 translate -x
    texture_map {
      [0.2 pigment { slope y color_map { [0 rgb <1,0,0>] [1 rgb <0,0,1>] } } ]
      [0.8 pigment { rgb <0.5, 0.9, 0.5> } normal { bumps 1 scale 0.1 } ]
    }
  }
}
sphere { <1.1, 0, 0>, 1
  texture { bozo scale <0.5, 2, 1>
    texture_map {
      [0.5 pigment { slope y color_map { [0 rgb <1,1,0>] [1 rgb <0,0.5,1>] } } normal { dents 1 scale 0.2 } ]
      [0.5 pigment { slope x color_map { [0 rgb 0] [1 rgb 1] } } ]
    }
  }
}
sphere { <0, 1.3, 0>, 0.6
  texture { pigment { rgb <0.5,0.5,0.5> } normal { bumps 1 scale 0.1 } }
  texture { pigment { slope { z, 0.2, 0.8 } color_map { [0 rgbt <1,0,1,0.5>] [1 rgbt <0,1,0,0.8>] } } }
}
