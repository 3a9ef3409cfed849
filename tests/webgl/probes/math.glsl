// Defined maths on ordinary arguments: the built-ins' precision is implementation-defined within
// GLSL ES's ulp bounds, far below one 8-bit step on these smooth curves.
void mainImage(out vec4 fragColor, in vec2 fragCoord) {
  vec2 uv = fragCoord / iResolution.xy;
  int band = int(4.0 * uv.y);
  float x = uv.x;
  vec3 c;
  if (band == 0) c = vec3(0.5 + 0.5 * sin(x * 6.0), 0.5 + 0.5 * cos(x * 9.0), 0.5 + 0.4 * tan(x - 0.5));
  else if (band == 1) c = vec3(exp(-3.0 * x), log(1.0 + 9.0 * x) / log(10.0), exp2(x) - 1.0);
  else if (band == 2) c = vec3(pow(x, 2.2), sqrt(x), inversesqrt(1.0 + 3.0 * x));
  else c = vec3(atan(x, 1.0 - x) / 1.5708, 0.5 + 0.5 * tanh(4.0 * x - 2.0), acos(x) / 3.1416);
  fragColor = vec4(c, 1.0);
}
