// Heavy-compile shape: large constant arrays. Three 32-vertex outlines (a star, a gear, a blob)
// are read from constant tables, animated into local arrays (v[i] = table[i] * wobble) and drawn
// with IQ's exact polygon SDF, supersampled with SS x SS jittered samples taken from a per-pixel
// array. The constant tables alone would be cheap (Mesa turns const arrays into uniforms and keeps
// loops over them as loops), but the animated copies are run-time temporaries indexed by the loop
// counters with trip count == array size, so NIR unrolls the edge loops and the sample loop
// around them: SS * SS * 3 * 32 edge evaluations in one basic block.
#ifndef SS
#define SS 4
#endif
#ifndef ZERO
#define ZERO 0
#endif
#define NV 32

const vec2 kStar[NV] = vec2[](
    vec2(1.000, 0.000), vec2(0.462, 0.092), vec2(0.924, 0.383), vec2(0.392, 0.262),
    vec2(0.707, 0.707), vec2(0.262, 0.392), vec2(0.383, 0.924), vec2(0.092, 0.462),
    vec2(0.000, 1.000), vec2(-0.092, 0.462), vec2(-0.383, 0.924), vec2(-0.262, 0.392),
    vec2(-0.707, 0.707), vec2(-0.392, 0.262), vec2(-0.924, 0.383), vec2(-0.462, 0.092),
    vec2(-1.000, 0.000), vec2(-0.462, -0.092), vec2(-0.924, -0.383), vec2(-0.392, -0.262),
    vec2(-0.707, -0.707), vec2(-0.262, -0.392), vec2(-0.383, -0.924), vec2(-0.092, -0.462),
    vec2(0.000, -1.000), vec2(0.092, -0.462), vec2(0.383, -0.924), vec2(0.262, -0.392),
    vec2(0.707, -0.707), vec2(0.392, -0.262), vec2(0.924, -0.383), vec2(0.462, -0.092));
const float kGear[NV] = float[](
    1.0, 1.0, 0.8, 0.8, 1.0, 1.0, 0.8, 0.8, 1.0, 1.0, 0.8, 0.8, 1.0, 1.0, 0.8, 0.8,
    1.0, 1.0, 0.8, 0.8, 1.0, 1.0, 0.8, 0.8, 1.0, 1.0, 0.8, 0.8, 1.0, 1.0, 0.8, 0.8);
const float kBlob[NV] = float[](
    0.90, 0.95, 1.00, 0.98, 0.93, 0.88, 0.86, 0.88, 0.93, 0.99, 1.04, 1.06, 1.03, 0.97, 0.91, 0.86,
    0.83, 0.84, 0.88, 0.94, 1.00, 1.03, 1.02, 0.98, 0.93, 0.89, 0.87, 0.86, 0.86, 0.87, 0.88, 0.89);

float hash12(vec2 p) {
  vec3 p3 = fract(vec3(p.xyx) * 0.1031);
  p3 += dot(p3, p3.yzx + 33.33);
  return fract((p3.x + p3.y) * p3.z);
}

// IQ's polygon SDF (https://iquilezles.org/articles/distfunctions2d/)
float sdPolygon(vec2 p, vec2 v[NV]) {
  float d = dot(p - v[0], p - v[0]);
  float s = 1.0;
  for (int i = ZERO, j = NV - 1; i < NV; j = i, i++) {
    vec2 e = v[j] - v[i];
    vec2 w = p - v[i];
    vec2 b = w - e * clamp(dot(w, e) / dot(e, e), 0.0, 1.0);
    d = min(d, dot(b, b));
    bvec3 c = bvec3(p.y >= v[i].y, p.y < v[j].y, e.x * w.y > e.y * w.x);
    if (all(c) || all(not(c))) s *= -1.0;
  }
  return s * sqrt(d);
}

vec3 shade(vec2 p, vec2 star[NV], vec2 gear[NV], vec2 blob[NV]) {
  vec3 col = vec3(0.08, 0.09, 0.12) + 0.03 * sin(20.0 * p.x) * sin(20.0 * p.y);
  float ds = sdPolygon(p - vec2(-1.1, 0.0), star);
  float dg = sdPolygon(p - vec2(0.0, 0.0), gear);
  float db = sdPolygon(p - vec2(1.1, 0.0), blob);
  col = mix(col, vec3(1.0, 0.75, 0.2), step(ds, 0.0));
  col = mix(col, vec3(0.3, 0.6, 1.0), step(dg, 0.0));
  col = mix(col, vec3(0.9, 0.3, 0.5), step(db, 0.0));
  float d = min(ds, min(dg, db));
  col *= 1.0 - 0.5 * exp(-40.0 * abs(d));  // outline
  return col;
}

void mainImage(out vec4 fragColor, in vec2 fragCoord) {
  vec2 star[NV], gear[NV], blob[NV];
  for (int i = ZERO; i < NV; i++) {
    float a = 6.2831853 * float(i) / float(NV);
    float wob = 1.0 + 0.08 * sin(3.0 * iTime + 5.0 * a);
    star[i] = 0.45 * wob * kStar[i];
    gear[i] = 0.45 * kGear[i] * vec2(cos(a + 0.3 * iTime), sin(a + 0.3 * iTime));
    blob[i] = 0.45 * kBlob[i] * wob * vec2(cos(a), sin(a));
  }
  vec2 jitter[SS * SS];
  for (int k = ZERO; k < SS * SS; k++)
    jitter[k] = (vec2(k % SS, k / SS) + hash12(fragCoord + float(k))) / float(SS) - 0.5;
  vec3 col = vec3(0.0);
  for (int k = ZERO; k < SS * SS; k++)
    col += shade((2.0 * (fragCoord + jitter[k]) - iResolution.xy) / iResolution.y, star, gear, blob);
  fragColor = vec4(pow(col / float(SS * SS), vec3(0.4545)), 1.0);
}
