// 2D texture semantics with builtin://checker (R = 4 * column, G = 4 * row from the top,
// B = 8-px checker): the left half samples it once across (vflip default: row 0 at the top of
// the screen), the right half 1.5 times with repeat wrapping and mipmaps.
#iChannel0 "builtin://checker"
#iChannel0::MinFilter "Nearest"
#iChannel0::MagFilter "Nearest"
#iChannel1 "builtin://checker"
#iChannel1::MinFilter "LinearMipMapLinear"
#iChannel1::WrapMode "Repeat"
void mainImage(out vec4 fragColor, in vec2 fragCoord) {
  vec2 uv = fragCoord / iResolution.xy;
  vec3 col = uv.x < 0.5 ? texture(iChannel0, vec2(uv.x * 2.0, uv.y)).rgb
                        : texture(iChannel1, vec2(uv.x * 2.0 - 1.0, uv.y) * 1.5).rgb;
  fragColor = vec4(col, 1.0);
}
