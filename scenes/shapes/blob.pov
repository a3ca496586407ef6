// Blobs: spheres and cylinders merging, a negative component carving a dent,
// thresholds high and low, a transformed blob with stretched components, sturm,
// and blobs cut by CSG so the inside test shows.
#version 3.7;

global_settings { assumed_gamma 1 }

background { color rgb <0.2, 0.25, 0.35> }

camera {
  location <0, 5, -11>
  look_at <0, 0.6, 0>
  right x*image_width/image_height
}

light_source { <-8, 12, -6> color rgb 1 }
light_source { <6, 5, -9> color rgb <0.35, 0.35, 0.4> }

plane { y, -1.2 pigment { checker color rgb 0.85 color rgb 0.45 } finish { ambient 0.1 diffuse 0.8 } }

// Three spheres melting together.
blob {
  threshold 0.6
  sphere { <-0.6, 0, 0>, 1.0, 1 }
  sphere { < 0.6, 0, 0>, 1.0, strength 1 }
  sphere { < 0, 0.8, 0>, 0.9, 1.2 }
  translate <-3.2, -0.2, 1.5>
  pigment { color rgb <0.9, 0.35, 0.25> }
  finish { ambient 0.1 diffuse 0.75 phong 0.6 phong_size 40 }
}

// Cylinders in a cross with a sphere, and a negative sphere denting the centre;
// solved by Sturm sequences.
blob {
  threshold 0.5
  cylinder { <-1.2, 0, 0>, <1.2, 0, 0>, 0.5, 1 }
  cylinder { <0, -0.2, -1.0>, <0, 0.9, 1.0>, 0.45, 1.0 }
  sphere { <0, 0.3, 0>, 0.9, 0.8 }
  sphere { <0, 0.9, -0.2>, 0.7, -1.5 }
  sturm
  rotate <0, 25, 0>
  translate <0, -0.3, 2.2>
  pigment { color rgb <0.3, 0.8, 0.35> }
  finish { ambient 0.1 diffuse 0.75 specular 0.5 roughness 0.02 }
}

// A transformed blob whose components are stretched and turned on their own,
// with a low threshold (fat) and the old component syntax.
blob {
  threshold 0.15
  sphere { 0, 0.6, 1 scale <1, 2, 1> rotate <0, 0, 30> }
  sphere { <0.9, 0, 0>, 0.5, 1 translate <0, 0.3, 0> }
  component 0.7, 0.7, <-0.8, -0.2, 0>
  cylinder { <0, -0.6, 0>, <0, 0.6, 0>, 0.35, 1 scale <1, 1, 2> rotate <40, 0, 0> }
  scale <1, 0.8, 1>
  rotate <-20, 0, 10>
  translate <3.1, 0.3, 1.2>
  pigment { color rgb <0.3, 0.45, 0.95> }
  finish { ambient 0.1 diffuse 0.8 phong 0.4 }
}

// A high threshold: thin necks between spheres, hierarchy off.
blob {
  threshold 0.9
  sphere { <-0.5, 0, 0>, 0.9, 1.3 }
  sphere { <0.5, 0, 0>, 0.9, 1.3 }
  sphere { <0, 0, 0.6>, 0.7, 1.4 }
  hierarchy off
  translate <-1.7, -0.6, -1.6>
  pigment { color rgb <0.95, 0.8, 0.3> }
  finish { ambient 0.1 diffuse 0.8 phong 0.5 }
}

// Cut open by a box: the cut faces are the box's, inside the blob.
difference {
  blob {
    threshold 0.4
    sphere { <-0.5, 0, 0>, 1.0, 1 }
    sphere { <0.5, 0.2, 0>, 0.9, 1 }
    cylinder { <-0.8, -0.3, 0>, <0.8, -0.3, 0>, 0.5, 0.6 }
  }
  box { <-2, -0.1, -2>, <2, 2, -0.1> }
  translate <1.6, -0.5, -1.8>
  pigment { color rgb <0.85, 0.4, 0.85> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 }
}

// The part of a sphere inside a blob (sturm on).
intersection {
  blob {
    threshold 0.5
    sphere { <-0.4, 0, 0>, 0.9, 1 }
    sphere { <0.4, 0, 0>, 0.9, 1 }
    sturm
  }
  sphere { <0.5, 0.3, 0>, 0.7 }
  translate <-0.2, -0.4, -2.8>
  pigment { color rgb <0.4, 0.9, 0.9> }
  finish { ambient 0.1 diffuse 0.8 }
}
