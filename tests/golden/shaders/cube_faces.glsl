// Cube-map face orientation: an equirectangular view of builtin://faces (+X red, -X cyan,
// +Y green, -Y magenta, +Z blue, -Z yellow). Longitude 0 (the image centre) looks down -Z.
#iChannel0 "builtin://faces"
#iChannel0::Type "CubeMap"
#iChannel0::MinFilter "Nearest"
#iChannel0::MagFilter "Nearest"
void mainImage(out vec4 fragColor, in vec2 fragCoord) {
  vec2 uv = fragCoord / iResolution.xy;
  float lon = (uv.x * 2.0 - 1.0) * 3.14159265;
  float lat = (uv.y - 0.5) * 3.14159265;
  vec3 dir = vec3(sin(lon) * cos(lat), sin(lat), -cos(lon) * cos(lat));
  fragColor = vec4(texture(iChannel0, dir).rgb, 1.0);
}
