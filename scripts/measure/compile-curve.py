#!/usr/bin/env python3
"""Time against time: total = compile + N x frame, from the measurement CSVs of
scripts/measure/compile-measure.sh (compile: user CPU s of a 32x32 render minus the 0.15 s a trivial
shader costs; single-threaded, so about the wall time on an idle machine) and
scripts/measure/frame-cost.sh (frame: bench's median wall ms at 800x450). Prints a markdown table and
the break-even frame counts, and writes an SVG plot (log-log).

Usage: scripts/measure/compile-curve.py COMPILE.csv[,COMPILE.csv...] FRAME.csv[,FRAME.csv...] OUT.svg
"""
import csv
import math
import statistics
import sys

BASELINE_S = 0.15
NS = [1, 10, 100, 1000]
# (label, shader in the compile CSVs, compile config, shader in the frame CSVs, frame config)
# the rewritten (nounroll) files have the same base name: their rows are the second ones.
SERIES = {
    "stratified_volume": [
        ("full (Mesa default)", "default", False),
        ("fast (GALLIVM_PERF=nopt)", "nopt", False),
        ("nounroll (source rewrite)", "default", True),
        ("nounroll + nopt", "nopt", True),
    ],
    "polygon_table": [
        ("full (Mesa default)", "default", False),
        ("fast (GALLIVM_PERF=nopt)", "nopt", False),
        ("nounroll (source rewrite)", "default", True),
        ("nounroll + nopt", "nopt", True),
    ],
    "soft_shadow": [
        ("full (Mesa default)", "default", False),
        ("fast (GALLIVM_PERF=nopt)", "nopt", False),
        ("-regalloc=fast", "rafast", False),
    ],
}


def read(paths):
    rows = []
    for p in paths.split(","):
        with open(p) as f:
            rows += list(csv.DictReader(f))
    return rows


def compile_s(rows, shader, config, rewritten):
    # rows of the rewritten files come from out/compile-32c.csv's first block; tell them apart
    # by the order: for each (shader, config) the file lists nounroll first in compile-32c
    vals = [float(r["user_s"]) - BASELINE_S for r in rows
            if r["shader"] == shader and r["config"] == config and r.get("_rewritten") == rewritten]
    return statistics.mean(vals) if vals else None


def frame_s(rows, shader, config, rewritten):
    vals = [float(r["median_ms"]) / 1000 for r in rows
            if r["shader"] == shader and r["config"] == config and r.get("_rewritten") == rewritten
            and r["size"] == "800x450" and r["median_ms"]]
    return min(vals) if vals else None  # the least loaded round


def mark_rewritten(rows, nounroll_shaders):
    """The CSVs do not say which rows are the rewritten files (same base names): the scripts
    ran them in known order. compile-32c.csv: the first row of a (shader, config) pair is the
    rewritten file; frame-800h.csv: the second."""
    seen = {}
    for r in rows:
        key = (r["_file"], r["shader"], r["config"], r.get("size"))
        n = seen.get(key, 0)
        seen[key] = n + 1
        rewritten = False
        if r["_file"].endswith(("compile-32c.csv", "compile-32x32-b.csv")) and r["shader"] in nounroll_shaders:
            rewritten = n == 0
        if r["_file"].endswith(("frame-800h.csv", "frame-heavy-800x450.csv")):
            rewritten = n == 1
        r["_rewritten"] = rewritten


def main():
    compile_paths, frame_paths, svg_path = sys.argv[1:4]
    crows, frows = [], []
    for p in compile_paths.split(","):
        for r in read(p):
            r["_file"] = p
            crows.append(r)
    for p in frame_paths.split(","):
        for r in read(p):
            r["_file"] = p
            frows.append(r)
    heavy = {"aa_marcher", "polygon_table", "gaussian_fbm", "stratified_volume", "hud_glyphs",
             "soft_shadow"}
    mark_rewritten(crows, heavy)
    mark_rewritten(frows, heavy)
    curves = {}
    for shader, series in SERIES.items():
        print(f"\n**{shader}** (800x450)\n")
        print("| mode | compile s | frame s | " + " | ".join(f"N={n}" for n in NS) + " |")
        print("|---|---|---|" + "---|" * len(NS))
        pts = []
        for label, config, rewritten in series:
            c = compile_s(crows, shader, config, rewritten)
            fr = frame_s(frows, shader, config, rewritten)
            if c is None or fr is None:
                print(f"| {label} | {c} | {fr} | (missing) |")
                continue
            c = max(c, 0.01)
            tot = [c + n * fr for n in NS]
            print(f"| {label} | {c:.2f} | {fr:.3f} | " + " | ".join(f"{t:.1f}" for t in tot) + " |")
            pts.append((label, c, fr))
        best = []
        for n in NS:
            b = min(pts, key=lambda p: p[1] + n * p[2])
            best.append(b[0].split(" (")[0])
        print("| **cheapest** | | | " + " | ".join(best) + " |")
        for i in range(len(pts)):
            for j in range(i + 1, len(pts)):
                a, b = pts[i], pts[j]
                if (a[1] - b[1]) * (b[2] - a[2]) > 0 and (a[1] - b[1]) / (b[2] - a[2]) >= 1:
                    n = (a[1] - b[1]) / (b[2] - a[2])
                    print(f"\nbreak-even {a[0].split(' (')[0]} vs {b[0].split(' (')[0]}: N = {n:.1f}")
        curves[shader] = pts
    write_svg(svg_path, curves)


