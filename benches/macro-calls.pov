// Parse-speed benchmark: 100,000 macro calls in a #while loop, each with a #local, then a
// small image. Rendered by benches/vs_povray.sh with both renderers; nearly all of the
// time is parsing.
#version 3.7;
global_settings { assumed_gamma 1 }
#macro Add(A, B)
  #local C = A + B * 2;
  C
#end
#declare I = 0;
#declare S = 0;
#while (I < 100000)
  #declare S = S + Add(I, 1);
  #declare I = I + 1;
#end
camera { location <0, 0, -4> look_at 0 }
light_source { <5, 5, -5> rgb 1 }
sphere { 0, 1 pigment { rgb <1, 0.5, 0.2> * (S > 0) } }
