// Buffer A of ssao.glsl: the camera's depth map (the lecture's z-buffer). Each pixel stores the
// world-space point its camera ray hits in xyz and 1 in w (0 on a miss), so the depth is the
// distance of xyz from the camera. It reads no time, frame or mouse: toyrun draws it once.
#include "lib/course_scene.glsl"

void mainImage(out vec4 fragColor, in vec2 fragCoord) {
  vec3 ro;
  vec3 rd = cameraRay(fragCoord, ro);
  float d = rayMarch(ro, rd, 0.01, MAX_DIST);
  fragColor = d <= MAX_DIST ? vec4(ro + rd * d, 1.0) : vec4(0);
}
