// A cube map looked up in every direction (latitude-longitude layout). Directions stay off the
// face edges' exact diagonals, so nearest filtering picks one face.
void mainImage(out vec4 fragColor, in vec2 fragCoord) {
  vec2 uv = fragCoord / iResolution.xy;
  float phi = (uv.x - 0.5) * 6.2831853 + 0.1, theta = (uv.y - 0.5) * 3.1415927 * 0.97;
  vec3 d = vec3(cos(theta) * sin(phi), sin(theta), cos(theta) * cos(phi));
  fragColor = vec4(texture(iChannel0, d).rgb, 1.0);
}
