// Finishes and transforms in legacy mode: no #version and no assumed_gamma,
// so POV-Ray applies no gamma at all. Shows brilliance, metallic highlights,
// phong and specular, a light that fades with distance, a shadowless light,
// and ellipsoids made with non-uniform scale, rotate and translate applied in
// the order written.

#declare Base = <0, 0.75, 0>;      // height of the ball centres
#declare Gap = 1.8;
#declare Copper = colour rgb <0.9, 0.5, 0.3>;

background { color red 0.2 green 0.25 blue 0.3 }

camera {
  location <0, 4.5, -9>
  look_at <0, 0.5, 0>
  right x*image_width/image_height
}

light_source { <-10, 12, -10> color rgb 1 }
// A warm lamp close to the balls; its light falls off with distance.
light_source { <1, 2, -2.5> color rgb <1, 0.8, 0.5> fade_distance 2 fade_power 2 }
// A dim light from behind the camera that casts no shadows and adds no highlights.
light_source { <0, 5, -20> color rgb 0.25 shadowless }

sphere { <0, -1000, 0>, 1000
  pigment { color rgb <0.6, 0.6, 0.6> }
  finish { ambient 0.15 diffuse 0.6 }
}

// Back row: the same grey ball with brilliance 1, 3 and 8.
sphere { Base + <-1.5*Gap, 0, 2.2>, 0.75
  pigment { color rgb 0.8 } finish { diffuse 0.8 brilliance 1 } }
sphere { Base + <-0.5*Gap, 0, 2.2>, 0.75
  pigment { color rgb 0.8 } finish { diffuse 0.8 brilliance 3 } }
sphere { Base + <0.5*Gap, 0, 2.2>, 0.75
  pigment { color rgb 0.8 } finish { diffuse 0.8 brilliance 8 } }

// Front row: copper balls, plain phong, metallic phong, metallic specular.
sphere { Base + <-Gap, 0, 0>, 0.75
  texture { pigment { color Copper } finish { ambient 0.05 diffuse 0.5 phong 1 phong_size 30 } }
}
sphere { Base + <0, 0, 0>, 0.75
  texture { pigment { color Copper } finish { ambient 0.05 diffuse 0.5 phong 1 phong_size 30 metallic } }
}
sphere { Base + <Gap, 0, 0>, 0.75
  texture { pigment { color Copper } finish { ambient 0.05 diffuse 0.5 specular 0.9 roughness 0.01 metallic 0.6 } }
}

/* Ellipsoids: a unit sphere squashed, tilted and moved. The order of the
   transforms matters: the second one is moved first and rotated afterwards,
   so it swings around the origin. */
sphere { 0, 1
  scale <1, 0.3, 0.5>
  rotate z*30
  translate <-3.6, 0.6, -1>
  texture { pigment { color rgb <0.2, 0.6, 1> } finish { phong 0.7 } scale 2 }
}
sphere { 0, 1
  scale <0.3, 0.8, 0.3>
  translate <3.4, 0.8, 0.5>
  rotate -y*20
  texture { pigment { color rgb <1, 0.9, 0.2> } finish { specular 0.6 } translate x }
}
// A tiny ball, scaled up uniformly to its final size (pi/10 ~ 0.31).
sphere { <0, 0.1, -0.4>, 0.1
  scale pi
  pigment { colour rgb <0.9, 0.2, 0.4> }
}
