// Buffer A of shadow_map.glsl and pcf.glsl: the scene's depth from the light (the shadow map
// [Williams 78]: "the camera at the light, render the scene's depth"). Each texel of the
// lower-left MAP_SIZE x MAP_SIZE region ray marches the course's scene along the light camera's
// ray and stores the hit point (xyz, w = 1) or zeros on a miss; the rest of the buffer is zero.
// It reads no time, frame or mouse: toyrun draws it once and keeps it (`toyrun info`: "drawn
// once"); shadertoy.com redraws it every frame, with the same result.
#include "lib/course_scene.glsl"
#include "lib/shadow_map_light.glsl"

void mainImage(out vec4 fragColor, in vec2 fragCoord) {
  int size = shadowMapSize(iResolution.xy);
  fragColor = vec4(0);
  if (fragCoord.x >= float(size) || fragCoord.y >= float(size)) return;
  vec3 rd = lightRay(fragCoord / float(size));
  float d = rayMarch(LIGHT_POS, rd, 0.0, MAX_DIST);
  if (d <= MAX_DIST) fragColor = vec4(LIGHT_POS + rd * d, 1.0);
}
