#!/usr/bin/env python3
"""Times `toyrun report html` on a synthetic report: N cases, F of them failed with an actual,
golden and heatmap PNG each (WxH, noisy pixels so that they do not compress to nothing).

  scripts/measure/review-bench.py build/bin/toyrun [--cases 1000] [--failures 100] [--size 800x450]
                          [--png golden/envmap/800x450/t0.png] [--repeat 5]
                          [--work /tmp/toyrun-review-bench]

Prints the median and the range of the wall time of the whole command (process start
included; `toyrun --version` is timed as the floor), the page's size and the image bytes.
"""
import argparse
import json
import os
import random
import shutil
import statistics
import struct
import subprocess
import time
import zlib


def png(width, height, seed):
    rng = random.Random(seed)
    row = bytes(rng.getrandbits(8) for _ in range(width * 4))
    raw = b"".join(b"\x00" + row[y % 7:] + row[:y % 7] for y in range(height))

    def chunk(kind, data):
        body = kind + data
        return struct.pack(">I", len(data)) + body + struct.pack(">I", zlib.crc32(body))

    ihdr = struct.pack(">IIBBBBB", width, height, 8, 6, 0, 0, 0)
    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", ihdr) + chunk(b"IDAT", zlib.compress(raw, 6)) +
            chunk(b"IEND", b""))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("toyrun")
    ap.add_argument("--cases", type=int, default=1000)
    ap.add_argument("--failures", type=int, default=100)
    ap.add_argument("--size", default="800x450")
    ap.add_argument("--repeat", type=int, default=5)
    ap.add_argument("--work", default="/tmp/toyrun-review-bench")
    ap.add_argument("--png", help="use this PNG for every image instead of synthetic ones "
                    "(e.g. golden/envmap/800x450/t0.png)")
    a = ap.parse_args()
    w, h = (int(v) for v in a.size.split("x"))
    shutil.rmtree(a.work, ignore_errors=True)
    os.makedirs(a.work)
    if a.png:
        with open(a.png, "rb") as f:
            images = [f.read()] * 3
        w, h = struct.unpack(">II", images[0][16:24])
    else:
        images = [png(w, h, s) for s in range(3)]  # shared bytes, one file per case and kind
    cases = []
    step = max(1, a.cases // max(1, a.failures))  # every step-th case fails
    for i in range(a.cases):
        name = f"entry{i // 10}/{w}x{h}/t{i % 10}/egl"
        c = {"name": name, "result": "pass", "manifest": "tests/golden/m.golden.json",
             "time_ms": 20 + i % 7, "messages": [], "artifacts": [],
             "checks": [{"metric": "rmse", "channel": "all", "max": 0.01, "threshold": 0.0039,
                         "value": 0.001, "ok": True, "budget_used": 0.1},
                        {"metric": "ssim", "channel": "all", "min": 0.99, "threshold": 0.0039,
                         "value": 0.999, "ok": True, "budget_used": 0.1}]}
        if a.failures > 0 and i % step == 0 and i // step < a.failures:
            c["result"] = "fail"
            c["messages"] = ["rmse 0.019 > max 0.01"]
            c["checks"][0].update(value=0.019, ok=False, budget_used=1.9)
            d = os.path.join(a.work, "artifacts", name)
            os.makedirs(d)
            rel = {}
            for kind, data in zip(("actual", "golden", "diff"), images):
                with open(os.path.join(d, kind + ".png"), "wb") as f:
                    f.write(data)
                rel[kind] = f"artifacts/{name}/{kind}.png"
            c["artifacts_relative"] = rel
            c["update_command"] = f"toyrun test tests/golden/m.golden.json --update --case {name}"
        cases.append(c)
    report = os.path.join(a.work, "report.json")
    with open(report, "w") as f:
        json.dump({"toyrun_version": "bench", "summary": {"wall_ms": 0}, "cases": cases}, f)

    def timed(cmd):
        t0 = time.perf_counter()
        subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        return time.perf_counter() - t0

    floor = statistics.median(timed([a.toyrun, "--version"]) for _ in range(a.repeat))
    out = os.path.join(a.work, "html")
    times = []
    for _ in range(a.repeat):
        shutil.rmtree(out, ignore_errors=True)
        times.append(timed([a.toyrun, "report", "html", report, "-o", out]))
    failed = sum(1 for c in cases if c["result"] == "fail")
    size = os.path.getsize(os.path.join(out, "index.html"))
    img = sum(os.path.getsize(os.path.join(dp, f)) for dp, _, fs in os.walk(os.path.join(out, "img"))
              for f in fs)
    print(f"{a.cases} cases ({failed} failed, 3 PNGs of {w}x{h} each, {len(images[0])} bytes "
          f"per PNG): median {statistics.median(times) * 1000:.0f} ms "
          f"(min {min(times) * 1000:.0f}, max {max(times) * 1000:.0f}; {a.repeat} runs); "
          f"toyrun --version {floor * 1000:.0f} ms; index.html {size / 1024:.0f} KiB, "
          f"img/ {img / 1024 / 1024:.1f} MiB")


if __name__ == "__main__":
    main()
