#include "ok.glsl"
