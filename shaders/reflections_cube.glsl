// Cube A of reflections.glsl: the environment map of the lecture ("put the camera at the centre of
// the reflections"): the scene without the mirror pyramid, seen from ENV_CENTER in every
// direction. It reads no time, frame or mouse: toyrun draws it once and keeps it.
#include "lib/course_scene.glsl"
#include "lib/reflections_scene.glsl"

void mainCubemap(out vec4 fragColor, in vec2 fragCoord, in vec3 rayOri, in vec3 rayDir) {
  fragColor = vec4(environment(ENV_CENTER, rayDir), 1.0);
}
