// mediump / lowp compute at 32 bits in WebGL2 on desktop GPUs and SwiftShader; llvmpipe computes
// mediump as fp16 (fract(0.7 * 43758.5453) is 0 there).
void mainImage(out vec4 fragColor, in vec2 fragCoord) {
  mediump float seven = 0.7 * iResolution.z;
  mediump float h = fract(seven * 43758.5453);
  mediump float g = fract(fragCoord.x / iResolution.x * 300.0 + 0.5);
  lowp float l = fract(fragCoord.y * 37.1);
  fragColor = vec4(h, g, l, 1.0);
}
