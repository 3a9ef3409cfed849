// Course scene 1: plane and pyramid, diffuse lighting, no shadow.
#include "lib/course_scene.glsl"

void mainImage(out vec4 fragColor, in vec2 fragCoord) {
  vec3 ro;
  vec3 rd = cameraRay(fragCoord, ro);
  vec3 col = vec3(0);
  float d = rayMarch(ro, rd, 0.01, MAX_DIST);

  if (d > MAX_DIST) col = vec3(0.0);
  else {
    vec3 p = ro + rd * d;
    vec3 normal = calcNormal(p);
    vec3 lightDir = normalize(LIGHT_POS - p);
    float ambient = 0.2;
    float scalar = dot(normal, lightDir);
    float diffuse = clamp(scalar, ambient, 1.);
    col = vec3(diffuse);
  }
  fragColor = vec4(col, 1.0);
}
