#include "d5.glsl"
#include "d5.glsl"
