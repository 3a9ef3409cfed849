#include "d11.glsl"
#include "d11.glsl"
