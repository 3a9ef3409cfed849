#!/usr/bin/env python3
"""The batch examples of docs/scale.md (docs/scale/), checked as far as a machine without a
cluster can (label ci, cli; nothing renders but `real`):

  check_scale.py examples TOYRUN SOURCE_DIR   the Indexed Job parses (PyYAML); its completions
      is the --shard-count of its toyrun line; the Slurm script's --array=0-(N-1) has N tasks;
      both use --shard auto, --index per shard, --resume, and a merge of the indexes; the
      variables they name are those --shard auto reads (runner/workers/src/ci_shard.cpp); a
      dry run of each file's own toyrun line (--list, under the variables each of its N tasks
      gets, over 60 generated shaders) selects every shader exactly once; docs/scale.md shows
      both files as they are.
  check_scale.py real TOYRUN SOURCE_DIR   (renders; label gl) the Slurm line on 12 shaders in
      3 tasks at 64x36, merged: 12 shaders once, 48 frames, exit 0.
"""
import collections
import json
import os
import re
import shlex
import subprocess
import sys
import tempfile

from ci_common import SHARD_VARS, check, failures


def run(argv, env, cwd):
    full = {k: v for k, v in os.environ.items() if k not in SHARD_VARS}
    full.update(env)
    p = subprocess.run(argv, env=full, cwd=cwd, capture_output=True, text=True, timeout=300)
    return p.returncode, p.stdout, p.stderr


def toyrun_argv(line, toyrun, subst):
    for k, v in subst.items():
        line = line.replace(k, v)
    argv = shlex.split(line)
    i = next(i for i, a in enumerate(argv) if a == "toyrun")
    return [toyrun] + argv[i + 1:]


def vars_named(text):
    return set(re.findall(r"\$\{?((?:CI_NODE|JOB_COMPLETION|SLURM_ARRAY)_[A-Z_]+)", text))


def make_shaders(source_dir, folder, n):
    subprocess.run([sys.executable, os.path.join(source_dir, "scripts/measure/gen-batch-shaders.py"),
                    os.path.join(folder, "shaders"), str(n)], check=True, capture_output=True)
    names = sorted(os.listdir(os.path.join(folder, "shaders")))
    with open(os.path.join(folder, "shaders.txt"), "w") as f:
        f.write("".join("shaders/%s\n" % n for n in names))
    return ["shaders/" + n for n in names]


def check_cover(name, shards, everything):
    count = collections.Counter(s for shard in shards for s in shard)
    check(not [s for s, c in count.items() if c > 1], "%s: a shader in two shards" % name)
    check(set(count) == set(everything), "%s: the shards select %d of %d shaders"
          % (name, len(count), len(everything)))
    check(all(shards), "%s: a shard selects nothing (%s)" % (name, [len(s) for s in shards]))
    print("%s: %d shards of %s shaders, each once" % (name, len(shards), [len(s) for s in shards]))


def common_checks(name, line, text, read):
    check(vars_named(text) <= read, "%s: names %s" % (name, vars_named(text) - read))
    for flag in ("--shard auto", "--index", "--resume", "--batch"):
        check(flag in line, "%s: the toyrun line has no %s: %s" % (name, flag, line))
    check("toyrun report merge" in text and "--index" in text.split("toyrun report merge")[1],
          "%s: no `toyrun report merge ... --index` of the shards' indexes" % name)


def kubernetes(toyrun, source_dir, read, tmp, everything):
    import yaml  # PyYAML (Debian python3-yaml)
    with open(os.path.join(source_dir, "docs/scale/kubernetes-indexed-job.yml")) as f:
        text = f.read()
    docs = list(yaml.safe_load_all(text))
    check(all(d["apiVersion"] == "batch/v1" and d["kind"] == "Job" for d in docs),
          "kubernetes: every document is a batch/v1 Job")
    job = next(d for d in docs if d["spec"].get("completionMode") == "Indexed")
    n = job["spec"]["completions"]
    script = job["spec"]["template"]["spec"]["containers"][0]["command"][-1]
    line = next(l.strip() for l in script.splitlines() if "toyrun render" in l)
    common_checks("kubernetes", line, text, read)
    m = re.search(r"--shard-count (\d+)", line)
    if check(m, "kubernetes: --shard auto needs --shard-count N: " + line):
        check(int(m.group(1)) == n, "kubernetes: --shard-count %s, completions %d"
              % (m.group(1), n))
    for d in docs:
        check(d["spec"]["template"]["spec"]["restartPolicy"] in ("Never", "OnFailure"),
              "kubernetes: a Job's restartPolicy must be Never or OnFailure")
    subst = {"/data/": tmp + "/", "/out/": tmp + "/out-k8s/"}
    shards = []
    for k in range(n):
        argv = toyrun_argv(line.replace("$JOB_COMPLETION_INDEX", str(k)), toyrun, subst)
        code, out, err = run(argv + ["--list"], {"JOB_COMPLETION_INDEX": str(k)}, tmp)
        check(code == 0, "kubernetes pod %d: exit %d: %s" % (k, code, err))
        shards.append(out.split())
    check_cover("kubernetes-indexed-job.yml", shards, everything)


