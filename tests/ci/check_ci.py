#!/usr/bin/env python3
"""The CI examples of docs/ci.md, checked as far as this machine can (labels ci, cli; no GL):

  check_ci.py yaml  TOYRUN SOURCE_DIR   each docs/ci/*.yml parses; the shard count of each
      (GitHub's matrix, GitLab's parallel:, the Indexed Job's completions) is the N its toyrun
      command uses; the merge job runs after the shards whatever they exit with; the CI
      variables it names are those --shard auto reads (runner/workers/src/ci_shard.cpp); and a
      dry run: the YAML's own `toyrun test` line, run with --list under the variables that CI
      sets for each of its N jobs, selects every case of the suite exactly once.
  check_ci.py auto  TOYRUN SOURCE_DIR   the same dry run for N=3 with each CI's variables alone
      (GitLab, Kubernetes with --shard-count, Slurm with a 1-based array).
  check_ci.py merge TOYRUN SOURCE_DIR   `toyrun report merge` on synthetic shard reports
      (scripts/measure/synth-shard-reports.py): the merged JSON and JUnit hold every case once, the
      failures, and the exit code; a missing shard is named and fails the merge.
  check_ci.py real  TOYRUN SOURCE_DIR   (renders; label gl) tests/golden/semantics.golden.json in
      3 shards with GitLab's variables, merged: every case once, all passing, exit 0.
"""
import collections
import importlib.util
import json
import os
import re
import shlex
import subprocess
import sys
import tempfile
import xml.etree.ElementTree as ET

from ci_common import SHARD_VARS, check, failures


def clean_env(extra):
    env = {k: v for k, v in os.environ.items() if k not in SHARD_VARS}
    env.update(extra)
    return env


def run(argv, env, cwd):
    p = subprocess.run(argv, env=env, cwd=cwd, capture_output=True, text=True, timeout=120)
    return p.returncode, p.stdout, p.stderr


def listed(toyrun, args, env, cwd):
    code, out, err = run([toyrun] + args + ["--list"], clean_env(env), cwd)
    check(code == 0, "%s --list (env %s): exit %d: %s" % (" ".join(args), env, code, err))
    return [l for l in out.splitlines() if l]


def check_cover(name, shards, everything):
    """shards: the case lists of the N jobs; each case of `everything` in exactly one."""
    count = collections.Counter(c for s in shards for c in s)
    twice = [c for c, n in count.items() if n > 1]
    check(not twice, "%s: cases in two shards: %s" % (name, twice[:5]))
    check(set(count) == set(everything),
          "%s: the shards select %d of the suite's %d cases" % (name, len(count), len(everything)))
    check(all(shards), "%s: a shard selects nothing (%s)" % (name, [len(s) for s in shards]))
    print("%s: %d shards of %s cases, each case once" % (name, len(shards),
                                                         [len(s) for s in shards]))


def vars_read_by_toyrun(source_dir):
    with open(os.path.join(source_dir, "runner/workers/src/ci_shard.cpp")) as f:
        text = f.read()
    return set(re.findall(r'"((?:CI_NODE|JOB_COMPLETION|SLURM_ARRAY)_[A-Z_]+)"', text))


def vars_named(text):
    return set(re.findall(r"\$\{?((?:CI_NODE|JOB_COMPLETION|SLURM_ARRAY)_[A-Z_]+)", text))


def test_command(line, subst):
    """The argv of a YAML's `... toyrun test ...` line after the CI's substitution, program
    dropped; --list is added by the caller."""
    for k, v in subst.items():
        line = line.replace(k, v)
    argv = shlex.split(line)
    i = next(i for i, a in enumerate(argv) if a.endswith("toyrun"))
    return argv[i + 1:]


def lines_with(text, needle):
    return [l.strip().lstrip("- ").strip() for l in text.splitlines() if needle in l]


