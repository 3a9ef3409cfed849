// A video channel (tests/webgl/probes/media/a/testcard*.webm: 64x36, 10 fps, 3 s, eight flat
// 16x18 blocks that change with the frame). Rows 0-35: each pixel shows its block's centre, so
// only flat colour is compared (a decoder's chroma upsampling blends at the blocks' edges; what
// is compared is which frame is shown and its colours); rows 36-39: iChannelTime[0] and
// iChannelResolution[0].
void mainImage(out vec4 fragColor, in vec2 fragCoord) {
  vec3 res = iChannelResolution[0];
  if (fragCoord.y < 36.0) {
    vec2 block = floor(fragCoord / vec2(16.0, 18.0));
    fragColor = texture(iChannel0, (block + 0.5) / vec2(4.0, 2.0));
  } else {
    fragColor = vec4(iChannelTime[0] / 4.0, fract(iChannelTime[0] * 16.0),
                     res.x / 128.0 + res.y / 1024.0, 1.0);
  }
}
