// main
#include "lib/a.glsl"
float after_a;
#iChannel0 "file://tex/stone.png"
#iChannel0::MinFilter "Nearest"
void mainImage(out vec4 c, in vec2 f) { c = vec4(0); }
