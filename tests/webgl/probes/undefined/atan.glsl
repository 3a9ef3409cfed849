// atan(0, 0) and friends: undefined in GLSL ES 3.00; asin/acos outside [-1, 1] too.
#include "bits.glsl"
void mainImage(out vec4 fragColor, in vec2 fragCoord) {
  float one = iResolution.z, zero = iResolution.z - 1.0;
  float v[6] = float[6](atan(zero, zero), atan(-zero, zero), atan(zero, -one), atan(one, zero),
                        asin(2.0 * one), acos(-2.0 * one));
  int i = clamp(int(fragCoord.x / iResolution.x * 6.0), 0, 5);
  fragColor = vec4(showBits(v[i], fragCoord), 1.0);
}
