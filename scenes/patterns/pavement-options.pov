// pavement options up close: one pattern each of triangles, squares and hexagons with
// every exterior (rows) and interior (columns) at form 0, then forms 1 to 3; a declared
// pavement changed in place (its sides, tiles and pattern); pavement as a normal and as
// a texture pattern.

camera {
  orthographic
  location <5, 10, 3>
  direction <0, -1, 0>
  right <10, 0, 0>
  up <0, 0, 6>
}
light_source { <-20, 30, 10> rgb 1 }

#declare Stone = color_map {
  [0.0 rgb <0.95, 0.85, 0.6>]
  [0.3 rgb <0.85, 0.6, 0.35>]
  [0.6 rgb <0.5, 0.2, 0.2>]
  [1.0 rgb <0.05, 0.05, 0.1>]
}

#macro Patch(Col, Row, Sides, Tiles, Pat, Ext, Int, Form)
  box {
    <Col + 0.036, -1, 5.964 - Row>, <Col + 0.964, 0, 5.036 - Row>
    pigment {
      pavement number_of_sides Sides number_of_tiles Tiles pattern Pat
      exterior Ext interior Int form Form
      color_map { Stone }
      scale 0.22
      translate <Col + 0.5, 0, 5.5 - Row>
    }
    finish { ambient 1 diffuse 0 }
  }
#end

// Rows 0 to 2: exterior 0, 1, 2; columns: interior 0, 1, 2 for triangles (5 tiles,
// pattern 3), squares (4 tiles, pattern 4) and hexagons (3 tiles, pattern 2).
#declare E = 0;
#while (E < 3)
  #declare J = 0;
  #while (J < 3)
    Patch(J, E, 3, 5, 3, E, J, 0)
    Patch(J + 3, E, 4, 4, 4, E, J, 0)
    Patch(J + 6, E, 6, 3, 2, E, J, 0)
    #declare J = J + 1;
  #end
  #declare E = E + 1;
#end
// Row 3: forms 1, 2 (and 3 for squares) with exterior 1 and interior 2.
Patch(0, 3, 3, 6, 7, 1, 2, 1)
Patch(1, 3, 3, 6, 12, 1, 2, 2)
Patch(2, 3, 3, 4, 2, 2, 1, 3)
Patch(3, 3, 4, 5, 9, 1, 2, 1)
Patch(4, 3, 4, 6, 20, 2, 1, 2)
Patch(5, 3, 4, 6, 33, 1, 1, 3)
Patch(6, 3, 6, 4, 6, 0, 2, 1)
Patch(7, 3, 6, 5, 17, 0, 1, 2)
Patch(8, 3, 6, 5, 22, 1, 0, 4)
// Options out of their range wrap as POV-Ray keeps them: interior 4 is 1, form 5 is 2.
Patch(9, 3, 4, 3, 1, 5, 4, 5)
Patch(9, 0, 6, 2, 1, 0, 0, 0)
Patch(9, 1, 4, 2, 1, 1, 1, 1)
Patch(9, 2, 3, 3, 1, 2, 2, 2)

// Row 4: a declared pavement changed in place.
#declare Pave = pigment { pavement color_map { Stone } }
#declare K = 0;
#while (K < 5)
  box {
    <K * 2 + 0.036, -1, 1.964>, <K * 2 + 1.964, 0, 1.036>
    pigment {
      Pave
      #switch (K)
        #case (1) number_of_sides 4 #break
        #case (2) number_of_sides 4 number_of_tiles 5 pattern 7 #break
        #case (3) number_of_sides 6 number_of_tiles 4 pattern 3 interior 2 #break
        #case (4) number_of_tiles 6 pattern 9 form 2 #break
      #end
      scale 0.2
      translate <K * 2 + 1, 0, 1.5>
    }
    finish { ambient 1 diffuse 0 }
  }
  #declare K = K + 1;
#end

// Row 5: pavement as a normal and as a texture pattern.
box {
  <0.036, -1, 0.964>, <4.964, 0, 0.036>
  pigment { rgb <0.8, 0.75, 0.65> }
  normal { pavement 1.2 number_of_sides 4 number_of_tiles 4 pattern 2 interior 2 form 2 scale 0.2 }
  finish { ambient 0.2 diffuse 0.8 }
}
box {
  <5.036, -1, 0.964>, <9.964, 0, 0.036>
  texture {
    pavement number_of_sides 6 number_of_tiles 2
    texture_map {
      [0.3 pigment { rgb <0.2, 0.5, 0.3> } finish { ambient 1 diffuse 0 }]
      [0.7 pigment { rgb <0.9, 0.9, 0.8> } normal { bumps 0.5 scale 0.05 } finish { ambient 0.2 diffuse 0.8 }]
    }
    scale 0.2
  }
}
