#!/usr/bin/env python3
"""Writes N small, distinct mainImage shaders (SDF scenes, noise, iterated loops) into a folder,
deterministically (a fixed seed): the input of scripts/measure/batch-bench.sh.

usage: scripts/measure/gen-batch-shaders.py OUT_DIR [N]   (N defaults to 300)
"""
import os
import random
import sys

SDF_PRIMS = [
    "length(p) - {r}",
    "sdBox(p, vec3({a}, {b}, {c}))",
    "sdTorus(p, vec2({r}, {s}))",
    "max(length(p.xz) - {s}, abs(p.y) - {a})",
]

SDF_LIB = """float sdBox(vec3 p, vec3 b) { vec3 q = abs(p) - b; return length(max(q, 0.0)) + min(max(q.x, max(q.y, q.z)), 0.0); }
float sdTorus(vec3 p, vec2 t) { vec2 q = vec2(length(p.xz) - t.x, p.y); return length(q) - t.y; }
float smin(float a, float b, float k) { float h = clamp(0.5 + 0.5 * (b - a) / k, 0.0, 1.0); return mix(b, a, h) - k * h * (1.0 - h); }
"""


def num(rng, lo, hi):
    return "%.3f" % rng.uniform(lo, hi)


def sdf_shader(rng, i):
    prims = []
    for k in range(rng.randint(1, 3)):
        tmpl = rng.choice(SDF_PRIMS)
        off = "vec3(%s, %s, %s)" % (num(rng, -1, 1), num(rng, -0.5, 0.5), num(rng, -1, 1))
        body = tmpl.format(r=num(rng, 0.3, 0.9), s=num(rng, 0.1, 0.4), a=num(rng, 0.2, 0.7),
                           b=num(rng, 0.2, 0.7), c=num(rng, 0.2, 0.7))
        prims.append("  { vec3 p = q - %s; d = smin(d, %s, %s); }" % (off, body, num(rng, 0.05, 0.4)))
    rep = ""
    if rng.random() < 0.4:
        rep = "  q.xz = mod(q.xz + %s, %s) - 0.5 * %s;\n" % ((num(rng, 1.5, 3.0),) * 3)
    steps = rng.choice([32, 48, 64, 96])
    return SDF_LIB + """// scene %d
float map(vec3 q) {
  float d = q.y + %s;
%s%s
  return d;
}
vec3 normal(vec3 p) {
  vec2 e = vec2(1e-3, 0.0);
  return normalize(vec3(map(p + e.xyy) - map(p - e.xyy), map(p + e.yxy) - map(p - e.yxy), map(p + e.yyx) - map(p - e.yyx)));
}
void mainImage(out vec4 fragColor, in vec2 fragCoord) {
  vec2 uv = (2.0 * fragCoord - iResolution.xy) / iResolution.y;
  vec3 ro = vec3(%s, %s, 4.0), rd = normalize(vec3(uv, -1.6));
  float t = 0.0;
  for (int i = 0; i < %d; i++) { float d = map(ro + t * rd); if (d < 1e-3 || t > 20.0) break; t += d; }
  vec3 col = vec3(%s, %s, %s) * (1.0 - 0.1 * uv.y);
  if (t < 20.0) {
    vec3 p = ro + t * rd, n = normal(p);
    float dif = clamp(dot(n, normalize(vec3(0.6, 0.8, 0.4))), 0.0, 1.0);
    col = vec3(%s, %s, %s) * (0.15 + 0.85 * dif);
  }
  fragColor = vec4(pow(col, vec3(0.4545)), 1.0);
}
""" % (i, num(rng, 0.8, 1.2), rep, "\n".join(prims), num(rng, -1, 1), num(rng, 0.5, 1.5), steps,
       num(rng, 0.3, 0.7), num(rng, 0.4, 0.8), num(rng, 0.6, 1.0),
       num(rng, 0.4, 1.0), num(rng, 0.3, 1.0), num(rng, 0.2, 1.0))


def noise_shader(rng, i):
    octaves = rng.randint(2, 7)
    return """// noise %d
float hash(vec2 p) { p = fract(p * vec2(%s, %s)); p += dot(p, p + %s); return fract(p.x * p.y); }
float vnoise(vec2 p) {
  vec2 i = floor(p), f = fract(p);
  vec2 u = f * f * (3.0 - 2.0 * f);
  return mix(mix(hash(i), hash(i + vec2(1, 0)), u.x), mix(hash(i + vec2(0, 1)), hash(i + vec2(1, 1)), u.x), u.y);
}
float fbm(vec2 p) {
  float v = 0.0, a = 0.5;
  for (int i = 0; i < %d; i++) { v += a * vnoise(p); p = mat2(1.6, 1.2, -1.2, 1.6) * p; a *= %s; }
  return v;
}
void mainImage(out vec4 fragColor, in vec2 fragCoord) {
  vec2 uv = fragCoord / iResolution.y * %s;
  float n = fbm(uv + fbm(uv + %s));
  fragColor = vec4(mix(vec3(%s, %s, %s), vec3(%s, %s, %s), n), 1.0);
}
""" % (i, num(rng, 100, 400), num(rng, 100, 400), num(rng, 10, 40), octaves, num(rng, 0.4, 0.6),
       num(rng, 2, 8), num(rng, 0, 5), num(rng, 0, 0.3), num(rng, 0, 0.3), num(rng, 0.2, 0.5),
       num(rng, 0.7, 1), num(rng, 0.5, 1), num(rng, 0.3, 0.8))


def loop_shader(rng, i):
    iters = rng.choice([16, 32, 48, 64, 100])
    kind = rng.randint(0, 1)
    if kind == 0:  # a Julia set
        body = """  vec2 z = (2.0 * fragCoord - iResolution.xy) / iResolution.y * %s;
  vec2 c = vec2(%s, %s);
  float k = 0.0;
  for (int i = 0; i < %d; i++) { z = vec2(z.x * z.x - z.y * z.y, 2.0 * z.x * z.y) + c; if (dot(z, z) > 4.0) break; k += 1.0; }
  float v = k / %d.0;""" % (num(rng, 1.2, 1.8), num(rng, -0.8, 0.4), num(rng, -0.7, 0.7), iters, iters)
    else:  # an iterated fold (kaleidoscope)
        body = """  vec2 p = (2.0 * fragCoord - iResolution.xy) / iResolution.y;
  float v = 0.0;
  for (int i = 0; i < %d; i++) { p = abs(p) / dot(p, p) - vec2(%s, %s); v += exp(-%s * length(p)); }
  v = clamp(v / %d.0 * %s, 0.0, 1.0);""" % (iters, num(rng, 0.5, 1.0), num(rng, 0.3, 0.9),
                                            num(rng, 1, 6), iters, num(rng, 2, 8))
    return """// loop %d
void mainImage(out vec4 fragColor, in vec2 fragCoord) {
%s
  fragColor = vec4(0.5 + 0.5 * cos(6.2832 * (v + vec3(%s, %s, %s))), 1.0);
}
""" % (i, body, num(rng, 0, 1), num(rng, 0, 1), num(rng, 0, 1))


def main():
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    out = sys.argv[1]
    n = int(sys.argv[2]) if len(sys.argv) > 2 else 300
    os.makedirs(out, exist_ok=True)
    rng = random.Random(9)
    makers = [("sdf", sdf_shader), ("noise", noise_shader), ("loop", loop_shader)]
    for i in range(n):
        prefix, make = makers[i % 3]
        with open(os.path.join(out, "%s_%03d.glsl" % (prefix, i)), "w") as f:
            f.write(make(rng, i))


if __name__ == "__main__":
    main()
