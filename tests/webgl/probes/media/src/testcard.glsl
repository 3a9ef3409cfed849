// The test-pattern video of the video probes (tests/webgl/probes/media/a/testcard.webm), written
// by toyrun itself: scripts/webgl/make-media.mjs renders this at 64x36, 10 fps, frames 0..29
// (3 s). Eight flat 16x18 blocks, so that a wrong frame shows: in the top row block i is lit in
// its own colour when bit i of the frame number is set (dark grey otherwise); in the bottom row
// block 0 is bit 4, blocks 1 and 2 cycle through 3 and 5 colours with the frame, block 3 stays.
const vec3 kLit[4] = vec3[4](vec3(0.9, 0.15, 0.1), vec3(0.1, 0.8, 0.2), vec3(0.15, 0.25, 0.9),
                              vec3(0.95, 0.9, 0.2));
const vec3 kCycle3[3] = vec3[3](vec3(0.9, 0.4, 0.7), vec3(0.3, 0.8, 0.8), vec3(0.6, 0.5, 0.2));
const vec3 kCycle5[5] = vec3[5](vec3(0.2, 0.3, 0.5), vec3(0.7, 0.7, 0.7), vec3(0.1, 0.6, 0.4),
                                vec3(0.8, 0.3, 0.2), vec3(0.45, 0.2, 0.75));

void mainImage(out vec4 fragColor, in vec2 fragCoord) {
  ivec2 p = ivec2(fragCoord);
  int block = p.x / 16;
  vec3 c = vec3(0.12);
  if (p.y >= 18) {
    if (((iFrame >> block) & 1) == 1) c = kLit[block];
  } else if (block == 0) {
    if (((iFrame >> 4) & 1) == 1) c = vec3(0.85);
  } else if (block == 1) {
    c = kCycle3[iFrame % 3];
  } else if (block == 2) {
    c = kCycle5[iFrame % 5];
  } else {
    c = vec3(0.55, 0.35, 0.15);
  }
  fragColor = vec4(c, 1.0);
}
