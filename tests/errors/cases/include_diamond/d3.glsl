#include "d4.glsl"
#include "d4.glsl"
