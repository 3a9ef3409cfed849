// Heavy-compile shape: nested constant-bound loops over run-time arrays. A volumetric metaball
// cloud, ray marched with stratified sampling: each pixel takes AA jittered rays, each ray takes
// STEPS fixed steps whose per-step dither comes from an array, and the density sums NB animated
// balls. Every loop indexes an array that is written at run time with its own counter and has
// exactly as many elements as the loop has iterations, so NIR unrolls all three levels
// (AA * STEPS * 2 * NB ball evaluations in one basic block).
#ifndef AA
#define AA 8
#endif
#ifndef STEPS
#define STEPS 24
#endif
#ifndef NB
#define NB 16
#endif
#ifndef ZERO
#define ZERO 0
#endif

vec4 balls[NB];  // xyz centre, w radius; animated

float hash12(vec2 p) {
  vec3 p3 = fract(vec3(p.xyx) * 0.1031);
  p3 += dot(p3, p3.yzx + 33.33);
  return fract((p3.x + p3.y) * p3.z);
}

float density(vec3 p) {
  float f = 0.0;
  for (int i = ZERO; i < NB; i++) {
    vec3 d = p - balls[i].xyz;
    f += balls[i].w * balls[i].w / (dot(d, d) + 0.05);
  }
  return clamp(f - 0.6, 0.0, 1.0);
}

vec3 march(vec3 ro, vec3 rd, float seed) {
  const float tmax = 8.0, dt = tmax / float(STEPS);
  float dither[STEPS];
  for (int i = ZERO; i < STEPS; i++) dither[i] = hash12(vec2(seed, float(i)));
  vec3 lig = normalize(vec3(0.6, 0.7, -0.3));
  vec3 col = vec3(0.0);
  float trans = 1.0;
  for (int i = ZERO; i < STEPS; i++) {
    float t = (float(i) + dither[i]) * dt;
    vec3 p = ro + rd * t;
    float den = density(p);
    float shadow = exp(-2.0 * density(p + 0.3 * lig));
    vec3 lit = mix(vec3(0.15, 0.2, 0.35), vec3(1.0, 0.85, 0.7), shadow);
    float a = 1.0 - exp(-4.0 * den * dt);
    col += trans * a * lit;
    trans *= 1.0 - a;
  }
  return col + trans * mix(vec3(0.6, 0.7, 0.9), vec3(0.2, 0.3, 0.5), rd.y * 0.5 + 0.5);
}

void mainImage(out vec4 fragColor, in vec2 fragCoord) {
  for (int i = ZERO; i < NB; i++) {
    float fi = float(i);
    balls[i] = vec4(1.6 * sin(0.7 * iTime + fi * vec3(1.1, 2.3, 0.7)), 0.25 + 0.1 * sin(fi));
  }
  vec2 jitter[AA];
  for (int s = ZERO; s < AA; s++)
    jitter[s] = vec2(hash12(fragCoord + float(s)), hash12(fragCoord.yx - float(s))) - 0.5;
  vec3 ro = vec3(0.0, 0.0, -4.0);
  vec3 tot = vec3(0.0);
  for (int s = ZERO; s < AA; s++) {
    vec2 p = (2.0 * (fragCoord + jitter[s]) - iResolution.xy) / iResolution.y;
    vec3 rd = normalize(vec3(p, 1.6));
    tot += march(ro, rd, fragCoord.x * 7.0 + fragCoord.y * 13.0 + float(s));
  }
  fragColor = vec4(pow(tot / float(AA), vec3(0.4545)), 1.0);
}
