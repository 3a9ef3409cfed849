#include "d8.glsl"
#include "d8.glsl"
