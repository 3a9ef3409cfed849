// Buffer C of ssao.glsl: Buffer B's occlusion averaged over (2 BLUR_RADIUS + 1)^2 pixels (the
// lecture's "some average of the occlusion map to reduce the noise"), only over pixels whose
// point lies within AO_RADIUS / 4 of this one, so that the pyramid's edge does not bleed onto the
// plane. x = the occlusion, w = 1 on a hit.
#iChannel0 "file://ssao_depth.glsl"
#iChannel1 "file://ssao_occlusion.glsl"
#include "lib/course_scene.glsl"
#include "lib/ssao.glsl"

void mainImage(out vec4 fragColor, in vec2 fragCoord) {
  ivec2 px = ivec2(fragCoord);
  ivec2 size = ivec2(iResolution.xy);
  vec4 here = texelFetch(iChannel0, px, 0);
  fragColor = vec4(0);
  if (here.w < 0.5) return;
  float sum = 0.0, weight = 0.0;
  for (int y = -BLUR_RADIUS; y <= BLUR_RADIUS; y++) {
    for (int x = -BLUR_RADIUS; x <= BLUR_RADIUS; x++) {
      ivec2 q = px + ivec2(x, y);
      if (any(lessThan(q, ivec2(0))) || any(greaterThanEqual(q, size))) continue;
      vec4 d = texelFetch(iChannel0, q, 0);
      if (d.w < 0.5 || distance(d.xyz, here.xyz) > AO_RADIUS * 0.25) continue;
      sum += texelFetch(iChannel1, q, 0).x;
      weight += 1.0;
    }
  }
  fragColor = vec4(sum / weight, 0, 0, 1);
}
