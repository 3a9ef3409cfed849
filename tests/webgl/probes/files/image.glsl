// Buffers from files (the VS Code Shader Toy convention toyrun reads): Buffer A is bufferA.glsl,
// a trail that feeds back on itself ("self"); Buffer B is bufferB.glsl, read by A this frame.
#iChannel0 "file://bufferA.glsl"
#iChannel1 "file://bufferB.glsl"
void mainImage(out vec4 fragColor, in vec2 fragCoord) {
  vec4 a = texelFetch(iChannel0, ivec2(fragCoord), 0);
  vec4 b = texelFetch(iChannel1, ivec2(fragCoord), 0);
  fragColor = vec4(a.r, a.g, b.b, 1.0);
}
