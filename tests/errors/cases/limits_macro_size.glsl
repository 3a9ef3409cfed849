// WebGL refuses: a macro call expanding to 16,383 tokens (ANGLE's limit: 10,000).
#define D(x) x+x
void mainImage(out vec4 c, in vec2 f) {
  float a = f.x * 0.001;
  float x = D(D(D(D(D(D(D(D(D(D(D(D(D(D(a))))))))))))));
  c = vec4(x);
}
