// #fopen … read and #read of a data file beside the scene (a string, then floats and
// vectors, signed and in exponent form); #read until the file ends, when its identifier
// is undeclared.
#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <0, 1, -6> look_at 0 }
light_source { <-4, 6, -5> rgb 1 }

#fopen Points "points.txt" read
#read (Points, Title, Count)
#declare Read = 0;
#while (defined(Points))
  #read (Points, X, Colour, Radius)
  #if (defined(Radius))
    sphere { <X, 0, 0>, Radius pigment { rgb Colour } finish { phong 0.4 } }
    #declare Read = Read + 1;
    #undef Radius
  #end
#end
#if (Read != Count | strcmp(Title, "spheres") != 0)
  #error "the data file was not read as POV-Ray reads it"
#end
triangle { <-4, -0.5, -2>, <4, -0.5, -2>, <0, -0.5, 5> pigment { rgb 0.6 } }
