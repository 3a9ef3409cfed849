#!/usr/bin/env python3
"""Times `toyrun report merge` on synthetic shard reports (scripts/measure/synth-shard-reports.py, every
field of a real case entry; 3 cases fail) for docs/ci.md:

  scripts/measure/merge-bench.py [--toyrun build/bin/toyrun] [--cases 1000] [--shards 4] [--runs 20]

Prints the inputs' size and the min / median / max of the wall time and of the CPU time
(user + system, from wait4) of RUNS merges writing --json and --junit, and the same for
`toyrun --version` (the process start that every merge pays).
"""
import argparse
import glob
import os
import subprocess
import sys
import tempfile
import time


def measure(argv, runs, want):
    wall, cpu = [], []
    for _ in range(runs):
        t = time.perf_counter()
        p = subprocess.Popen(argv, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        _, status, usage = os.wait4(p.pid, 0)
        wall.append((time.perf_counter() - t) * 1e3)
        cpu.append((usage.ru_utime + usage.ru_stime) * 1e3)
        code = os.waitstatus_to_exitcode(status)
        if code != want:
            sys.exit("merge-bench: %s: exit %d, expected %d" % (argv[1], code, want))
    wall.sort()
    cpu.sort()
    mid = len(wall) // 2
    return "wall min %.1f / median %.1f / max %.1f ms, CPU min %.1f / median %.1f / max %.1f ms" % (
        wall[0], wall[mid], wall[-1], cpu[0], cpu[mid], cpu[-1])


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--toyrun", default="build/bin/toyrun")
    ap.add_argument("--cases", type=int, default=1000)
    ap.add_argument("--shards", type=int, default=4)
    ap.add_argument("--runs", type=int, default=20)
    a = ap.parse_args()
    here = os.path.dirname(os.path.abspath(__file__))
    with tempfile.TemporaryDirectory() as d:
        subprocess.run([sys.executable, os.path.join(here, "synth-shard-reports.py"), "--cases",
                        str(a.cases), "--shards", str(a.shards), "--fail", "3", "--out", d],
                       check=True)
        files = sorted(glob.glob(os.path.join(d, "golden-*.json")))
        size = sum(os.path.getsize(f) for f in files)
        out = [os.path.join(d, "merged.json"), os.path.join(d, "merged.xml")]
        merge = [a.toyrun, "report", "merge"] + files + ["--json", out[0], "--junit", out[1], "-q"]
        print("merge of %d cases in %d shards (%d bytes of JSON), %d runs: %s" %
              (a.cases, a.shards, size, a.runs, measure(merge, a.runs, 1)))
        print("  merged JSON %d bytes, JUnit %d bytes" % tuple(os.path.getsize(f) for f in out))
        print("toyrun --version, %d runs: %s" % (a.runs, measure([a.toyrun, "--version"], a.runs, 0)))


if __name__ == "__main__":
    main()
