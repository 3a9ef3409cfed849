// Dynamic out-of-range indices are clamped by WebGL2 (ANGLE): reads and writes hit the last
// element. Eight vertical strips, i = 0..7, on a vec3, a float[4] and a mat2's columns.
void mainImage(out vec4 fragColor, in vec2 fragCoord) {
  int i = int(fragCoord.x / iResolution.x * 8.0);
  vec3 v = vec3(0.2, 0.4, 0.6);
  float a[4] = float[4](0.1, 0.3, 0.5, 0.7);
  vec3 w = vec3(0.0);
  w[i] = 0.9;
  mat2 m = mat2(0.15, 0.35, 0.55, 0.75);
  fragColor = fragCoord.y < iResolution.y * 0.5 ? vec4(v[i], a[i], w.z, 1.0)
                                                : vec4(m[i].y, w.x + w.y, 0.5, 1.0);
}
