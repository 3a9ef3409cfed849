// Course scene 7: baked (precomputed) light. Buffer A (baked_light_buffer.glsl) holds the
// plane's light from an area light, computed once with BAKE_SAMPLES shadow rays per texel; the
// Image pass looks the plane up in it (bilinear, between the four nearest texels) and lights the
// pyramid with the same area light, live. Its truth is the plane's light computed for every
// pixel: `-D BAKE_LIVE=1` (`toyrun bench baked_light.glsl --reference BAKE_LIVE=1 --sweep
// LIGHTMAP_SIZE=64,128,256,512`); the bake's error is the light map's resolution.
#iChannel0 "file://baked_light_buffer.glsl"
#include "lib/course_scene.glsl"
#include "lib/baked_light.glsl"

// The light map at a plane point, bilinear between texel centres.
float bakedLight(vec3 p) {
  int size = lightMapSize(iResolution.xy);
  vec2 t = planeToTexel(p, size) - 0.5;
  vec2 f = fract(t);
  ivec2 i = ivec2(floor(t));
  ivec2 hi = ivec2(size - 1);
  float a = texelFetch(iChannel0, clamp(i, ivec2(0), hi), 0).r;
  float b = texelFetch(iChannel0, clamp(i + ivec2(1, 0), ivec2(0), hi), 0).r;
  float c = texelFetch(iChannel0, clamp(i + ivec2(0, 1), ivec2(0), hi), 0).r;
  float d = texelFetch(iChannel0, clamp(i + ivec2(1, 1), ivec2(0), hi), 0).r;
  return mix(mix(a, b, f.x), mix(c, d, f.x), f.y);
}

void mainImage(out vec4 fragColor, in vec2 fragCoord) {
  vec3 ro;
  vec3 rd = cameraRay(fragCoord, ro);
  vec3 col = vec3(0);
  float d = rayMarch(ro, rd, 0.01, MAX_DIST);
  if (d <= MAX_DIST) {
    vec3 p = ro + rd * d;
    vec3 normal = calcNormal(p);
    bool onPlane = normal.y > 0.999 && abs(p.x) < BAKE_EXTENT && abs(p.z) < BAKE_EXTENT;
    if (onPlane) {
#ifdef BAKE_LIVE
      col = vec3(planeLight(vec3(p.x, 0, p.z)));
#else
      col = vec3(bakedLight(p));
#endif
    } else {
      col = vec3(areaLight(p, normal));  // the pyramid (and the plane past the map): live
    }
  }
  fragColor = vec4(col, 1.0);
}
