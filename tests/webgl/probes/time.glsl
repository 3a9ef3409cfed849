// iTime, iFrame, iTimeDelta, iFrameRate under the fixed timestep (time = frame / fps), one
// horizontal band each (bottom to top), every value in three scalings.
void mainImage(out vec4 fragColor, in vec2 fragCoord) {
  int band = int(4.0 * fragCoord.y / iResolution.y);
  float x = fragCoord.x / iResolution.x;
  vec3 c;
  if (band == 0) {
    c = vec3(fract(iTime), floor(iTime) / 255.0, fract(iTime * 7.0 + x));
  } else if (band == 1) {
    c = vec3(float(iFrame % 256) / 255.0, float(iFrame / 256) / 255.0, float(iFrame & 7) / 7.0);
  } else if (band == 2) {
    c = vec3(iTimeDelta * 30.0, fract(1.0 / iTimeDelta / 64.0), iTimeDelta * 1000.0 / 255.0);
  } else {
    c = vec3(iFrameRate / 255.0, iFrameRate / 120.0, fract(iTime / iTimeDelta / 16.0));
  }
  fragColor = vec4(c, 1.0);
}
