// Buffer B of ssao.glsl: the occluded fraction of each pixel's hemisphere, estimated from the
// depth map alone (Buffer A). The normal comes from the neighbouring depths; each of AO_SAMPLES
// directions (turned by a per-pixel hash, which Buffer C's blur averages out) is walked in
// AO_STEPS steps up to AO_RADIUS, and counts as occluded at the first step that lies behind the
// depth map's surface by less than AO_THICKNESS. x = the fraction, w = 1 on a hit.
#iChannel0 "file://ssao_depth.glsl"
#include "lib/course_scene.glsl"
#include "lib/ssao.glsl"

vec4 depthAt(ivec2 px) {
  ivec2 size = ivec2(iResolution.xy);
  if (any(lessThan(px, ivec2(0))) || any(greaterThanEqual(px, size))) return vec4(0);
  return texelFetch(iChannel0, px, 0);
}

// The smaller of the two one-sided differences along `step` (a depth edge does not bend it).
vec3 sideDelta(ivec2 px, ivec2 step, vec3 p) {
  vec4 a = depthAt(px + step), b = depthAt(px - step);
  vec3 da = a.xyz - p, db = p - b.xyz;
  if (a.w < 0.5) return db;
  if (b.w < 0.5) return da;
  return dot(da, da) < dot(db, db) ? da : db;
}

void mainImage(out vec4 fragColor, in vec2 fragCoord) {
  ivec2 px = ivec2(fragCoord);
  vec4 here = depthAt(px);
  fragColor = vec4(0);
  if (here.w < 0.5) return;
  vec3 ro;
  cameraRay(fragCoord, ro);
  vec3 p = here.xyz;
  vec3 n = normalize(cross(sideDelta(px, ivec2(1, 0), p), sideDelta(px, ivec2(0, 1), p)));
  if (dot(n, ro - p) < 0.0) n = -n;
  float turn = 6.2831853 * pixelHash(fragCoord);
  float occluded = 0.0;
  for (int i = 0; i < AO_SAMPLES; i++) {
    vec3 dir = hemisphereDir(i, AO_SAMPLES, n, turn);
    for (int s = 1; s <= AO_STEPS; s++) {
      vec3 q = p + n * 0.01 + dir * (AO_RADIUS * float(s) / float(AO_STEPS));
      vec3 sp = projectToScreen(q, ro, iResolution.xy);
      if (sp.z < 0.0) break;
      vec4 seen = depthAt(ivec2(floor(sp.xy)));
      if (seen.w < 0.5) continue;
      float behind = distance(q, ro) - distance(seen.xyz, ro);
      if (behind > 0.005 && behind < AO_THICKNESS) {
        occluded += 1.0;
        break;
      }
    }
  }
  fragColor = vec4(occluded / float(AO_SAMPLES), 0, 0, 1);
}