def yaml_checks(toyrun, source_dir):
    import yaml  # PyYAML (Debian python3-yaml); only this mode needs it
    ci_dir = os.path.join(source_dir, "docs/ci")
    read = vars_read_by_toyrun(source_dir)
    check(set(SHARD_VARS) == read, "ci_shard.cpp reads %s, this test knows %s" %
          (sorted(read), SHARD_VARS))
    everything = listed(toyrun, ["test"], {}, source_dir)
    check(len(everything) > 10, "the suite lists %d cases" % len(everything))

    # GitHub Actions: the matrix is the shard list; --shard ${{ matrix.shard }}/N.
    with open(os.path.join(ci_dir, "github-actions.yml")) as f:
        text = f.read()
    doc = yaml.safe_load(text)
    jobs = doc["jobs"]
    shard_job = next(n for n, j in jobs.items() if "matrix" in j.get("strategy", {}))
    shards = jobs[shard_job]["strategy"]["matrix"]["shard"]
    runs = [s["run"] for s in jobs[shard_job]["steps"] if "run" in s]
    line = next(r for r in runs if "toyrun test" in r)
    m = re.search(r"--shard \$\{\{ matrix\.shard \}\}/(\d+)", line)
    if check(m, "github: the test step passes --shard ${{ matrix.shard }}/N: " + line):
        n = int(m.group(1))
        check(shards == list(range(1, n + 1)), "github: matrix %s is not 1..%d" % (shards, n))
    check(jobs[shard_job]["strategy"].get("fail-fast") is False,
          "github: fail-fast must be false (a failing shard must not cancel the others)")
    uploads = [s for s in jobs[shard_job]["steps"] if "upload-artifact" in s.get("uses", "")]
    check(uploads and uploads[0].get("if") == "always()",
          "github: the shard's report is uploaded if: always()")
    merge_job = next(n for n, j in jobs.items()
                     if any("report merge" in s.get("run", "") for s in j["steps"]))
    check(jobs[merge_job].get("needs") == shard_job and jobs[merge_job].get("if") == "always()",
          "github: the merge job needs the shards and runs if: always()")
    cover = [listed(toyrun, test_command(line, {"${{ matrix.shard }}": str(k)}), {}, source_dir)
             for k in shards]
    check_cover("github-actions.yml", cover, everything)

    # GitLab: parallel: N sets CI_NODE_INDEX 1..N and CI_NODE_TOTAL=N.
    with open(os.path.join(ci_dir, "gitlab-ci.yml")) as f:
        text = f.read()
    doc = yaml.safe_load(text)
    check(vars_named(text) <= read, "gitlab: names %s" % (vars_named(text) - read))
    shard_job = next(n for n, j in doc.items() if isinstance(j, dict) and "parallel" in j)
    n = doc[shard_job]["parallel"]
    line = next(l for l in doc[shard_job]["script"] if "toyrun test" in l)
    check("--shard auto" in line and "--shard-count" not in line,
          "gitlab: the test line uses --shard auto (CI_NODE_TOTAL is the count): " + line)
    merge_job = next(n for n, j in doc.items()
                     if isinstance(j, dict) and any("report merge" in l for l in j.get("script", [])))
    check(shard_job in doc[merge_job].get("needs", []) and doc[merge_job].get("when") == "always",
          "gitlab: the merge job needs the shards and runs when: always")
    check(doc[shard_job]["artifacts"].get("when") == "always",
          "gitlab: the shards keep their reports as artifacts when: always")
    check(doc[merge_job]["artifacts"]["reports"]["junit"] in
          " ".join(l for l in doc[merge_job]["script"] if "report merge" in l),
          "gitlab: the merge writes the JUnit file the job reports")
    cover = [listed(toyrun, test_command(line, {"$CI_NODE_INDEX": str(k)}),
                    {"CI_NODE_INDEX": str(k), "CI_NODE_TOTAL": str(n)}, source_dir)
             for k in range(1, n + 1)]
    check_cover("gitlab-ci.yml", cover, everything)

    # Kubernetes: an Indexed Job of `completions` pods, JOB_COMPLETION_INDEX 0..N-1.
    with open(os.path.join(ci_dir, "kubernetes-job.yml")) as f:
        text = f.read()
    docs = list(yaml.safe_load_all(text))
    check(vars_named(text) <= read, "kubernetes: names %s" % (vars_named(text) - read))
    job = next(d for d in docs if d["spec"].get("completionMode") == "Indexed")
    check(all(d["apiVersion"] == "batch/v1" and d["kind"] == "Job" for d in docs),
          "kubernetes: every document is a batch/v1 Job")
    n = job["spec"]["completions"]
    check(job["spec"].get("parallelism", 1) <= n, "kubernetes: parallelism > completions")
    script = job["spec"]["template"]["spec"]["containers"][0]["command"][-1]
    line = lines_with(script, "toyrun test")[0]
    m = re.search(r"--shard auto --shard-count (\d+)", line)
    if check(m, "kubernetes: the test line uses --shard auto --shard-count N: " + line):
        check(int(m.group(1)) == n, "kubernetes: --shard-count %s, completions %d" % (m.group(1), n))
    merge = next(d for d in docs if d is not job)
    mscript = merge["spec"]["template"]["spec"]["containers"][0]["command"][-1]
    check("toyrun report merge" in mscript, "kubernetes: the second Job merges")
    for d in docs:
        check(d["spec"]["template"]["spec"]["restartPolicy"] in ("Never", "OnFailure"),
              "kubernetes: a Job's restartPolicy must be Never or OnFailure")
    cover = [listed(toyrun, test_command(line, {"$JOB_COMPLETION_INDEX": str(k)}),
                    {"JOB_COMPLETION_INDEX": str(k)}, source_dir) for k in range(n)]
    check_cover("kubernetes-job.yml", cover, everything)

    # docs/ci.md includes each file as it is (the page shows what this test checked).
    with open(os.path.join(source_dir, "docs/ci.md")) as f:
        page = f.read()
    for name in ("github-actions.yml", "gitlab-ci.yml", "kubernetes-job.yml"):
        with open(os.path.join(ci_dir, name)) as f:
            check(f.read() in page, "docs/ci.md does not show docs/ci/%s as it is" % name)


