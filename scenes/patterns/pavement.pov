// pavement: every pattern of every tile count for triangles, squares and hexagons (22,
// 56 and 34 of them), one square patch each seen from above, rows of 16 in that order.
// The exterior, interior and form options cycle through their values from patch to
// patch, so each pattern is drawn with one of the nine exterior/interior pairs and the
// forms (0 to 2, and 3 for squares) turn up in all of them.

camera {
  orthographic
  location <8, 10, 3.5>
  direction <0, -1, 0>
  right <16, 0, 0>
  up <0, 0, 7>
}

#declare Stone = color_map {
  [0.0 rgb <0.95, 0.85, 0.6>]
  [0.45 rgb <0.75, 0.45, 0.3>]
  [0.7 rgb <0.35, 0.15, 0.25>]
  [1.0 rgb <0.05, 0.05, 0.1>]
}

#declare Valid3 = array[6] { 1, 1, 1, 3, 4, 12 }
#declare Valid4 = array[6] { 1, 1, 2, 5, 12, 35 }
#declare Valid6 = array[5] { 1, 1, 3, 7, 22 }

#macro Patch(I, Sides, Tiles, Pat)
  #local Col = mod(I, 16);
  #local Row = div(I, 16);
  box {
    <Col + 0.03, -1, 6.97 - Row>, <Col + 0.97, 0, 6.03 - Row>
    pigment {
      pavement
      number_of_sides Sides
      number_of_tiles Tiles
      pattern Pat
      exterior mod(I, 3)
      interior mod(div(I, 3), 3)
      form mod(div(I, 9), 4)
      color_map { Stone }
      scale 0.16
      translate <Col + 0.5, 0, 6.5 - Row>
    }
    finish { ambient 1 diffuse 0 }
  }
#end

#declare I = 0;
#declare T = 0;
#while (T < 6)
  #declare P = 1;
  #while (P <= Valid3[T]) Patch(I, 3, T + 1, P) #declare I = I + 1; #declare P = P + 1; #end
  #declare T = T + 1;
#end
#declare T = 0;
#while (T < 6)
  #declare P = 1;
  #while (P <= Valid4[T]) Patch(I, 4, T + 1, P) #declare I = I + 1; #declare P = P + 1; #end
  #declare T = T + 1;
#end
#declare T = 0;
#while (T < 5)
  #declare P = 1;
  #while (P <= Valid6[T]) Patch(I, 6, T + 1, P) #declare I = I + 1; #declare P = P + 1; #end
  #declare T = T + 1;
#end
