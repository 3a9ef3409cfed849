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

// One lookup: lit (1) or in shadow (0).
float mapOcclusion(vec3 p, vec2 texelPos, int size) {
  return shadowMapTest(iChannel0, p, texelPos, size, BIAS);
}

#include "lib/shadow_map_image.glsl"
