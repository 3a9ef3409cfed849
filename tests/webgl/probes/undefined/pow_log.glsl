// pow and log of negatives and zero: undefined in GLSL ES 3.00 (and in WebGL2).
#include "bits.glsl"
void mainImage(out vec4 fragColor, in vec2 fragCoord) {
  float one = iResolution.z, zero = iResolution.z - 1.0;
  float v[8] = float[8](pow(-2.0 * one, 3.0), log2(-4.0 * one), log(-one), pow(zero, zero),
                        sqrt(-one), pow(-8.0 * one, 1.0 / 3.0), log2(zero), pow(zero, -one));
  int i = clamp(int(fragCoord.x / iResolution.x * 8.0), 0, 7);
  fragColor = vec4(showBits(v[i], fragCoord), 1.0);
}
