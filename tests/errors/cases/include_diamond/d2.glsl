#include "d3.glsl"
#include "d3.glsl"
