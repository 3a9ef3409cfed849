#!/usr/bin/env python3
"""Writes synthetic `toyrun test --shard K/N --json` reports of one suite, for the tests and the
timing of `toyrun report merge` (docs/ci.md). Each case entry has every field report_json writes
(three checks, metrics), so a file's size per case is that of a real report's; the cases are
split between the shards by FNV-1a of their names, as toyrun's case_hash does.

  scripts/measure/synth-shard-reports.py --cases 1000 --shards 4 --fail 3 --out DIR
    -> DIR/golden-1.json ... DIR/golden-4.json; every (1000/3)-th case fails.
"""
import argparse
import json
import os

MASK = (1 << 64) - 1


def fnv1a(text):
    h = 1469598103934665603
    for b in text.encode():
        h ^= b
        h = (h * 1099511628211) & MASK
    return h


def suite_id(names):
    return "%016x" % fnv1a("".join(n + "\n" for n in sorted(names)))


def case_entry(name, failing):
    value = 0.05 if failing else 0.001
    return {
        "name": name,
        "result": "fail" if failing else "pass",
        "manifest": "tests/golden/synthetic.golden.json",
        "golden": "golden/" + name.split("/")[0] + "/800x450/t0.png",
        "backend": "egl",
        "renderer": "llvmpipe (LLVM 15.0.6, 256 bits)",
        "time_ms": 41.5,
        "reused_render": False,
        "messages": ["rmse 0.05 > max 0.01 (rgb)"] if failing else [],
        "checks": [
            {"metric": "rmse", "channel": "rgb", "max": 0.01, "threshold": 0.01,
             "value": value, "ok": not failing, "budget_used": value / 0.01},
            {"metric": "max_abs", "channel": "rgb", "max": 0.1, "threshold": 0.1,
             "value": 0.02, "ok": True, "budget_used": 0.2},
            {"metric": "ssim", "channel": "luma", "min": 0.99, "threshold": 0.99,
             "value": 0.999, "ok": True, "budget_used": 0.1},
        ],
        "artifacts": ["artifacts/golden/" + name + "/actual.png"] if failing else [],
        "compile_ms": 12.25,
        "draw_ms": 20.5,
        "simulate_ms": 0,
        "frames_simulated": 0,
        "metrics": {"max_abs": 0.02, "rmse": value, "psnr": 60.1, "ssim": 0.999,
                    "fraction_over_1_255": 0.0001, "mean_diff": [0, 0, 0, 0],
                    "stddev_diff": [0.001, 0.001, 0.001, 0], "worst_pixel": [10, 20]},
    }


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--cases", type=int, default=1000)
    ap.add_argument("--shards", type=int, default=4)
    ap.add_argument("--fail", type=int, default=0, help="how many cases fail")
    ap.add_argument("--out", required=True)
    a = ap.parse_args()
    names = ["scene%04d/800x450/t%d/egl" % (i // 2, i % 2) for i in range(a.cases)]
    failing = set(names[i * a.cases // a.fail] for i in range(a.fail)) if a.fail else set()
    sid = suite_id(names)
    os.makedirs(a.out, exist_ok=True)
    for k in range(1, a.shards + 1):
        cases = [case_entry(n, n in failing) for n in names if fnv1a(n) % a.shards == k - 1]
        nfail = sum(c["result"] == "fail" for c in cases)
        report = {
            "toyrun_version": "0.1.0",
            "exit_code": 1 if nfail else 0,
            "summary": {"cases": len(cases), "passed": len(cases) - nfail, "failed": nfail,
                        "errors": 0, "updated": 0, "wall_ms": 1000.0 * k},
            "manifest_errors": [],
            "devices": {"egl": {"backend": "egl", "vendor": "Mesa",
                                "renderer": "llvmpipe (LLVM 15.0.6, 256 bits)",
                                "version": "OpenGL ES 3.2 Mesa 22.3.6"}},
            "cases": cases,
            "shard": {"index": k, "count": a.shards, "suite_cases": len(names), "suite_id": sid},
        }
        with open(os.path.join(a.out, "golden-%d.json" % k), "w") as f:
            json.dump(report, f, indent=2)
            f.write("\n")


if __name__ == "__main__":
    main()
