float a;
  #include "nope.glsl"  // comment
