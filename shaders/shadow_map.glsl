// Course scene 5: shadow mapping [Williams 78]. Buffer A (shadow_map_buffer.glsl) holds the
// scene's depth seen from the light; the Image pass shades as hard_shadow.glsl does but asks the
// map instead of marching a shadow ray: one lookup per pixel, in shadow when the map saw
// something closer to the light than this point by more than BIAS. Its truth is
// hard_shadow.glsl (toyrun bench --reference-shader, docs/course.md).
#iChannel0 "file://shadow_map_buffer.glsl"
#include "lib/course_scene.glsl"
#include "lib/shadow_map_light.glsl"
#ifndef BIAS
#define BIAS 0.03  // depth bias in scene units: too small acne, too large light leaks
#endif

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
    float occ = 1.0;
    vec2 uv;
    if (lightProject(p, uv)) {
      int size = shadowMapSize(iChannelResolution[0].xy);
      occ = shadowMapTest(iChannel0, p, uv * float(size), size, BIAS);
    }
    col = vec3(diffuse * occ);
  }
  fragColor = vec4(col, 1.0);
}
