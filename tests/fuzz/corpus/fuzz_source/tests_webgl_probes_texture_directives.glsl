// Channels from the file's own directives (the VS Code Shader Toy convention both renderers
// read): a 2D texture with nearest filtering, clamp and no flip; a cube map by {} pattern; the
// keyboard (all keys up: zeros, iChannelResolution (256, 3, 1)).
#iChannel0 "file://media/a/grid8.png"
#iChannel0::MinFilter "Nearest"
#iChannel0::MagFilter "Nearest"
#iChannel0::WrapMode "Clamp"
#iChannel0::VFlip "false"
#iChannel1 "file://media/a/cube_{}.png"
#iChannel1::Type "CubeMap"
#iChannel1::MinFilter "Linear"
#iChannel2 "keyboard"
void mainImage(out vec4 fragColor, in vec2 fragCoord) {
  vec2 uv = fragCoord / iResolution.xy;
  vec3 c;
  if (fragCoord.y < 4.0) {
    c = vec3(iChannelResolution[2].xy / 255.0, texelFetch(iChannel2, ivec2(65, 0), 0).x + 0.5);
  } else if (uv.x < 0.5) {
    c = texture(iChannel0, uv * vec2(2.5, 1.25) - 0.125).rgb;
  } else {
    float phi = (uv.x - 0.75) * 12.566 + 0.1, theta = (uv.y - 0.5) * 3.0;
    c = texture(iChannel1, vec3(cos(theta) * sin(phi), sin(theta), cos(theta) * cos(phi))).rgb;
  }
  fragColor = vec4(c, 1.0);
}
