// b
float x;
#include "cycle_a.glsl"
