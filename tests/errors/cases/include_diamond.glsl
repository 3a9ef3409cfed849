// Each file includes the next one twice: 2^13 expansions of a few bytes.
#include "include_diamond/d1.glsl"
void mainImage(out vec4 c, in vec2 f) { c = vec4(1.0); }
