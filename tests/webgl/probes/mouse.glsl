// iMouse: xy the position, zw the click position; z > 0 while held, w > 0 on the click frame
// only. Band 0: the signs; band 1: the values; above: a dot at xy (red) and at |zw| (green).
void mainImage(out vec4 fragColor, in vec2 fragCoord) {
  vec3 c;
  if (fragCoord.y < 6.0) {
    c = vec3(iMouse.z > 0.0 ? 1.0 : iMouse.z < 0.0 ? 0.5 : 0.0,
             iMouse.w > 0.0 ? 1.0 : iMouse.w < 0.0 ? 0.5 : 0.0,
             iMouse == vec4(0.0) ? 1.0 : 0.0);
  } else if (fragCoord.y < 12.0) {
    c = fragCoord.x < iResolution.x * 0.5
        ? vec3(iMouse.x / iResolution.x, iMouse.y / iResolution.y, 0.25)
        : vec3(abs(iMouse.z) / iResolution.x, abs(iMouse.w) / iResolution.y, 0.75);
  } else {
    c = vec3(1.0 - smoothstep(1.0, 3.0, length(fragCoord - iMouse.xy)),
             1.0 - smoothstep(1.0, 3.0, length(fragCoord - abs(iMouse.zw))), 0.1);
  }
  fragColor = vec4(c, 1.0);
}
