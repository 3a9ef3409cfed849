// Integer and bit operations, all defined in GLSL ES 3.00: exact on every implementation.
void mainImage(out vec4 fragColor, in vec2 fragCoord) {
  ivec2 p = ivec2(fragCoord);
  uint u = uint(p.x * 7919 + p.y * 104729) * 2654435761u;  // wraps modulo 2^32
  uint h = (u ^ (u >> 15)) * 2246822519u;
  h ^= h >> 13;
  int s = (p.x << 3) | (p.y & 7);
  float halfBits = float(packHalf2x16(vec2(0.333, -2.5)) & 0xffu);
  fragColor = vec4(float(h & 255u) / 255.0, float(s % 256) / 255.0,
                   float((floatBitsToInt(float(p.y) + 0.5) >> 16) & 255) / 255.0 * 0.5 + halfBits / 512.0, 1.0);
}
