// An #include of a device: an input error before anything is read (it used to grow without end).
#include "/dev/zero"
void mainImage(out vec4 fragColor, in vec2 fragCoord) { fragColor = vec4(1.0); }
