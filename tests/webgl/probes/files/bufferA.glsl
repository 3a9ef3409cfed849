#iChannel0 "self"
#iChannel1 "file://bufferB.glsl"
// A dot moving one pixel a frame leaves a fading trail; green counts frames (buffers start at 0).
void mainImage(out vec4 fragColor, in vec2 fragCoord) {
  vec4 prev = texelFetch(iChannel0, ivec2(fragCoord), 0);
  vec4 b = texelFetch(iChannel1, ivec2(fragCoord), 0);
  vec2 dot = vec2(4.5 + float(iFrame) * 3.0, iResolution.y * 0.5);
  float hit = step(length(fragCoord - dot), 2.5);
  fragColor = vec4(max(prev.r * 0.75, hit), prev.g + 1.0 / 16.0, b.b, 1.0);
}
