// smoothstep with equal or reversed edges, clamp with min > max: undefined in GLSL ES 3.00.
#include "bits.glsl"
void mainImage(out vec4 fragColor, in vec2 fragCoord) {
  float one = iResolution.z, zero = iResolution.z - 1.0;
  float v[6] = float[6](smoothstep(zero, zero, 0.5 * one), smoothstep(zero, zero, -0.5 * one),
                        smoothstep(zero, zero, zero), smoothstep(one, zero, 0.25 * one),
                        clamp(0.5 * one, one, zero), clamp(2.0 * one, one, zero));
  int i = clamp(int(fragCoord.x / iResolution.x * 6.0), 0, 5);
  fragColor = vec4(showBits(v[i], fragCoord), 1.0);
}
