// A music channel (tests/webgl/probes/media/a/tones.wav: 1.5 s of 440 Hz, 2500 Hz and a sweep
// from 200 Hz to 8 kHz). Row 0: the texture's row 0 (the spectrum, getByteFrequencyData), row 1:
// its row 1 (the waveform, getByteTimeDomainData), texel x at pixel x, read exactly; .g and .b
// show that the texture has one channel. Row 2: iChannelTime[0] and iChannelResolution[0].
void mainImage(out vec4 fragColor, in vec2 fragCoord) {
  ivec2 p = ivec2(fragCoord);
  if (p.y < 2) {
    fragColor = vec4(texelFetch(iChannel0, p, 0).rgb, 1.0);
  } else {
    vec3 res = iChannelResolution[0];
    fragColor = vec4(iChannelTime[0] / 2.0, fract(iChannelTime[0] * 16.0), res.x / 1024.0 + res.y / 16.0, 1.0);
  }
}
