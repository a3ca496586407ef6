// Array elements where the grammar wants a colour or a pigment: `pigment { A[i] * k }`,
// `color A[i]`, a macro whose body is an element (as arrays.inc's Rand_Array_Item),
// and an initialiser of vectors written without commas between them, which POV-Ray
// reads as separate elements (a declared value is a sum, never a comparison).
#version 3.7;
global_settings { assumed_gamma 1 }

camera { location <0, 5, -9> look_at <0, 0.4, 0> angle 46 }
light_source { <-6, 12, -9> color rgb 1 }
light_source { <7, 5, -6> color rgb 0.3 shadowless }
plane { y, 0 pigment { checker color rgb 0.85 color rgb 0.6 } }

#declare Tints = array[5] {
  rgb <0.9, 0.3, 0.2>, rgb <0.95, 0.75, 0.2>, rgb <0.3, 0.8, 0.35>
  rgb <0.25, 0.5, 0.95>, rgb <0.7, 0.35, 0.85>
}
// Two dimensions, vectors without commas between them.
#declare Spots = array[2][5] {
  { <-3.2, 0.5, 1.8> <-1.6, 0.5, 1.8> <0, 0.5, 1.8> <1.6, 0.5, 1.8> <3.2, 0.5, 1.8> }
  { <-3.2, 0.5, -0.6> <-1.6, 0.5, -0.6> <0, 0.5, -0.6> <1.6, 0.5, -0.6> <3.2, 0.5, -0.6> }
}
#declare Woods = array[2] {
  pigment { wood turbulence 0.1 scale 0.2 color_map { [0 rgb <0.7, 0.45, 0.2>] [1 rgb <0.4, 0.2, 0.05>] } }
  pigment { gradient y scale 0.3 color_map { [0 rgb 1] [1 rgb <0.2, 0.4, 0.6>] } }
}

#macro Item(Arr, I)
  Arr[mod(I, dimension_size(Arr, 1))]
#end

#declare I = 0;
#while (I < 5)
  // Row 1: a scaled element as the whole pigment.
  sphere { Spots[0][I], 0.5 pigment { Tints[I] * (0.5 + I / 8) } finish { phong 0.3 } }
  // Row 2: an element after `color`, and one a macro gives.
  box {
    Spots[1][I] - 0.45, Spots[1][I] + 0.45
    texture {
      pigment { checker pigment { color Tints[4 - I] } pigment { Item(Woods, I) } scale 0.3 }
    }
  }
  #declare I = I + 1;
#end
// A macro's element with an operator after it.
cylinder { <0, 0.02, -2.6>, <0, 1.2, -2.6>, 0.4 pigment { Item(Tints, 7) * 0.6 + 0.1 } }
