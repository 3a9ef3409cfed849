// `out` parameters start at zero in WebGL2 (ANGLE), fragColor included: reading it before
// writing it (`fragColor += ...`, common on the site) reads zeros, and an out parameter the
// callee never writes comes back as zero.
void maybeSet(out vec3 v, float x) {
  if (x > 2.0) v = vec3(1.0);
}
void mainImage(out vec4 fragColor, in vec2 fragCoord) {
  fragColor += vec4(0.25, 0.5 * fragCoord.x / iResolution.x, 0.0, 0.0);
  vec3 v = vec3(0.9);
  maybeSet(v, iResolution.z);
  fragColor.b += v.x + 0.5;
}
