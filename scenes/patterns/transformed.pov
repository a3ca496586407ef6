// a transformed texture: pigment transforms, texture transforms, then object transforms (non-uniform scale, rotation, translation), with a bump normal.

background { rgb <1, 1, 1> }
camera { location <0,0,-3> look_at <0,0,0> }
light_source { <1000,1000,-1000> rgb <1,1,1> }
light_source { <0,0,-1000> rgb 0.5 }
sphere { <0,0,0>, 1 texture { pigment { checker rgb <0.9,0.3,0.1>, rgb <0.1,0.3,0.9> scale 0.3 rotate z*30 } normal { bumps 0.4 scale 0.2 } rotate y*20 } scale <1.2,0.8,1> rotate <10,30,0> translate <0.1,0,0.5> finish { phong 0.6 } }
