// Deliberately unstable: the course's hard shadow with its shadow ray starting ON the surface
// (mint = 0) and a shadow hit test tighter than the primary ray's HIT_EPS. The hit point lies
// anywhere within HIT_EPS of the surface, so whether its own surface "shadows" it depends on
// float noise: shadow acne. `toyrun stress` must flag it (the jitter check fails).
#include "../../../shaders/lib/course_scene.glsl"
#ifndef SHADOW_MINT
#define SHADOW_MINT 0.0
#endif
#ifndef SHADOW_EPS
#define SHADOW_EPS 0.0009
#endif

float shadow(in vec3 ro, in vec3 rd, float mint, float maxt) {
  float t = mint;
  for (int i = 0; i < 256 && t < maxt; i++) {
    float h = sdScene(ro + rd * t);
    if (h < SHADOW_EPS) return 0.0;
    t += h;
  }
  return 1.0;
}

void mainImage(out vec4 fragColor, in vec2 fragCoord) {
  vec3 ro;
  vec3 rd = cameraRay(fragCoord, ro);
  vec3 col = vec3(0);
  float d = rayMarch(ro, rd, 0.01, MAX_DIST);
  if (d <= MAX_DIST) {
    vec3 p = ro + rd * d;
    vec3 lightDir = normalize(LIGHT_POS - p);
    float diffuse = clamp(dot(calcNormal(p), lightDir), 0.2, 1.);
    col = vec3(diffuse * shadow(p, lightDir, SHADOW_MINT, 100.0));
  }
  fragColor = vec4(col, 1.0);
}
