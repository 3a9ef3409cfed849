// A loop counter declared without a value starts at zero in WebGL2 (ANGLE), every time its
// loop is entered: 3 x 4 iterations of the inner loop here, 3 x 2 of the second.
void mainImage(out vec4 fragColor, in vec2 fragCoord) {
  float acc = 0.0;
  int n = 0;
  for (int j = 0; j < 3; j++) {
    for (float i; i < 4.0; i++) acc += 0.0625;
    for (int k; k < 2; k++) n += 1;
  }
  fragColor = vec4(acc, float(n) / 8.0, fragCoord.y / iResolution.y, 1.0);
}
