// The Image pass of the --pass and --pointcloud error cases; its Buffer A writes no hit (w = 0).
#iChannel0 "file://pass_buffer.glsl"
void mainImage(out vec4 c, in vec2 f) { c = texelFetch(iChannel0, ivec2(f), 0); }
