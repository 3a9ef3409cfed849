// The scene of the course on shadows and reflections: a plane and a pyramid, ray marched.
// Shared by raymarch.glsl, hard_shadow.glsl, soft_shadow.glsl and envmap.glsl.
// Quality knobs are macros, overridable with `toyrun render -D NAME=VALUE`.
#ifndef MAX_STEPS
#define MAX_STEPS 255      // ray-march iterations
#endif
#ifndef HIT_EPS
#define HIT_EPS 0.001      // a ray has hit when the distance drops below this
#endif
#ifndef MAX_DIST
#define MAX_DIST 100.0
#endif
#ifndef NORMAL_EPS
#define NORMAL_EPS 0.0005  // tetrahedron offset of calcNormal
#endif

float sdPlane(vec3 p, vec3 n, float h) {
  // n must be normalized
  return dot(p, n) + h;
}

float sdPyramid(vec3 p, float h) {
  float m2 = h * h + 0.25;
  p.xz = abs(p.xz);
  p.xz = (p.z > p.x) ? p.zx : p.xz;
  p.xz -= 0.5;

  vec3 q = vec3(p.z, h * p.y - 0.5 * p.x, h * p.x + 0.5 * p.y);
  float s = max(-q.x, 0.0);
  float t = clamp((q.y - 0.5 * p.z) / (m2 + 0.25), 0.0, 1.0);
  float a = m2 * (q.x + s) * (q.x + s) + q.y * q.y;
  float b = m2 * (q.x + 0.5 * t) * (q.x + 0.5 * t) + (q.y - m2 * t) * (q.y - m2 * t);
  float d2 = min(q.y, -q.x * m2 - q.y * 0.5) > 0.0 ? 0.0 : min(a, b);
  return sqrt((d2 + q.z * q.z) / m2) * sign(max(q.z, -p.y));
}

float sdScene(vec3 p) {
  float pyramid = sdPyramid(p, 1.0);
  float plane = sdPlane(p, vec3(0, 1, 0), 0.0);
  return min(plane, pyramid);
}

float rayMarch(vec3 ro, vec3 rd, float start, float end) {
  float depth = start;
  for (int i = 0; i < MAX_STEPS; i++) {
    vec3 p = ro + depth * rd;
    float d = sdScene(p);
    depth += d;
    if (d < HIT_EPS || depth > end) break;
  }
  return depth;
}

vec3 calcNormal(vec3 p) {
  vec2 e = vec2(1.0, -1.0) * NORMAL_EPS;
  return normalize(e.xyy * sdScene(p + e.xyy) + e.yyx * sdScene(p + e.yyx) +
                   e.yxy * sdScene(p + e.yxy) + e.xxx * sdScene(p + e.xxx));
}

// The course's camera: at (0, 0.7, 4) looking down -z; uv has y in [-0.5, 0.5].
vec3 cameraRay(vec2 fragCoord, out vec3 ro) {
  vec2 uv = (fragCoord - .5 * iResolution.xy) / iResolution.y;
#ifdef CAMERA_POS
  ro = CAMERA_POS;
#else
  ro = vec3(0, 0.7, 4);
#endif
  return normalize(vec3(uv, -1));
}

#ifndef LIGHT_POS
#define LIGHT_POS vec3(-2, 2, 1.0)
#endif