def slurm_line_and_count(source_dir):
    with open(os.path.join(source_dir, "docs/scale/slurm-array.sh")) as f:
        text = f.read()
    m = re.search(r"^#SBATCH --array=0-(\d+)$", text, re.M)
    n = int(m.group(1)) + 1 if m else 0
    line = next(l for l in text.splitlines() if l.startswith("toyrun render"))
    return text, line, n


def slurm(toyrun, source_dir, read, tmp, everything):
    text, line, n = slurm_line_and_count(source_dir)
    check(n > 1, "slurm: no #SBATCH --array=0-M line")
    common_checks("slurm", line, text, read)
    check("--shard-count" not in line, "slurm: SLURM_ARRAY_TASK_COUNT is the count: " + line)
    shards = []
    for k in range(n):
        env = {"SLURM_ARRAY_TASK_ID": str(k), "SLURM_ARRAY_TASK_COUNT": str(n),
               "SLURM_ARRAY_TASK_MIN": "0", "SLURM_ARRAY_TASK_MAX": str(n - 1)}
        argv = toyrun_argv(line.replace("$SLURM_ARRAY_TASK_ID", str(k)), toyrun, {})
        code, out, err = run(argv + ["--list"], env, tmp)
        check(code == 0, "slurm task %d: exit %d: %s" % (k, code, err))
        shards.append(out.split())
    check_cover("slurm-array.sh", shards, everything)


def examples(toyrun, source_dir):
    with open(os.path.join(source_dir, "runner/workers/src/ci_shard.cpp")) as f:
        read = set(re.findall(r'"((?:CI_NODE|JOB_COMPLETION|SLURM_ARRAY)_[A-Z_]+)"', f.read()))
    check(set(SHARD_VARS) == read, "ci_shard.cpp reads %s" % sorted(read))
    with tempfile.TemporaryDirectory() as tmp:
        everything = make_shaders(source_dir, tmp, 60)
        kubernetes(toyrun, source_dir, read, tmp, everything)
        slurm(toyrun, source_dir, read, tmp, everything)
    with open(os.path.join(source_dir, "docs/scale.md")) as f:
        page = f.read()
    for name in ("kubernetes-indexed-job.yml", "slurm-array.sh"):
        with open(os.path.join(source_dir, "docs/scale", name)) as f:
            check(f.read() in page, "docs/scale.md does not show docs/scale/%s as it is" % name)


def real(toyrun, source_dir):
    _, line, _ = slurm_line_and_count(source_dir)
    line = re.sub(r"--size \S+", "--size 64x36", line)
    n = 3
    with tempfile.TemporaryDirectory() as tmp:
        everything = make_shaders(source_dir, tmp, 12)
        indexes = []
        for k in range(n):
            env = {"SLURM_ARRAY_TASK_ID": str(k), "SLURM_ARRAY_TASK_COUNT": str(n)}
            argv = toyrun_argv(line.replace("$SLURM_ARRAY_TASK_ID", str(k)), toyrun, {})
            code, _, err = run(argv, env, tmp)
            check(code == 0, "task %d: exit %d: %s" % (k, code, err[-2000:]))
            indexes.append("out/index-%d.jsonl" % k)
        code, _, err = run([toyrun, "report", "merge"] + indexes + ["--index", "out/index.jsonl"],
                           {}, tmp)
        check(code == 0, "merge: exit %d: %s" % (code, err))
        with open(os.path.join(tmp, "out/index.jsonl")) as f:
            records = [r for r in map(json.loads, f) if r["record"] == "shader"]
        check(sorted(r["shader"] for r in records) == everything,
              "merged: %d records for %d shaders" % (len(records), len(everything)))
        frames = [o for r in records for o in r["outputs"]]
        check(len(frames) == 4 * len(everything) and all(os.path.exists(os.path.join(tmp, o))
                                                         for o in frames),
              "merged: %d outputs, not 4 per shader" % len(frames))
        print("3 Slurm tasks of %d shaders merged: %s" % (len(everything), err.strip()))


def main():
    mode, toyrun, source_dir = sys.argv[1:4]
    {"examples": examples, "real": real}[mode](toyrun, source_dir)
    if failures:
        print("%d check(s) failed" % len(failures))
        sys.exit(1)
    print("ok")


if __name__ == "__main__":
    main()
