// A bumped, image-mapped scene: the lecture's planisphere on a sphere with
// bumps and a Phong highlight, resting on a checkered floor sphere, lit by two
// lights so that it casts two shadows. Language 3.7 with a linear working gamma.
#version 3.7;

global_settings { assumed_gamma 1.0 }

background { color rgb <0.6, 0.7, 0.85> }

camera {
  location <0, 1.6, -4.2>
  look_at <0, 0.9, 0>
  right x*image_width/image_height
}

light_source { <-30, 40, -30> color rgb 1 }
light_source { <25, 15, -35> color rgb 0.4 }

sphere {
  <0, 1, 0>, 1
  texture {
    pigment { image_map { gif "planisphere.gif" map_type 1 interpolate 2 } }
    normal { bumps 0.4 scale 0.05 }
    finish { phong 0.6 phong_size 40 }
  }
  rotate <0, -40, 0>
}

/* The floor: a sphere of radius 1000 whose top is the plane y = 0. */
sphere {
  <0, -1000, 0>, 1000
  texture {
    pigment { checker color rgb <0.9, 0.88, 0.8> color rgb <0.35, 0.4, 0.45> scale 0.5 }
    normal { bumps 0.15 scale 0.2 }
    finish { diffuse 0.8 }
  }
}
