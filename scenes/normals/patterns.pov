// Value patterns as normals: granite, bozo with turbulence, marble, spotted with
// frequency, sampled around the pattern point (POV-Ray's generic normal pattern).

background { rgb <1, 1, 1> }
camera { location <0,0,-3> look_at <0,0,0> }
light_source { <1000,1000,-1000> rgb <1,1,1> }
light_source { <0,0,-1000> rgb 0.5 }
sphere { <-0.8,0.65,0>, 0.6 pigment { rgb <0.9,0.8,0.6> } normal { granite 0.6 scale <0.5,0.3,0.4> rotate 30 } finish { phong 0.6 } }
sphere { <0.8,0.65,0>, 0.6 pigment { rgb <0.6,0.8,0.9> } normal { bozo 0.8 turbulence 0.3 scale 0.2 } finish { phong 0.6 } }
sphere { <-0.8,-0.65,0>, 0.6 pigment { rgb <0.9,0.6,0.6> } normal { marble 0.5 turbulence 0.4 scale 0.3 } scale <1,0.8,1> finish { phong 0.6 } }
sphere { <0.8,-0.65,0>, 0.6 pigment { rgb <0.7,0.9,0.6> } normal { spotted 1 frequency 2 phase 0.2 scale 0.15 } finish { phong 0.6 } }
