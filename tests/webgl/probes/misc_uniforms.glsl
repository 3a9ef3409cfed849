// iSampleRate = 44100, iChannelTime[i] = 0, empty channels' iChannelResolution = 0,
// HW_PERFORMANCE = 1, iResolution.z = 1.
void mainImage(out vec4 fragColor, in vec2 fragCoord) {
  float chTime = iChannelTime[0] + iChannelTime[1] + iChannelTime[2] + iChannelTime[3];
  float chRes = length(iChannelResolution[0]) + length(iChannelResolution[1]) +
                length(iChannelResolution[2]) + length(iChannelResolution[3]);
#if HW_PERFORMANCE == 1
  float hw = 1.0;
#else
  float hw = 0.0;
#endif
  vec2 uv = fragCoord / iResolution.xy;
  fragColor = uv.x < 0.5 ? vec4(iSampleRate / 88200.0, 0.25 + chTime, 0.75 - chRes, 1.0)
                         : vec4(hw, iResolution.z * 0.5, uv.y, 1.0);
}
