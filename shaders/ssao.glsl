// Course scene 8: screen-space ambient occlusion, the lecture's four steps. The scene is lit by
// an ambient light alone, equal from every direction, so without occlusion every surface has the
// same colour; occlusion darkens it by the occluded fraction of the hemisphere within AO_RADIUS.
//   1. Buffer A (ssao_depth.glsl): the depth map, world-space hit points (xyz, w = 1).
//   2. Buffer B (ssao_occlusion.glsl): the occluded fraction, from the depth map alone.
//   3. Buffer C (ssao_blur.glsl): averaged over neighbours at the same depth.
//   4. This pass: the ambient light darkened by it. -D AO_VIEW=1 shows Buffer B unblurred.
// Its truth, -D AO_TRUTH=1, ray marches AO_TRUTH_RAYS rays of the hemisphere at every pixel
// (`toyrun bench ssao.glsl --reference AO_TRUTH=1 --sweep AO_SAMPLES=...`, docs/course.md).
#iChannel0 "file://ssao_depth.glsl"
#iChannel1 "file://ssao_occlusion.glsl"
#iChannel2 "file://ssao_blur.glsl"
#include "lib/course_scene.glsl"
#include "lib/ssao.glsl"
#ifndef AO_TRUTH
#define AO_TRUTH 0
#endif
#ifndef AO_VIEW
#define AO_VIEW 0
#endif

// The ray-marched truth: the fraction of AO_TRUTH_RAYS rays from p that meet a surface within
// AO_RADIUS.
float marchedOcclusion(vec3 p, vec3 n) {
  float occluded = 0.0;
  for (int i = 0; i < AO_TRUTH_RAYS; i++) {
    vec3 dir = hemisphereDir(i, AO_TRUTH_RAYS, n, 0.0);
    float d = rayMarch(p + n * 0.01, dir, 0.0, AO_RADIUS);
    if (d <= AO_RADIUS) occluded += 1.0;
  }
  return occluded / float(AO_TRUTH_RAYS);
}

void mainImage(out vec4 fragColor, in vec2 fragCoord) {
  vec3 col = vec3(0.3, 0.35, 0.45);  // the background
  ivec2 px = ivec2(fragCoord);
#if AO_TRUTH
  vec3 ro, p;
  if (cameraHit(fragCoord, ro, p)) {
    col = vec3(AMBIENT * (1.0 - marchedOcclusion(p, calcNormal(p))));
  }
#else
  if (texelFetch(iChannel0, px, 0).w > 0.5) {
    float ao = AO_VIEW == 1 ? texelFetch(iChannel1, px, 0).x : texelFetch(iChannel2, px, 0).x;
    col = vec3(AMBIENT * (1.0 - ao));
  }
#endif
  fragColor = vec4(col, 1.0);
}
