// Buffer A of pass_image.glsl: positions with w = 0 everywhere, so no pixel is a hit.
void mainImage(out vec4 c, in vec2 f) { c = vec4(f, 1.0, 0.0); }
