// The lecture's calcNormal with its typo: e.hxx for e.xxx.
float map(vec3 p) { return length(p) - 1.0; }
vec3 calcNormal(vec3 p) {
  vec2 e = vec2(1.0, -1.0) * 0.0005;
  return normalize(e.xyy * map(p + e.xyy) + e.yyx * map(p + e.yyx) +
                   e.yxy * map(p + e.yxy) + e.hxx * map(p + e.xxx));
}
void mainImage(out vec4 fragColor, in vec2 fragCoord) {
  fragColor = vec4(calcNormal(vec3(fragCoord, 1.0)), 1.0);
}
