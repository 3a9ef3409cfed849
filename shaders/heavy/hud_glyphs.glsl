// Heavy-compile shape: a big switch inside nested loops. A terminal-style HUD with a segment font:
// a status line (clock, frame number) above ROWS-1 lines of scrolling text. Each line's characters
// are computed at run time into an array; a loop draws each character (a 40-case switch of
// segment lists). The character loop indexes the line array with its counter and has exactly as
// many iterations as the array has elements, and so does the row loop with the per-row scroll
// offsets, so NIR unrolls both: ROWS * NCHARS copies of the whole switch, which gallivm executes
// case by case under masks (one basic block).
#ifndef NCHARS
#define NCHARS 28
#endif
#ifndef ROWS
#define ROWS 6
#endif
#ifndef ZERO
#define ZERO 0
#endif

float seg(vec2 p, vec2 a, vec2 b) {
  vec2 pa = p - a, ba = b - a;
  float h = clamp(dot(pa, ba) / dot(ba, ba), 0.0, 1.0);
  return length(pa - ba * h);
}

// A 2x3 cell font: corners a..f (top-left, top-right, mid-left, mid-right, bottom-left,
// bottom-right) plus centre points.
#define TL vec2(0.0, 1.0)
#define TR vec2(0.6, 1.0)
#define ML vec2(0.0, 0.5)
#define MR vec2(0.6, 0.5)
#define BL vec2(0.0, 0.0)
#define BR vec2(0.6, 0.0)
#define TC vec2(0.3, 1.0)
#define BC vec2(0.3, 0.0)
#define MC vec2(0.3, 0.5)
#define S(a, b) d = min(d, seg(p, a, b))

float glyph(int c, vec2 p) {
  float d = 1e3;
  switch (c) {
    case 0: S(TL, TR); S(TR, BR); S(BR, BL); S(BL, TL); S(BL, TR); break;
    case 1: S(TC, BC); S(TC, vec2(0.1, 0.8)); S(BL, BR); break;
    case 2: S(TL, TR); S(TR, MR); S(MR, ML); S(ML, BL); S(BL, BR); break;
    case 3: S(TL, TR); S(TR, BR); S(BR, BL); S(ML, MR); break;
    case 4: S(TL, ML); S(ML, MR); S(TR, BR); break;
    case 5: S(TR, TL); S(TL, ML); S(ML, MR); S(MR, BR); S(BR, BL); break;
    case 6: S(TR, TL); S(TL, BL); S(BL, BR); S(BR, MR); S(MR, ML); break;
    case 7: S(TL, TR); S(TR, BC); break;
    case 8: S(TL, TR); S(TR, BR); S(BR, BL); S(BL, TL); S(ML, MR); break;
    case 9: S(MR, ML); S(ML, TL); S(TL, TR); S(TR, BR); S(BR, BL); break;
    case 10: S(BL, TC); S(TC, BR); S(vec2(0.15, 0.4), vec2(0.45, 0.4)); break;          // A
    case 11: S(TL, BL); S(TL, TR); S(TR, MR); S(ML, MR); S(MR, BR); S(BR, BL); break;   // B
    case 12: S(TR, TL); S(TL, BL); S(BL, BR); break;                                     // C
    case 13: S(TL, BL); S(TL, MR); S(MR, BL); break;                                     // D
    case 14: S(TR, TL); S(TL, BL); S(BL, BR); S(ML, MR); break;                          // E
    case 15: S(TR, TL); S(TL, BL); S(ML, MR); break;                                     // F
    case 16: S(TR, TL); S(TL, BL); S(BL, BR); S(BR, MR); S(MR, MC); break;               // G
    case 17: S(TL, BL); S(TR, BR); S(ML, MR); break;                                     // H
    case 18: S(TC, BC); S(TL, TR); S(BL, BR); break;                                     // I
    case 19: S(TR, BR); S(BR, BL); S(BL, ML); break;                                     // J
    case 20: S(TL, BL); S(ML, TR); S(ML, BR); break;                                     // K
    case 21: S(TL, BL); S(BL, BR); break;                                                // L
    case 22: S(BL, TL); S(TL, MC); S(MC, TR); S(TR, BR); break;                          // M
    case 23: S(BL, TL); S(TL, BR); S(BR, TR); break;                                     // N
    case 24: S(TL, TR); S(TR, BR); S(BR, BL); S(BL, TL); break;                          // O
    case 25: S(BL, TL); S(TL, TR); S(TR, MR); S(MR, ML); break;                          // P
    case 26: S(TL, TR); S(TR, BR); S(BR, BL); S(BL, TL); S(MC, BR); break;               // Q
    case 27: S(BL, TL); S(TL, TR); S(TR, MR); S(MR, ML); S(MC, BR); break;               // R
    case 28: S(TR, TL); S(TL, ML); S(ML, MR); S(MR, BR); S(BR, BL); break;               // S
    case 29: S(TL, TR); S(TC, BC); break;                                                // T
    case 30: S(TL, BL); S(BL, BR); S(BR, TR); break;                                     // U
    case 31: S(TL, BC); S(BC, TR); break;                                                // V
    case 32: S(TL, BL); S(BL, MC); S(MC, BR); S(BR, TR); break;                          // W
    case 33: S(TL, BR); S(TR, BL); break;                                                // X
    case 34: S(TL, MC); S(TR, MC); S(MC, BC); break;                                     // Y
    case 35: S(TL, TR); S(TR, BL); S(BL, BR); break;                                     // Z
    case 36: d = min(d, length(p - vec2(0.3, 0.75)) - 0.02); d = min(d, length(p - vec2(0.3, 0.25)) - 0.02); break;  // :
    case 37: d = min(d, length(p - vec2(0.3, 0.05)) - 0.02); break;                      // .
    case 38: S(ML, MR); break;                                                           // -
    default: break;                                                                      // space
  }
  return d;
}

