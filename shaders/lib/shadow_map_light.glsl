// The light's camera of the shadow-map scenes (shadow_map.glsl, pcf.glsl) and its Buffer A
// (shadow_map_buffer.glsl): a perspective camera at LIGHT_POS looking at LIGHT_TARGET with a
// square frustum of LIGHT_FOV degrees. The map is the lower-left MAP_SIZE x MAP_SIZE texels of
// Buffer A (at most the buffer's smaller side: the buffer has the output's size). A texel holds
// the world-space point its light ray hits in xyz and 1 in w (0: the ray hit nothing), so the
// depth from the light is distance(xyz, LIGHT_POS).
#ifndef LIGHT_POS
#define LIGHT_POS vec3(-2, 2, 1.0)
#endif
#ifndef LIGHT_TARGET
#define LIGHT_TARGET vec3(0.3, 0.0, -0.1)  // the frustum holds the pyramid and its shadow
#endif
#ifndef LIGHT_FOV
#define LIGHT_FOV 34.0                     // degrees, full angle of the square frustum
#endif
#ifndef MAP_SIZE
#define MAP_SIZE 256                       // texels on a side
#endif

// The map's size in texels: MAP_SIZE, or the buffer's smaller side when that is less.
int shadowMapSize(vec2 bufferSize) {
  return int(min(float(MAP_SIZE), min(bufferSize.x, bufferSize.y)));
}

// The light's orthonormal frame: right, up, forward (towards LIGHT_TARGET).
mat3 lightFrame() {
  vec3 f = normalize(LIGHT_TARGET - LIGHT_POS);
  vec3 r = normalize(cross(f, vec3(0, 1, 0)));
  vec3 u = cross(r, f);
  return mat3(r, u, f);
}

float lightTanHalfFov() { return tan(radians(LIGHT_FOV) * 0.5); }

// The ray of the light's camera through map coordinate uv in [0, 1]^2.
vec3 lightRay(vec2 uv) {
  mat3 m = lightFrame();
  vec2 ndc = (uv * 2.0 - 1.0) * lightTanHalfFov();
  return normalize(m[0] * ndc.x + m[1] * ndc.y + m[2]);
}

// The map coordinate of world point p ([0, 1]^2 inside the frustum); false behind the light.
bool lightProject(vec3 p, out vec2 uv) {
  mat3 m = lightFrame();
  vec3 v = p - LIGHT_POS;
  float z = dot(v, m[2]);
  if (z <= 0.0) return false;
  uv = vec2(dot(v, m[0]), dot(v, m[1])) / (z * lightTanHalfFov()) * 0.5 + 0.5;
  return true;
}

// 1 when p is lit according to the map texel at uv (in texels: uv * size + offset), 0 when that
// texel holds a point closer to the light by more than `bias`. Outside the map: lit.
float shadowMapTest(sampler2D map, vec3 p, vec2 texelPos, int size, float bias) {
  ivec2 t = ivec2(floor(texelPos));
  if (t.x < 0 || t.y < 0 || t.x >= size || t.y >= size) return 1.0;
  vec4 s = texelFetch(map, t, 0);
  if (s.w < 0.5) return 1.0;
  return distance(p, LIGHT_POS) - bias > distance(s.xyz, LIGHT_POS) ? 0.0 : 1.0;
}
