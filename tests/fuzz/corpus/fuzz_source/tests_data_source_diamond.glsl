#include "lib/leaf.glsl"
float mid;
#include "lib/../lib/leaf.glsl"
