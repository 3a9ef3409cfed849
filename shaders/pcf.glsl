// Course scene 6: percentage-closer filtering. The shadow map of shadow_map.glsl (the same
// Buffer A), looked up PCF_TAPS times per pixel on a square grid of cell centres spanning
// PCF_RADIUS texels either side; the fraction of lookups that see the point lit scales the
// light: the lecture's "hard shadows (one lookup per pixel), soft shadows (16 lookups)".
#iChannel0 "file://shadow_map_buffer.glsl"
#include "lib/course_scene.glsl"
#include "lib/shadow_map_light.glsl"
#ifndef BIAS
#define BIAS 0.06  // larger than shadow_map's: the outer taps compare farther along a sloped receiver
#endif
#ifndef PCF_TAPS
#define PCF_TAPS 16        // 1, 4, 16 or 64 lookups (a 1x1, 2x2, 4x4 or 8x8 grid)
#endif
#ifndef PCF_RADIUS
#define PCF_RADIUS 1.5     // half-width of the grid in map texels
#endif

#if PCF_TAPS == 1
#define PCF_GRID 1
#elif PCF_TAPS == 4
#define PCF_GRID 2
#elif PCF_TAPS == 16
#define PCF_GRID 4
#elif PCF_TAPS == 64
#define PCF_GRID 8
#else
#error PCF_TAPS must be 1, 4, 16 or 64
#endif

float mapOcclusion(vec3 p, vec2 texelPos, int size) {
  float lit = 0.0;
  for (int j = 0; j < PCF_GRID; j++) {
    for (int i = 0; i < PCF_GRID; i++) {
      vec2 offset = ((vec2(i, j) + 0.5) / float(PCF_GRID) - 0.5) * 2.0 * float(PCF_RADIUS);
      lit += shadowMapTest(iChannel0, p, texelPos + offset, size, BIAS);
    }
  }
  return lit / float(PCF_GRID * PCF_GRID);
}

#include "lib/shadow_map_image.glsl"
