float c1;
#include "lib/leaf.glsl"
#iChannel2 "builtin://checker"
float c4;
