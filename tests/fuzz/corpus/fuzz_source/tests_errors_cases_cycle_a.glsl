#include "cycle_b.glsl"
void mainImage(out vec4 fragColor, in vec2 fragCoord) { fragColor = vec4(1.0); }