def auto_checks(toyrun, source_dir):
    everything = listed(toyrun, ["test"], {}, source_dir)
    per_ci = {
        "GitLab": [({"CI_NODE_INDEX": str(k), "CI_NODE_TOTAL": "3"}, []) for k in (1, 2, 3)],
        "Kubernetes": [({"JOB_COMPLETION_INDEX": str(k)}, ["--shard-count", "3"])
                       for k in (0, 1, 2)],
        "Slurm": [({"SLURM_ARRAY_TASK_ID": str(k), "SLURM_ARRAY_TASK_MIN": "1",
                    "SLURM_ARRAY_TASK_MAX": "3", "SLURM_ARRAY_TASK_COUNT": "3"}, [])
                  for k in (1, 2, 3)],
    }
    for ci, jobs in per_ci.items():
        cover = [listed(toyrun, ["test", "--shard", "auto"] + extra, env, source_dir)
                 for env, extra in jobs]
        check_cover("--shard auto, " + ci, cover, everything)
        # The same split as --shard K/3.
        for k, shard in enumerate(cover, 1):
            check(shard == listed(toyrun, ["test", "--shard", "%d/3" % k], {}, source_dir),
                  "%s shard %d differs from --shard %d/3" % (ci, k, k))


def merge_checks(toyrun, source_dir):
    synth = os.path.join(source_dir, "scripts/measure/synth-shard-reports.py")
    with tempfile.TemporaryDirectory() as tmp:
        subprocess.run([sys.executable, synth, "--cases", "200", "--shards", "4", "--fail", "3",
                        "--out", tmp], check=True)
        shards = [os.path.join(tmp, "golden-%d.json" % k) for k in range(1, 5)]
        expected = set()
        for s in shards:
            with open(s) as f:
                expected |= {c["name"] for c in json.load(f)["cases"]}
        check(len(expected) == 200, "the synthetic shards hold %d cases" % len(expected))
        out_json, out_xml = os.path.join(tmp, "golden.json"), os.path.join(tmp, "golden.xml")
        code, _, err = run([toyrun, "report", "merge"] + shards[::-1] +
                           ["--json", out_json, "--junit", out_xml], clean_env({}), tmp)
        check(code == 1, "merge of shards with 3 failed cases: exit %d, expected 1" % code)
        check("merged 4 of 4 shards: 200 cases: 197 passed, 3 failed, 0 errors" in err,
              "merge summary: " + err)
        with open(out_json) as f:
            merged = json.load(f)
        names = [c["name"] for c in merged["cases"]]
        check(len(names) == 200 and set(names) == expected, "merged JSON: %d cases" % len(names))
        check(merged["summary"]["failed"] == 3 and merged["exit_code"] == 1,
              "merged JSON summary: %s" % merged["summary"])
        check([s["index"] for s in merged["merged"]["shards"]] == [1, 2, 3, 4],
              "merged JSON: shards in order")
        suites = ET.parse(out_xml).getroot()
        check(suites.get("tests") == "200" and suites.get("failures") == "3",
              "merged JUnit: tests=%s failures=%s" % (suites.get("tests"), suites.get("failures")))
        check(len(suites.findall(".//testcase")) == 200, "merged JUnit: 200 testcases")

        code, _, err = run([toyrun, "report", "merge", shards[0], shards[1], shards[3],
                            "--json", out_json], clean_env({}), tmp)
        check(code == 3, "merge without shard 3: exit %d, expected 3" % code)
        check("toyrun: shard 3/4: no report among the merged files\n" in err,
              "merge without shard 3 names it: " + err)


