// Heavy-compile shape: a large IQ-style ray marcher with many primitives and jittered
// supersampling. The scene's 24 primitives bob up and down: their centres are computed at run
// time into an array, and map() loops over it (trip count == array size: NIR force-unrolls it).
// The AA*AA jittered samples are taken from a per-pixel array the same way, so render() (march
// loop, 4 normal taps, occlusion and shadow loops, each with map() inlined) is copied AA*AA times.
#ifndef AA
#define AA 3
#endif
#ifndef NPRIM
#define NPRIM 24
#endif
#ifndef ZERO
#define ZERO 0
#endif

const vec3 kBase[24] = vec3[](
    vec3(-2.0, 0.5, 0.0), vec3(-1.0, 0.4, 0.5), vec3(0.0, 0.6, -0.5), vec3(1.0, 0.3, 0.2),
    vec3(2.0, 0.5, -0.2), vec3(-2.5, 0.3, 1.5), vec3(-1.5, 0.7, 1.8), vec3(-0.5, 0.2, 1.2),
    vec3(0.5, 0.5, 1.6), vec3(1.5, 0.4, 1.4), vec3(2.5, 0.6, 1.9), vec3(-2.2, 0.4, -1.5),
    vec3(-1.2, 0.3, -1.8), vec3(-0.2, 0.5, -1.3), vec3(0.8, 0.6, -1.6), vec3(1.8, 0.3, -1.2),
    vec3(2.8, 0.4, -1.7), vec3(-3.0, 0.8, 0.4), vec3(3.0, 0.7, 0.6), vec3(0.0, 1.4, 0.3),
    vec3(-0.7, 1.1, -0.6), vec3(0.7, 1.2, 0.8), vec3(-1.6, 1.0, 0.9), vec3(1.6, 1.1, -0.9));
const vec4 kShape[24] = vec4[](
    vec4(0.40, 0.0, 0.0, 0.0), vec4(0.30, 0.2, 0.3, 1.0), vec4(0.35, 0.0, 0.0, 2.0),
    vec4(0.25, 0.3, 0.1, 1.0), vec4(0.40, 0.1, 0.0, 3.0), vec4(0.20, 0.0, 0.0, 0.0),
    vec4(0.30, 0.2, 0.2, 1.0), vec4(0.15, 0.0, 0.0, 2.0), vec4(0.35, 0.1, 0.3, 3.0),
    vec4(0.25, 0.0, 0.0, 0.0), vec4(0.30, 0.3, 0.2, 1.0), vec4(0.20, 0.0, 0.0, 2.0),
    vec4(0.30, 0.2, 0.0, 3.0), vec4(0.25, 0.0, 0.0, 0.0), vec4(0.35, 0.1, 0.2, 1.0),
    vec4(0.20, 0.0, 0.0, 2.0), vec4(0.30, 0.2, 0.1, 3.0), vec4(0.40, 0.0, 0.0, 0.0),
    vec4(0.35, 0.3, 0.3, 1.0), vec4(0.30, 0.0, 0.0, 2.0), vec4(0.20, 0.1, 0.2, 3.0),
    vec4(0.25, 0.0, 0.0, 0.0), vec4(0.20, 0.2, 0.1, 1.0), vec4(0.30, 0.0, 0.0, 2.0));

vec3 kCenter[NPRIM];

float hash12(vec2 p) {
  vec3 p3 = fract(vec3(p.xyx) * 0.1031);
  p3 += dot(p3, p3.yzx + 33.33);
  return fract((p3.x + p3.y) * p3.z);
}

float sdBox(vec3 p, vec3 b) {
  vec3 q = abs(p) - b;
  return length(max(q, 0.0)) + min(max(q.x, max(q.y, q.z)), 0.0);
}
float sdTorus(vec3 p, vec2 t) { return length(vec2(length(p.xz) - t.x, p.y)) - t.y; }
float smin(float a, float b, float k) {
  float h = clamp(0.5 + 0.5 * (b - a) / k, 0.0, 1.0);
  return mix(b, a, h) - k * h * (1.0 - h);
}
mat2 rot(float a) { float c = cos(a), s = sin(a); return mat2(c, -s, s, c); }

