#iChannel0 "file://../../README.md.png"
void mainImage(out vec4 c, in vec2 f) { c = texture(iChannel0, f); }
