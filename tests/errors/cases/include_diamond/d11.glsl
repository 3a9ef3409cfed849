#include "d12.glsl"
#include "d12.glsl"
