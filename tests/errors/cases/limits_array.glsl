// WebGL refuses: a 256 KiB local array (ANGLE's limit: 64 KiB).
void mainImage(out vec4 c, in vec2 f) {
  float big[65536];
  big[int(f.x)] = 1.0;
  c = vec4(big[int(f.y)]);
}
