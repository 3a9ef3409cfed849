// Course scene 9: reflections, environment map against ray tracing. The pyramid is a mirror and
// the plane a checkerboard that mirrors a little.
//   REFLECT_MODE 0: the reflection ray looks up Cube A (reflections_cube.glsl), the scene without
//     the pyramid seen from one point, ENV_CENTER, inside it: the lecture's environment mapping.
//     It is right only for a point at ENV_CENTER: on the pyramid the nearby plane is displaced,
//     and the plane cannot reflect the pyramid at all.
//   REFLECT_MODE 1: the reflection ray is ray marched, up to BOUNCES mirror bounces; after the
//     last one the ray sees the scene without the pyramid. It is the truth of mode 0
//     (`toyrun bench reflections.glsl --reference REFLECT_MODE=1`, docs/course.md). In this scene
//     a ray meets at most three surfaces (pyramid, plane, pyramid: a ray leaving a pyramid face
//     upwards only climbs, and the pyramid is convex), so BOUNCES >= 2 is exact; BOUNCES 1 misses
//     the third, at a few grazing pixels where the pyramid meets the plane; BOUNCES 0 leaves the
//     pyramid out of the plane's reflection, as mode 0 does.
#iChannel0 "file://reflections_cube.glsl"
#iChannel0::MinFilter "Linear"
#iChannel0::WrapMode "Clamp"
#include "lib/course_scene.glsl"
#include "lib/reflections_scene.glsl"
#ifndef REFLECT_MODE
#define REFLECT_MODE 0
#endif
#ifndef BOUNCES
#define BOUNCES 3
#endif

vec3 shade(vec3 ro, vec3 rd) {
  vec3 col = vec3(0);
  vec3 weight = vec3(1);
  for (int bounce = 0; bounce <= BOUNCES; bounce++) {
    float d = rayMarch(ro, rd, bounce == 0 ? 0.01 : 0.0, MAX_DIST);
    vec3 p = ro + rd * d;
    // Past MAX_DIST, or out of steps short of a surface (a ray grazing the plane): the sky.
    if (d > MAX_DIST || sdScene(p) > 10.0 * HIT_EPS) return col + weight * sky(rd);
    bool plane = onPlane(p);
    vec3 n = plane ? vec3(0, 1, 0) : calcNormal(p);
    float mirror = plane ? PLANE_MIRROR : MIRROR;
    col += weight * (1.0 - mirror) * diffuseColor(p, n, plane ? planeAlbedo(p) : PYRAMID_ALBEDO);
    weight *= mirror;
    rd = reflect(rd, n);
#if REFLECT_MODE == 0
    return col + weight * texture(iChannel0, rd).rgb;
#else
    ro = p + n * 0.002;
#endif
  }
  return col + weight * environment(ro, rd);
}

void mainImage(out vec4 fragColor, in vec2 fragCoord) {
  vec3 ro;
  vec3 rd = cameraRay(fragCoord, ro);
  fragColor = vec4(shade(ro, rd), 1.0);
}
