// Mipmaps of blocks16.png (four constant quadrants: every level's box average is exact).
// Left: textureLod at integer levels 0..4 in bands; right: texture() with exact power-of-two
// derivatives (1, 2 and 4 texels per pixel: levels 0, 1, 2).
void mainImage(out vec4 fragColor, in vec2 fragCoord) {
  vec3 c;
  if (fragCoord.x < iResolution.x * 0.5) {
    float lod = floor(5.0 * fragCoord.y / iResolution.y);
    c = textureLod(iChannel0, fragCoord / 32.0 + 0.13, lod).rgb;
  } else {
    int band = int(3.0 * fragCoord.y / iResolution.y);
    float scale = band == 0 ? 1.0 : band == 1 ? 2.0 : 4.0;
    c = texture(iChannel0, fragCoord * scale / 16.0).rgb;
  }
  fragColor = vec4(c, 1.0);
}
