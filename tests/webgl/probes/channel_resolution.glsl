// iChannelResolution for a 2D texture, an NPOT texture and a cube map (size, size, 1); the empty
// channel 3 gives zeros. One vertical strip per channel: x / 255, y / 255, z.
void mainImage(out vec4 fragColor, in vec2 fragCoord) {
  int i = int(4.0 * fragCoord.x / iResolution.x);
  vec3 r = iChannelResolution[i];
  vec3 c = vec3(r.x / 255.0, r.y / 255.0, r.z * 0.5);
  if (fragCoord.y < 4.0) {
    ivec2 s0 = textureSize(iChannel0, 0), s1 = textureSize(iChannel1, 0);
    c = vec3(float(s0.x + s0.y) / 255.0, float(s1.x + s1.y) / 255.0,
             float(textureSize(iChannel2, 0).x) / 255.0);
  }
  fragColor = vec4(c, 1.0);
}
