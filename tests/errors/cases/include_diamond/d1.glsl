#include "d2.glsl"
#include "d2.glsl"
