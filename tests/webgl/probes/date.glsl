// iDate = (year, month 0-11, day 1-31, seconds since midnight): one band per component.
void mainImage(out vec4 fragColor, in vec2 fragCoord) {
  int band = int(4.0 * fragCoord.y / iResolution.y);
  vec3 c;
  if (band == 0) {
    c = vec3((iDate.x - 2000.0) / 255.0, iDate.y / 11.0, iDate.z / 31.0);
  } else if (band == 1) {
    c = vec3(floor(iDate.w / 3600.0) / 23.0, floor(mod(iDate.w, 3600.0) / 60.0) / 59.0,
             floor(mod(iDate.w, 60.0)) / 59.0);
  } else if (band == 2) {
    c = vec3(fract(iDate.w), iDate.w / 86400.0, fract(iDate.w * 0.25));
  } else {
    c = vec3(iDate.y == 11.0 ? 1.0 : 0.0, iDate.y == 0.0 ? 1.0 : 0.0, iDate.z == 29.0 ? 1.0 : 0.0);
  }
  fragColor = vec4(c, 1.0);
}
