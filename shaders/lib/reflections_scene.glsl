// The reflections scene (reflections.glsl and its Cube A, reflections_cube.glsl): the course's
// plane and pyramid, the pyramid a mirror, the plane a checkerboard that mirrors a little, under a
// sky. Shared by the cube map (which sees the scene without the pyramid from ENV_CENTER) and the
// Image pass (which looks reflections up in that cube map or ray marches them).
#ifndef MIRROR
#define MIRROR 0.85                  // the pyramid's reflectance
#endif
#ifndef PLANE_MIRROR
#define PLANE_MIRROR 0.4             // the plane's
#endif
#ifndef ENV_CENTER
#define ENV_CENTER vec3(0, 0.35, 0)  // the cube map's centre of projection, inside the pyramid
#endif
#ifndef PYRAMID_ALBEDO
#define PYRAMID_ALBEDO vec3(0.9, 0.5, 0.2)  // the colour of the light the pyramid does not mirror
#endif
#ifndef CHECKER
#define CHECKER 2.0                  // checker squares per scene unit
#endif

vec3 sky(vec3 rd) {
  float up = clamp(rd.y, 0.0, 1.0);
  vec3 col = mix(vec3(0.75, 0.8, 0.9), vec3(0.25, 0.45, 0.85), sqrt(up));
  vec3 sun = normalize(LIGHT_POS);
  return col + vec3(1.0, 0.9, 0.7) * pow(max(dot(rd, sun), 0.0), 48.0);
}

vec3 planeAlbedo(vec3 p) {
  vec2 c = floor(p.xz * CHECKER);
  return mod(c.x + c.y, 2.0) < 1.0 ? vec3(0.85) : vec3(0.2, 0.25, 0.3);
}

// The light that leaves a surface point other than by mirror reflection: albedo times the course's
// clamped diffuse term.
vec3 diffuseColor(vec3 p, vec3 n, vec3 albedo) {
  return albedo * clamp(dot(n, normalize(LIGHT_POS - p)), 0.2, 1.0);
}

// The scene without the pyramid, seen from ro along rd: the plane (its own mirror part reflecting
// the sky) or the sky. What Cube A stores, and what the ray march adds after its last bounce.
vec3 environment(vec3 ro, vec3 rd) {
  if (rd.y >= -1e-4 || ro.y <= 0.0) return sky(rd);
  vec3 p = ro + rd * (-ro.y / rd.y);
  vec3 n = vec3(0, 1, 0);
  return mix(diffuseColor(p, n, planeAlbedo(p)), sky(reflect(rd, n)), PLANE_MIRROR);
}

// Whether the hit at p is the plane (else the pyramid).
bool onPlane(vec3 p) { return sdPlane(p, vec3(0, 1, 0), 0.0) < sdPyramid(p, 1.0); }
