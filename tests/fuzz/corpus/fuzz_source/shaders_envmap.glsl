// Course scene 4: environment mapping. The camera ray that misses shows the cube map; a ray that
// hits is reflected about the surface normal and the reflection ray samples the cube map.
// The cube map is toyrun's built-in sky; any six faces work: --channel0 "sky_{}.png" (px..nz).
#iChannel0 "builtin://sky"
#iChannel0::Type "CubeMap"
#iChannel0::MinFilter "LinearMipMapLinear"
#iChannel0::WrapMode "Clamp"
#include "lib/course_scene.glsl"
#ifndef REFLECTIVITY
#define REFLECTIVITY 0.6
#endif

void mainImage(out vec4 fragColor, in vec2 fragCoord) {
  vec3 ro;
  vec3 rd = cameraRay(fragCoord, ro);
  vec3 col;
  float d = rayMarch(ro, rd, 0.01, MAX_DIST);

  if (d > MAX_DIST) col = texture(iChannel0, rd).rgb;
  else {
    vec3 p = ro + rd * d;
    vec3 normal = calcNormal(p);
    vec3 lightDir = normalize(LIGHT_POS - p);
    float diffuse = clamp(dot(normal, lightDir), 0.2, 1.);
    vec3 reflected = texture(iChannel0, reflect(rd, normal)).rgb;
    col = mix(vec3(diffuse), reflected, REFLECTIVITY);
  }
  fragColor = vec4(col, 1.0);
}