def write_svg(path, curves):
    W, H, M = 900, 330, 50
    panels = list(curves.items())
    pw = (W - M) / len(panels)
    colours = ["#1f77b4", "#d62728", "#2ca02c", "#9467bd"]
    out = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{W}" height="{H}" '
           f'font-family="sans-serif" font-size="11">',
           f'<rect width="{W}" height="{H}" fill="white"/>']
    nmin, nmax, tmin, tmax = 1, 1000, 0.05, 10000
    for k, (shader, pts) in enumerate(panels):
        x0 = M + k * pw + 10
        w = pw - 30
        y0, h = 30, H - 100
        X = lambda n: x0 + w * (math.log10(n) - math.log10(nmin)) / (math.log10(nmax) - math.log10(nmin))
        Y = lambda t: y0 + h - h * (math.log10(max(t, tmin)) - math.log10(tmin)) / (math.log10(tmax) - math.log10(tmin))
        out.append(f'<rect x="{x0}" y="{y0}" width="{w}" height="{h}" fill="none" stroke="#888"/>')
        out.append(f'<text x="{x0 + w / 2}" y="{y0 - 10}" text-anchor="middle" font-weight="bold">{shader}</text>')
        for n in [1, 10, 100, 1000]:
            out.append(f'<line x1="{X(n)}" y1="{y0}" x2="{X(n)}" y2="{y0 + h}" stroke="#eee"/>')
            out.append(f'<text x="{X(n)}" y="{y0 + h + 14}" text-anchor="middle">{n}</text>')
        for t in [0.1, 1, 10, 100, 1000, 10000]:
            out.append(f'<line x1="{x0}" y1="{Y(t)}" x2="{x0 + w}" y2="{Y(t)}" stroke="#eee"/>')
            if k == 0:
                out.append(f'<text x="{x0 - 4}" y="{Y(t) + 4}" text-anchor="end">{t:g}</text>')
        out.append(f'<text x="{x0 + w / 2}" y="{y0 + h + 30}" text-anchor="middle">frames N</text>')
        for i, (label, c, fr) in enumerate(pts):
            ns = [10 ** (j / 20) for j in range(0, 61)]
            d = " ".join(f"{'M' if j == 0 else 'L'}{X(n):.1f},{Y(c + n * fr):.1f}" for j, n in enumerate(ns))
            out.append(f'<path d="{d}" fill="none" stroke="{colours[i]}" stroke-width="2"/>')
            if k == 0 or len(pts) != 4:
                pass
    out.append(f'<text x="12" y="{30 + (H - 100) / 2}" transform="rotate(-90 12 {30 + (H - 100) / 2})" '
               f'text-anchor="middle">total s = compile + N x frame</text>')
    labels = [l for l, _, _ in max(curves.values(), key=len)] + ["-regalloc=fast (soft_shadow only)"]
    for i, label in enumerate(labels[:4]):
        out.append(f'<rect x="{M + 10 + i * 210}" y="{H - 22}" width="14" height="4" fill="{colours[i]}"/>')
        out.append(f'<text x="{M + 28 + i * 210}" y="{H - 17}">{label}</text>')
    out.append(f'<text x="{M + 10}" y="{H - 5}" fill="#555">soft_shadow: red = nopt, green = -regalloc=fast. Measured under load (see docs/compile-time.md).</text>')
    out.append("</svg>")
    with open(path, "w") as f:
        f.write("\n".join(out))


main()
