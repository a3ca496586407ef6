// Transforms apply to the pigment and normal that exist when they are written: a normal
// added after an object transform is not moved by it, a pigment changed in place keeps
// the transforms already applied, texture transforms come before the object's.

background { rgb <1, 1, 1> }
camera { location <0,0,-3> look_at <0,0,0> }
light_source { <1000,1000,-1000> rgb <1,1,1> }
light_source { <0,0,-1000> rgb 0.5 }
sphere { <-1.1,0,0>, 1 pigment { rgb <0.9,0.7,0.3> } scale <1,0.8,1> rotate z*20 normal { bumps 0.7 scale 0.15 } pigment { checker rgb <0.9,0.7,0.3>, rgb <0.3,0.5,0.8> scale 0.4 } translate <0.1,0,0> finish { phong 0.5 } }
sphere { <1.1,0,0>, 1 texture { scale 0.5 normal { dents 0.8 scale 0.4 } rotate x*30 pigment { hexagon scale 0.5 translate 0.2 } normal { scale 0.5 } } rotate y*-20 }
