// The course scene with soft shadows, the camera orbiting the pyramid with iTime.
#define CAMERA_POS vec3(4.0 * sin(0.5 * iTime), 1.2, 4.0 * cos(0.5 * iTime))
#include "lib/course_scene.glsl"
#ifndef SHADOW_K
#define SHADOW_K 14.0
#endif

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
  vec2 uv = (fragCoord - .5 * iResolution.xy) / iResolution.y;
  vec3 ro = CAMERA_POS;
  vec3 fw = normalize(vec3(0.0, 0.4, 0.0) - ro);
  vec3 rt = normalize(cross(fw, vec3(0, 1, 0)));
  vec3 up = cross(rt, fw);
  vec3 rd = normalize(uv.x * rt + uv.y * up + 1.5 * fw);
  vec3 col = vec3(0.05, 0.07, 0.1) * (1.0 - uv.y);
  float d = rayMarch(ro, rd, 0.01, MAX_DIST);
  if (d < MAX_DIST) {
    vec3 p = ro + rd * d;
    vec3 n = calcNormal(p);
    vec3 l = normalize(LIGHT_POS - p);
    float diffuse = clamp(dot(n, l), 0.0, 1.0);
    float occ = softshadow(p, l, 0.01, 100.0, SHADOW_K);
    col = vec3(0.15) + vec3(1.0, 0.95, 0.85) * diffuse * occ;
  }
  fragColor = vec4(pow(col, vec3(0.4545)), 1.0);
}
