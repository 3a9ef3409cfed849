// Hash noise, the classic one-liner: fract(sin(dot(p, vec2(12.9898, 78.233))) * 43758.5453), one
// value per 4x4-pixel cell and channel. The multiplier turns the last bits of sin's result into
// the hash: one float ulp of sin near 1 (2^-24 .. 2^-23) moves fract(...) by up to
// 43758.5453 * 2^-23 = 0.0052, more than 1/255. `toyrun stress` classes it chaotic
// (docs/stability.md): no golden of it holds across GPUs.
float hash(vec2 p) { return fract(sin(dot(p, vec2(12.9898, 78.233))) * 43758.5453); }

void mainImage(out vec4 fragColor, in vec2 fragCoord) {
  vec2 cell = floor(fragCoord / 4.0);
  fragColor = vec4(hash(cell), hash(cell + 17.0), hash(cell + 41.0), 1.0);
}