int digit(float v, int place) { return int(mod(floor(v / pow(10.0, float(place))), 10.0)); }

void mainImage(out vec4 fragColor, in vec2 fragCoord) {
  float secs = iDate.w;
  int scroll[ROWS];  // per-row scroll position, in characters
  for (int r = ZERO; r < ROWS; r++) scroll[r] = int(iTime * (2.0 + float(r))) + 5 * r;

  vec2 uv = fragCoord / iResolution.y;
  float aspect = iResolution.x / iResolution.y;
  float scale = 0.9 * float(NCHARS) / aspect + 0.8;  // a line fills the width
  vec2 p = uv * scale - vec2(0.4, 0.4);
  float d = 1e3;
  for (int r = ZERO; r < ROWS; r++) {
    int line[NCHARS];
    for (int i = ZERO; i < NCHARS; i++) {
      int k = (i + scroll[r]) % 31;
      line[i] = k < 26 ? 10 + (k * 7 + r * 3) % 26 : 39;  // letters and spaces
    }
    if (r == ROWS - 1) {  // the top line: "HH:MM:SS F-nnnnn"
      line[0] = digit(secs / 3600.0, 1); line[1] = digit(secs / 3600.0, 0); line[2] = 36;
      line[3] = digit(mod(secs / 60.0, 60.0), 1); line[4] = digit(mod(secs / 60.0, 60.0), 0);
      line[5] = 36; line[6] = digit(mod(secs, 60.0), 1); line[7] = digit(mod(secs, 60.0), 0);
      line[8] = 39; line[9] = 15; line[10] = 38;
      for (int i = ZERO; i < 5; i++) line[11 + i] = digit(float(iFrame), 4 - i);
      for (int i = 16; i < NCHARS; i++) line[i] = 39;
    }
    vec2 q = p - vec2(0.0, 1.6 * float(r));
    for (int i = ZERO; i < NCHARS; i++) d = min(d, glyph(line[i], q - vec2(float(i) * 0.9, 0.0)));
  }
  float px = scale / iResolution.y;
  vec3 bg = mix(vec3(0.02, 0.05, 0.04), vec3(0.05, 0.12, 0.1), uv.y);
  vec3 col = mix(vec3(0.3, 1.0, 0.6), bg, smoothstep(0.06 - px, 0.06 + px, d));
  col += vec3(0.1, 0.4, 0.25) * exp(-12.0 * d);  // glow
  fragColor = vec4(col, 1.0);
}
