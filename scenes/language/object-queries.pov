// The object queries: trace (with its normal), inside, min_extent and max_extent, used
// to place things on and around a CSG while the scene is parsed.
#version 3.7;
global_settings { assumed_gamma 1 }

camera { location <0, 4, -8> look_at <0, 0.3, 0> angle 45 }
light_source { <-5, 8, -6> rgb 1 }
light_source { <6, 3, -5> rgb 0.3 }

plane { y, -1 pigment { checker rgb 0.85 rgb <0.45, 0.5, 0.55> } }

#declare Hill = difference {
  sphere { 0, 1.6 scale <1.4, 0.8, 1> }
  box { <-3, -3, -3>, <3, -0.2, 3> }
  cylinder { <0, -1, 0>, <0, 2, 0>, 0.45 }
  rotate y * 25
  translate y * -0.8
}
object { Hill pigment { rgb <0.5, 0.75, 0.4> } finish { phong 0.2 } }

// Drop pins on the hill from above; each leans along the normal where it lands.
#declare R = seed(7);
#declare Norm = <0, 0, 0>;
#for (I, 0, 59)
  #declare From = <rand(R) * 4.4 - 2.2, 5, rand(R) * 3.4 - 1.7>;
  #declare Hit = trace(Hill, From, -y, Norm);
  #if (vlength(Norm) > 0)
    cylinder { Hit, Hit + Norm * 0.35, 0.03 pigment { rgb <0.9, 0.3, 0.2> } }
    sphere { Hit + Norm * 0.35, 0.07 pigment { rgb <1, 0.85, 0.3> } }
  #end
#end

// Marbles where the point is inside the hill are blue, outside white.
#for (I, 0, 39)
  #declare P = <rand(R) * 5 - 2.5, rand(R) * 1.4 - 0.9, rand(R) * 3 - 1.5>;
  sphere { P, 0.06 pigment { #if (inside(Hill, P)) rgb <0.2, 0.4, 1> #else rgb 1 #end } }
#end

// The hill's bounding box, drawn by its corners.
#declare Lo = min_extent(Hill);
#declare Hi = max_extent(Hill);
#for (K, 0, 7)
  sphere {
    <select(mod(K, 2) - 0.5, Lo.x, Hi.x), select(mod(div(K, 2), 2) - 0.5, Lo.y, Hi.y), select(div(K, 4) - 0.5, Lo.z, Hi.z)>, 0.08
    pigment { rgb <0.7, 0.3, 0.9> }
  }
#end
