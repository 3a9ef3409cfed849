// Buffer A of ssao.glsl: the camera's depth map (the lecture's z-buffer). Each pixel stores the
// world-space point its camera ray hits in xyz and 1 in w (0 on a miss), so the depth is the
// distance of xyz from the camera. It reads no time, frame or mouse: toyrun draws it once.
#include "lib/course_scene.glsl"
#include "lib/ssao.glsl"

void mainImage(out vec4 fragColor, in vec2 fragCoord) {
  vec3 ro, p;
  fragColor = cameraHit(fragCoord, ro, p) ? vec4(p, 1.0) : vec4(0);
}
