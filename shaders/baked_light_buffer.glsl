// Buffer A of baked_light.glsl: the plane's light map, baked. Each texel of the lower-left
// LIGHTMAP_SIZE square is a point of the plane lit by the area light through BAKE_SAMPLES hard
// shadow rays (lib/baked_light.glsl); the rest of the buffer is zero. It reads no time, frame,
// mouse or buffer, so its output is the same every frame: toyrun draws it once and keeps it
// (`toyrun info` says "drawn once"), as a bake would, while shadertoy.com redraws it each frame.
#include "lib/course_scene.glsl"
#include "lib/baked_light.glsl"

void mainImage(out vec4 fragColor, in vec2 fragCoord) {
  fragColor = vec4(0);
  if (fragCoord.x >= float(LIGHTMAP_SIZE) || fragCoord.y >= float(LIGHTMAP_SIZE)) return;
  float light = planeLight(texelToPlane(fragCoord));
  fragColor = vec4(light, light, light, 1.0);
}
