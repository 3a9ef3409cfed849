// The Image pass of the shadow-map scenes (shadow_map.glsl, pcf.glsl): hard_shadow.glsl's shading
// with the shadow ray replaced by the map. The including scene defines, before this file,
//   float mapOcclusion(vec3 p, vec2 texelPos, int size);
// the lit fraction (0..1) of point p, which projects to texelPos of a size x size map.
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
    float occ = 1.0;
    vec2 uv;
    if (lightProject(p, uv)) {
      int size = shadowMapSize(iChannelResolution[0].xy);
      occ = mapOcclusion(p, uv * float(size), size);
    }
    col = vec3(diffuse * occ);
  }
  fragColor = vec4(col, 1.0);
}
