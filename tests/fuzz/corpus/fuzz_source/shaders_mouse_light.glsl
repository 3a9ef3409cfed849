// The course scene with soft shadows; drag with the mouse to move the light. While the button is
// held (iMouse.z > 0) a marker shows where it went down.
#include "lib/course_scene.glsl"

float softshadow(vec3 ro, vec3 rd, float mint, float maxt, float k) {
  float res = 1.0;
  float t = mint;
  for (int i = 0; i < 256 && t < maxt; i++) {
    float h = sdScene(ro + rd * t);
    if (h < 0.001) return 0.0;
    res = min(res, k * h / t);
    t += h;
  }
  return res;
}

void mainImage(out vec4 fragColor, in vec2 fragCoord) {
  vec3 ro;
  vec3 rd = cameraRay(fragCoord, ro);
  // Mouse x sweeps the light around the pyramid, mouse y raises it; never clicked: the course's.
  vec2 m = iMouse.xy / iResolution.xy;
  float a = 6.2831853 * m.x;
  vec3 light = iMouse.x > 0.0 ? vec3(3.0 * sin(a), 0.5 + 4.0 * m.y, 3.0 * cos(a)) : LIGHT_POS;
  vec3 col = vec3(0.0);
  float d = rayMarch(ro, rd, 0.01, MAX_DIST);
  if (d < MAX_DIST) {
    vec3 p = ro + rd * d;
    vec3 n = calcNormal(p);
    vec3 l = normalize(light - p);
    float diffuse = clamp(dot(n, l), 0.2, 1.0);
    col = vec3(diffuse * softshadow(p, l, 0.01, 100.0, 14.0));
  }
  if (iMouse.z > 0.0 && length(fragCoord - abs(iMouse.zw)) < 4.0) col = vec3(1.0, 0.3, 0.1);
  fragColor = vec4(col, 1.0);
}
