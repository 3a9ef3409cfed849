#version 300 es
precision highp float;
out vec4 o;
#warning hi
#error boom
void main(){ int x = 1.0; o = vec4(1.0); }
