// #switch with #case, #range, #else and #break; #ifdef/#ifndef/#elseif; #undef; #local
// in a macro; strings (concat, str, substr, strlen, comparisons); ? :; logic operators;
// transform and matrix; declared textures, finishes and objects reused; #default.
#version 3.7;
global_settings { assumed_gamma 1 }
#include "palette.inc"

#default { finish { ambient 0.05 diffuse 0.7 } }
camera { location <0, 1.5, -7> look_at <0, 0.3, 0> }
light_source { <-5, 8, -6> rgb 1 }

#declare Shiny = finish { phong 0.9 phong_size 60 }
#declare Red_Tex = texture { pigment { rgb <0.9, 0.15, 0.1> } finish { Shiny } }
#declare Ball = sphere { 0, 0.5 }
#declare Tilt = transform { rotate <0, 0, 30> translate <0, 0.2, 0> }

#declare Grid = array[2][3] { { 1, 2, 3 }, { 4, 5, 6 } }
#declare Picks = array[4]
#for (I, 0, 3)
  #switch (I)
    #case (0)
      #declare Picks[I] = Grid[0][2];
    #break
    #range (1, 2)
      #declare Picks[I] = Grid[1][I];
    #break
    #else
      #declare Picks[I] = -1;
  #end
#end

#declare Name = concat("ball-", str(Picks[1], 0, 0));
#if (strlen(Name) = 6 & substr(Name, 1, 4) = "ball")
  object { Ball texture { Red_Tex } translate <-2.2, 0, 0> }
#elseif (1)
  sphere { 0, 3 }
#end

#ifdef (Undefined_Thing)
  sphere { 0, 3 }
#else
  #ifndef (Palette_Inc)
    sphere { 0, 3 }
  #else
    object { Ball pigment { Blend(0.5) } finish { Shiny } transform Tilt translate <-0.8, 0, 0> }
  #end
#end

#macro Scaled(S)
  #local Twice = S * 2;
  object { Ball scale Twice }
#end
object { Scaled(((Picks[3] < 0) ? 0.35 : 1)) pigment { Cool } translate <0.6, 0, 0> }

#declare Gone = 1;
#undef Gone
#ifndef (Gone)
  sphere { 0, 0.4 pigment { Warm } matrix <1, 0, 0, 0.4, 1, 0, 0, 0, 1, 2.0, 0, 0> }
#end
#if (!(Picks[0] = 3) | Picks[2] != 6)
  sphere { 0, 3 }
#end

triangle { <-4, -0.5, -2>, <4, -0.5, -2>, <0, -0.5, 5> pigment { Pale } }
