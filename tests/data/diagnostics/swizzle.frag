#version 300 es
precision highp float;
uniform float iTime;
out vec4 o;
#line 1
void main() {
  vec3 e = vec3(iTime);
  float q = e.hxx;
  o = vec4(q);
}
