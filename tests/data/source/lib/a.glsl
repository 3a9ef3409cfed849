float a1;
#include "b.glsl"
float a3;
