// tiling: all 27 tilings side by side, seen from above, one square patch each (tiling 1
// at the top left, rows of six). The colour map runs through six hues, so the tile
// kinds of the tilings with several (their own bands of values) come out apart, and the
// ramp inside each band shows the value falling from the joints to the inside.

camera {
  orthographic
  location <3, 10, 2.5>
  direction <0, -1, 0>
  right <6, 0, 0>
  up <0, 0, 5>
}

#declare Hues = color_map {
  [0.0 rgb <0.1, 0.1, 0.5>]
  [0.2 rgb <0.1, 0.7, 0.9>]
  [0.4 rgb <0.2, 0.8, 0.2>]
  [0.6 rgb <0.95, 0.9, 0.2>]
  [0.8 rgb <0.9, 0.3, 0.1>]
  [1.0 rgb <0.3, 0.0, 0.1>]
}

#declare N = 1;
#while (N <= 27)
  #declare Col = mod(N - 1, 6);
  #declare Row = div(N - 1, 6);
  box {
    <Col + 0.03, -1, 4.97 - Row>, <Col + 0.97, 0, 4.03 - Row>
    pigment {
      tiling N
      color_map { Hues }
      // Penrose tilings grow from the origin: shown around it.
      #if (N >= 25) translate <0.3, 0, 0.2> scale 0.15 #else scale 0.14 #end
      translate <Col + 0.5, 0, 4.5 - Row>
    }
    finish { ambient 1 diffuse 0 }
  }
  #declare N = N + 1;
#end
