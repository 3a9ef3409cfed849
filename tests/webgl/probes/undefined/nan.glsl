// NaN and Inf through arithmetic and built-ins: GLSL ES 3.00 does not define NaN propagation.
#include "bits.glsl"
void mainImage(out vec4 fragColor, in vec2 fragCoord) {
  float one = iResolution.z, zero = iResolution.z - 1.0;
  float nan = zero / zero, inf = one / zero;
  float v[8] = float[8](nan, nan * zero, min(one, nan), max(nan, one), clamp(nan, zero, one),
                        inf - inf, mix(zero, one, nan), normalize(vec3(zero)).x);
  int i = clamp(int(fragCoord.x / iResolution.x * 8.0), 0, 7);
  fragColor = vec4(showBits(v[i], fragCoord), 1.0);
}
