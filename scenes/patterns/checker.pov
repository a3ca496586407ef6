// checker: POV-Ray's default colours (blue, green) on the far sphere, two given colours
// in unit cells scaled by 0.25 on the near one; cells are cubes, so the pattern cuts the
// sphere in 3-D. The small sphere uses frequency 2 phase 0.3, which turns the colour
// list into a colour map.

background { rgb <1, 1, 1> }
camera { location <0,0,-3> look_at <0,0,0> }
light_source { <1000,1000,-1000> rgb <1,1,1> }
light_source { <0,0,-1000> rgb 0.5 }
sphere { <0,0,40>, 30 pigment { checker } finish { ambient 0.6 } }
sphere { <0,0,0>, 1 pigment { checker rgb <1,0.9,0.2>, color red 0.1 green 0.2 blue 0.6 scale 0.25 } }
sphere { <1.3,-0.7,-1>, 0.3 pigment { checker rgb 1, rgb <1,0,0> frequency 2 phase 0.3 scale 0.1 } }
