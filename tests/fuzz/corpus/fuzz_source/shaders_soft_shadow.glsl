// Course scene 3: soft shadows (penumbra). The shadow ray also records how closely it passed a
// surface: res = min(res, k*h/t), with k = 14.
#include "lib/course_scene.glsl"
#ifndef SHADOW_STEPS
#define SHADOW_STEPS 256
#endif
#ifndef SHADOW_K
#define SHADOW_K 14.0
#endif

float softshadow(in vec3 ro, in vec3 rd, float mint, float maxt, float k) {
  float res = 1.0;
  float t = mint;
  for (int i = 0; i < SHADOW_STEPS && t < maxt; i++) {
    float h = sdScene(ro + rd * t);
    if (h < 0.001)
      return 0.0;
    res = min(res, k * h / t);
    t += h;
  }
  return res;
}

void mainImage(out vec4 fragColor, in vec2 fragCoord) {
  vec3 ro;
  vec3 rd = cameraRay(fragCoord, ro);
  vec3 col = vec3(0);
  float d = rayMarch(ro, rd, 0.01, MAX_DIST);

  if (d > MAX_DIST) col = vec3(0.0);
  else {
    vec3 p = ro + rd * d;
    vec3 normal = calcNormal(p);
    vec3 lightDir = normalize(LIGHT_POS - p);
    float ambient = 0.2;
    float scalar = dot(normal, lightDir);
    float diffuse = clamp(scalar, ambient, 1.);
    float occ = softshadow(p, lightDir, 0.01, 100.0, SHADOW_K);
    col = vec3(diffuse * occ);
  }
  fragColor = vec4(col, 1.0);
}
