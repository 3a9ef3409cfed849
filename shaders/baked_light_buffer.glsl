// Buffer A of baked_light.glsl: the plane's light map, baked. Each texel of the lower-left
// lightMapSize() square is a point of the plane lit by the area light through BAKE_SAMPLES hard
// shadow rays (lib/baked_light.glsl); the rest of the buffer is zero. It reads no time, frame,
// mouse or buffer, so its output is the same every frame: toyrun draws it once and keeps it
// (`toyrun info` says "drawn once"), as a bake would, while shadertoy.com redraws it each frame.
#include "lib/course_scene.glsl"
#include "lib/baked_light.glsl"

void mainImage(out vec4 fragColor, in vec2 fragCoord) {
  fragColor = vec4(0);
  int size = lightMapSize(iResolution.xy);
  if (fragCoord.x >= float(size) || fragCoord.y >= float(size)) return;
  float light = planeLight(texelToPlane(fragCoord, size));
  fragColor = vec4(light, light, light, 1.0);
}
