// #while, #for, #macro (recursion, by-reference arguments, a macro as a value),
// arrays with initialisers, seed/rand, #include of a file beside the scene.
#version 3.7;
global_settings { assumed_gamma 1 }
#include "palette.inc"
#include "palette.inc"   // a second time: the guard skips it

camera { location <0, 2.5, -9> look_at <0, 0.5, 0> angle 45 }
light_source { <-6, 9, -8> rgb 1 }
light_source { <7, 4, -3> rgb 0.4 shadowless }

#declare Heights = array[5] { 0.3, 0.6, 0.9, 1.2, 1.5 }
#declare R = seed(1234);

// A column of spheres, built by recursion.
#macro Column(Base, N, Size)
  #if (N > 0)
    sphere { Base, Size pigment { Blend(N / 5) } finish { phong 0.6 phong_size 30 } }
    Column(Base + y * Size * 1.6, N - 1, Size * 0.8)
  #end
#end

// Counts into the caller's variable: identifiers are passed by reference.
#macro Count(Counter)
  #declare Counter = Counter + 1;
#end

#declare Made = 0;
#for (I, 0, 4)
  Column(<(I - 2) * 1.6, -0.6, 0>, I + 1, 0.35 + Heights[I] * 0.1)
  Count(Made)
#end

#declare K = 0;
#while (K < 12)
  #local A = radians(K * 30);
  sphere {
    <3.6 * cos(A), -0.85 + 0.3 * rand(R), 3.6 * sin(A) + 2>, 0.15 + 0.1 * rand(R)
    pigment { color Pale * (0.5 + 0.5 * rand(R)) }
  }
  #declare K = K + 1;
#end

// Made is 5 here: one Count per column.
sphere { <0, -51, 0>, 50 pigment { checker rgb Made / 10 rgb 0.9 scale 0.5 } }
