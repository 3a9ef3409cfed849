// The Image pass of the pointcloud_nonfinite case: its Buffer A is a hit everywhere (w = 1) and
// its x is infinite from pixel x = 3 on.
#iChannel0 "file://nonfinite_buffer.glsl"
void mainImage(out vec4 c, in vec2 f) { c = texelFetch(iChannel0, ivec2(f), 0); }
