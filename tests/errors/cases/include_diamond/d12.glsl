#include "d13.glsl"
#include "d13.glsl"