vec2 map(vec3 p) {
  vec2 res = vec2(p.y, 0.0);  // ground plane, material 0
  for (int i = ZERO; i < NPRIM; i++) {
    vec3 q = p - kCenter[i];
    vec4 s = kShape[i];
    q.xz *= rot(float(i) * 0.7);
    float d;
    if (s.w < 0.5) d = length(q) - s.x;
    else if (s.w < 1.5) d = sdBox(q, vec3(s.x, s.x + s.y, s.x + s.z)) - 0.05;
    else if (s.w < 2.5) d = sdTorus(q, vec2(s.x, 0.08));
    else d = max(sdBox(q, vec3(s.x)), -(length(q) - s.x * 1.25));
    res.x = smin(res.x, d, 0.1);
    if (d < res.x + 0.01) res.y = float(i + 1);
  }
  return res;
}

vec3 calcNormal(vec3 p) {
  const vec2 e = vec2(1.0, -1.0) * 0.0005;
  return normalize(e.xyy * map(p + e.xyy).x + e.yyx * map(p + e.yyx).x +
                   e.yxy * map(p + e.yxy).x + e.xxx * map(p + e.xxx).x);
}

float calcAO(vec3 pos, vec3 nor) {
  float occ = 0.0, sca = 1.0;
  for (int i = ZERO; i < 5; i++) {
    float h = 0.01 + 0.12 * float(i) / 4.0;
    float d = map(pos + h * nor).x;
    occ += (h - d) * sca;
    sca *= 0.95;
  }
  return clamp(1.0 - 3.0 * occ, 0.0, 1.0);
}

float softShadow(vec3 ro, vec3 rd) {
  float res = 1.0, t = 0.02;
  for (int i = ZERO; i < 32; i++) {
    float h = map(ro + rd * t).x;
    res = min(res, 8.0 * h / t);
    t += clamp(h, 0.02, 0.2);
    if (res < 0.005 || t > 6.0) break;
  }
  return clamp(res, 0.0, 1.0);
}

vec3 render(vec3 ro, vec3 rd) {
  vec3 col = vec3(0.7, 0.8, 1.0) - 0.5 * rd.y;
  float t = 0.0;
  vec2 h = vec2(1.0, 0.0);
  for (int i = ZERO; i < 96; i++) {
    h = map(ro + rd * t);
    if (abs(h.x) < 0.0005 * t || t > 20.0) break;
    t += h.x;
  }
  if (t < 20.0) {
    vec3 pos = ro + rd * t;
    vec3 nor = calcNormal(pos);
    vec3 mate = 0.2 + 0.2 * sin(h.y * 1.3 + vec3(0.0, 1.0, 2.0));
    vec3 lig = normalize(vec3(-0.5, 0.6, -0.4));
    float dif = clamp(dot(nor, lig), 0.0, 1.0) * softShadow(pos, lig);
    float occ = calcAO(pos, nor);
    col = mate * (dif * vec3(1.3, 1.0, 0.7) + occ * vec3(0.4, 0.5, 0.6));
    col = mix(col, vec3(0.7, 0.8, 1.0), 1.0 - exp(-0.002 * t * t));
  }
  return col;
}

void mainImage(out vec4 fragColor, in vec2 fragCoord) {
  for (int i = ZERO; i < NPRIM; i++)
    kCenter[i] = kBase[i] + vec3(0.0, 0.15 * sin(1.7 * iTime + 2.1 * float(i)), 0.0);
  vec2 jitter[AA * AA];
  for (int i = ZERO; i < AA * AA; i++)
    jitter[i] = (vec2(i % AA, i / AA) + vec2(hash12(fragCoord + float(i)), hash12(fragCoord - float(i)))) / float(AA) - 0.5;
  vec3 ro = vec3(4.5 * sin(0.2 * iTime), 2.0, -4.5 * cos(0.2 * iTime));
  vec3 ww = normalize(vec3(0.0, 0.5, 0.0) - ro);
  vec3 uu = normalize(cross(ww, vec3(0.0, 1.0, 0.0)));
  vec3 vv = cross(uu, ww);
  vec3 tot = vec3(0.0);
  for (int i = ZERO; i < AA * AA; i++) {
    vec2 p = (2.0 * (fragCoord + jitter[i]) - iResolution.xy) / iResolution.y;
    vec3 rd = normalize(p.x * uu + p.y * vv + 1.8 * ww);
    tot += render(ro, rd);
  }
  tot /= float(AA * AA);
  fragColor = vec4(pow(tot, vec3(0.4545)), 1.0);
}
