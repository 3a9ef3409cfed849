// The light of baked_light.glsl: an area light (a disc of LIGHT_RADIUS around LIGHT_POS, facing
// the scene) over the course's plane. Shared by its Buffer A (the bake) and, with
// BAKE_LIVE, by its Image pass (the same light computed per pixel, the bake's truth).
#ifndef LIGHTMAP_SIZE
#define LIGHTMAP_SIZE 256    // light map texels a side (the lower-left region of Buffer A, at
                             // most the buffer's smaller side: lightMapSize)
#endif
#ifndef BAKE_EXTENT
#define BAKE_EXTENT 4.0      // the map covers x, z in [-BAKE_EXTENT, BAKE_EXTENT] of the plane
#endif
#ifndef BAKE_SAMPLES
#define BAKE_SAMPLES 64      // shadow rays per texel, to points of the light's disc
#endif
#ifndef LIGHT_RADIUS
#define LIGHT_RADIUS 0.5
#endif

// Point k of n on the light's disc: Vogel's golden-angle spiral (even cover, no randomness, so
// the bake is the same on every run and driver).
vec3 lightSample(int k, int n) {
  float r = LIGHT_RADIUS * sqrt((float(k) + 0.5) / float(n));
  float a = float(k) * 2.39996323;
  vec3 w = normalize(-LIGHT_POS);  // the disc faces the origin
  vec3 u = normalize(cross(abs(w.y) < 0.99 ? vec3(0, 1, 0) : vec3(1, 0, 0), w));
  vec3 v = cross(w, u);
  return LIGHT_POS + r * (cos(a) * u + sin(a) * v);
}

// The course's hard shadow ray (0 when h < 0.001) from p towards a point of the light.
float hardShadowTo(vec3 p, vec3 target) {
  vec3 rd = normalize(target - p);
  float maxt = length(target - p);
  float t = 0.01;
  for (int i = 0; i < MAX_STEPS && t < maxt; i++) {
    float h = sdScene(p + rd * t);
    if (h < 0.001) return 0.0;
    t += h;
  }
  return 1.0;
}

// Diffuse light at p with normal n, from BAKE_SAMPLES points of the disc, with the course's
// ambient floor of 0.2.
float areaLight(vec3 p, vec3 n) {
  float sum = 0.0;
  for (int k = 0; k < BAKE_SAMPLES; k++) {
    vec3 s = lightSample(k, BAKE_SAMPLES);
    float diffuse = clamp(dot(n, normalize(s - p)), 0.2, 1.0);
    sum += diffuse * hardShadowTo(p, s);
  }
  return sum / float(BAKE_SAMPLES);
}
float planeLight(vec3 p) { return areaLight(p, vec3(0, 1, 0)); }

// The map's side in texels: LIGHTMAP_SIZE, or less where the buffer (the viewport's size) is
// smaller.
int lightMapSize(vec2 bufferSize) {
  return int(min(float(LIGHTMAP_SIZE), min(bufferSize.x, bufferSize.y)));
}

// Light map texel <-> plane point, for a map of `size` texels a side.
vec3 texelToPlane(vec2 texel, int size) {
  vec2 xz = (texel / float(size)) * 2.0 - 1.0;
  return vec3(xz.x, 0, xz.y) * BAKE_EXTENT;
}
vec2 planeToTexel(vec3 p, int size) { return (p.xz / BAKE_EXTENT * 0.5 + 0.5) * float(size); }
