#include "d9.glsl"
#include "d9.glsl"
