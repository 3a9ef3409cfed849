// A 1-D sin hash at large arguments: fract(sin(n) * 1e4) with n the pixel's index (up to 90000
// at 400x225). Its multiplier is small, so one ulp of sin (about 1e4 * 6e-8 = 6e-4) stays under
// 1/255 and only larger errors move it; sin at arguments this large is where GPUs' range
// reduction differs most (docs/stability.md).
float hash(float n) { return fract(sin(n) * 1e4); }

void mainImage(out vec4 fragColor, in vec2 fragCoord) {
  float n = floor(fragCoord.y) * iResolution.x + floor(fragCoord.x);
  fragColor = vec4(hash(n), hash(n + 0.5), hash(n + 0.25), 1.0);
}
