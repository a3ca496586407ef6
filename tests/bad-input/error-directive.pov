#version 3.7;
global_settings { assumed_gamma 1 }
#ifndef (Quality)
  #error "declare Quality on the command line: Declare=Quality=1"
#end
