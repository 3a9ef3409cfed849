#include "d7.glsl"
#include "d7.glsl"
