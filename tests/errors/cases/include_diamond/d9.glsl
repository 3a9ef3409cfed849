#include "d10.glsl"
#include "d10.glsl"
