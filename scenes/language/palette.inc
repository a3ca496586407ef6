// Colours and a macro for the language scenes; included from this folder.
#ifndef (Palette_Inc)
#declare Palette_Inc = 1;
#local Saved_Version = version;
#version 3.5;
#declare Warm = rgb <1, 0.55, 0.2>;
#declare Cool = rgb <0.25, 0.45, 1>;
#declare Pale = rgb <0.9, 0.9, 0.8>;
// A colour between Warm and Cool, T from 0 to 1.
#macro Blend(T)
  color Warm * (1 - T) + Cool * T
#end
#version Saved_Version;
#end