def synth_suite_id(source_dir, names):
    """scripts/measure/synth-shard-reports.py's suite_id: the same as toyrun's (golden_report.cpp)."""
    spec = importlib.util.spec_from_file_location(
        "synth", os.path.join(source_dir, "scripts/measure/synth-shard-reports.py"))
    synth = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(synth)
    return synth.suite_id(names)


def real_checks(toyrun, source_dir):
    """tests/golden/semantics.golden.json rendered in 3 GitLab shards and merged (label gl)."""
    manifest = os.path.join(source_dir, "tests/golden/semantics.golden.json")
    everything = listed(toyrun, ["test", manifest], {}, source_dir)
    with tempfile.TemporaryDirectory() as tmp:
        reports = []
        for k in (1, 2, 3):
            out = os.path.join(tmp, "golden-%d.json" % k)
            code, _, err = run([toyrun, "test", manifest, "--shard", "auto", "-q", "--json", out,
                                "--artifacts", os.path.join(tmp, "artifacts")],
                               clean_env({"CI_NODE_INDEX": str(k), "CI_NODE_TOTAL": "3"}),
                               source_dir)
            check(code == 0, "shard %d/3: exit %d: %s" % (k, code, err[-2000:]))
            with open(out) as f:
                shard = json.load(f)["shard"]
            check(shard["index"] == k and shard["count"] == 3 and
                  shard["suite_cases"] == len(everything) and
                  shard["suite_id"] == synth_suite_id(source_dir, everything),
                  "shard %d: %s" % (k, shard))
            reports.append(out)
        merged_json = os.path.join(tmp, "golden.json")
        merged_xml = os.path.join(tmp, "golden.xml")
        code, _, err = run([toyrun, "report", "merge"] + reports +
                           ["--json", merged_json, "--junit", merged_xml], clean_env({}), tmp)
        check(code == 0, "merge: exit %d: %s" % (code, err))
        with open(merged_json) as f:
            merged = json.load(f)
        names = [c["name"] for c in merged["cases"]]
        check(sorted(names) == sorted(everything),
              "merged: %d cases, the manifest lists %d" % (len(names), len(everything)))
        check(merged["summary"]["passed"] == len(everything) and merged["exit_code"] == 0,
              "merged summary: %s" % merged["summary"])
        suites = ET.parse(merged_xml).getroot()
        check(suites.get("tests") == str(len(everything)) and suites.get("failures") == "0",
              "merged JUnit: tests=%s failures=%s" % (suites.get("tests"), suites.get("failures")))
        print("3 rendered shards of %d cases merged: %s" % (len(everything), err.strip()))


def main():
    mode, toyrun, source_dir = sys.argv[1:4]
    {"yaml": yaml_checks, "auto": auto_checks, "merge": merge_checks,
     "real": real_checks}[mode](toyrun, source_dir)
    if failures:
        print("%d check(s) failed" % len(failures))
        sys.exit(1)
    print("ok")


if __name__ == "__main__":
    main()
