background { rgb <1, 1, 1> }

camera {
  location <0,0,-3>
  look_at <0,0,0>
}

light_source { <1000,1000,-1000> rgb <1,1,1> }
light_source { <0,0,-1000> rgb <1,1,1> }

sphere {
  <0, 0, 0>, 1
  texture {
    pigment {
      image_map { gif "planisphere.gif" map_type 1 }
    }
  }
}
