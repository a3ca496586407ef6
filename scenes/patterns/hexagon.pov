// hexagon: three colours on a sphere seen from the front (the tiling lies in the x-z plane, rotated to face the camera), and the default colours on the background sphere.

background { rgb <1, 1, 1> }
camera { location <0,0,-3> look_at <0,0,0> }
light_source { <1000,1000,-1000> rgb <1,1,1> }
light_source { <0,0,-1000> rgb 0.5 }
sphere { <0,0,40>, 30 pigment { hexagon scale 2 } finish { ambient 0.6 } }
sphere { <0,0,0>, 1 pigment { hexagon rgb <1,0.5,0>, rgb <0.2,0.2,0.2>, rgb 1 scale 0.2 rotate x*-90 } }
