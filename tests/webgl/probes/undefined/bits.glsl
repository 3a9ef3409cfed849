// Shared by the undefined-maths probes: each of N vertical strips shows the exact bits of one
// value: top half (byte 3, byte 2, byte 1), bottom half (byte 0, isnan, isinf). Decode with
// scripts/webgl/decode-bits.mjs. Values come from uniforms, so nothing is folded at compile time.
vec3 showBits(float v, vec2 fragCoord) {
  uint u = floatBitsToUint(v);
  if (fragCoord.y >= iResolution.y * 0.5) {
    return vec3(float((u >> 24) & 255u), float((u >> 16) & 255u), float((u >> 8) & 255u)) / 255.0;
  }
  return vec3(float(u & 255u) / 255.0, isnan(v) ? 1.0 : 0.0, isinf(v) ? 1.0 : 0.0);
}
