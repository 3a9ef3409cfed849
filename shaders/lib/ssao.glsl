// Screen-space ambient occlusion of the course's scene (ssao.glsl and its buffers). The lecture's
// definition: the fraction of the hemisphere above a point that is occluded within a distance
// AO_RADIUS. Both the screen-space estimate (Buffer B) and its ray-marched truth (ssao.glsl with
// -D AO_TRUTH=1) measure it with directions spread evenly over the hemisphere's solid angle.
#ifndef AO_RADIUS
#define AO_RADIUS 0.5      // the distance within which a surface occludes (scene units)
#endif
#ifndef AO_SAMPLES
#define AO_SAMPLES 16      // screen-space directions per pixel
#endif
#ifndef AO_STEPS
#define AO_STEPS 4         // depth-buffer tests along each direction
#endif
#ifndef AO_THICKNESS
#define AO_THICKNESS 0.5   // how far behind the depth buffer's surface a point still counts as inside
#endif
#ifndef BLUR_RADIUS
#define BLUR_RADIUS 2      // Buffer C averages (2 BLUR_RADIUS + 1)^2 pixels
#endif
#ifndef AO_TRUTH_RAYS
#define AO_TRUTH_RAYS 256  // rays of the ray-marched truth
#endif
#ifndef AMBIENT
#define AMBIENT 0.9        // the ambient light, equal from every direction
#endif

// Direction i of n spread evenly over the hemisphere around nrm (a spherical Fibonacci set:
// cos(theta) uniform in (0, 1], so every direction stands for the same solid angle), turned by
// `turn` radians about the normal.
vec3 hemisphereDir(int i, int n, vec3 nrm, float turn) {
  vec3 t = normalize(abs(nrm.y) < 0.9 ? cross(nrm, vec3(0, 1, 0)) : cross(nrm, vec3(1, 0, 0)));
  vec3 b = cross(nrm, t);
  float z = 1.0 - (float(i) + 0.5) / float(n);
  float r = sqrt(max(0.0, 1.0 - z * z));
  float phi = float(i) * 2.39996323 + turn;
  return t * (r * cos(phi)) + b * (r * sin(phi)) + nrm * z;
}

// A hash of a pixel in [0, 1): integer arithmetic, the same on every GPU (no sin hash).
float pixelHash(vec2 fragCoord) {
  uvec2 q = uvec2(fragCoord);
  uint h = q.x * 1664525u + q.y * 1013904223u;
  h ^= h >> 16;
  h *= 0x7feb352du;
  h ^= h >> 15;
  h *= 0x846ca68bu;
  h ^= h >> 16;
  return float(h >> 8) / 16777216.0;
}

// The point the course's camera sees at fragCoord, if its ray meets a surface. A march that runs
// out of steps short of a surface (a ray grazing the plane near the horizon) is no hit: its last
// point floats above the plane (toyrun render --pointcloud showed 1058 such points at 320x180).
bool cameraHit(vec2 fragCoord, out vec3 ro, out vec3 p) {
  vec3 rd = cameraRay(fragCoord, ro);
  float d = rayMarch(ro, rd, 0.01, MAX_DIST);
  p = ro + rd * d;
  return d <= MAX_DIST && abs(sdScene(p)) < 2.0 * HIT_EPS;
}

// The screen pixel (fragCoord units) the course's camera sees world point q at; z < 0 behind.
vec3 projectToScreen(vec3 q, vec3 ro, vec2 resolution) {
  vec3 v = q - ro;
  if (v.z >= -1e-4) return vec3(0, 0, -1);
  return vec3(v.xy / -v.z * resolution.y + 0.5 * resolution, 1);
}
