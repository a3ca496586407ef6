#version 3.7;
global_settings { assumed_gamma 1 }
rainbow {
  angle 42.5 width 5
  color_map { [0 rgbt 1] [1 rgb <1, 0, 0>] }
}
