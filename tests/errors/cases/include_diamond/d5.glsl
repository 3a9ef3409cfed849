#include "d6.glsl"
#include "d6.glsl"
