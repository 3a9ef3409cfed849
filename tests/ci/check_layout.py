#!/usr/bin/env python3
"""The shape of runner/ that issue-sized changes rely on (label ci, no build needed):

* no source outside tests over 600 lines (the functions' 80 are clang-tidy's, scripts/ci/tidy.sh);
* no folder with more than 25 sources;
* no command-line flag in a string literal of a library below the CLI: the libraries name a
  request's fields (`RenderJob.pass`), and runner/cli's table (with_flag_names) names the flag.
  A whole command a report offers to copy ("toyrun test M --update --case N") or names as the
  writer of a file ("a `toyrun test --json` report") is allowed: a literal within two lines of
  one that holds "toyrun SUBCOMMAND".

  check_layout.py SOURCE_DIR
Prints every breach and exits 1 when there is one.
"""
import os
import re
import sys

kMaxFileLines = 600
kMaxFolderSources = 25
kFrontEnds = ("cli", "viewer", "python")
kLiteral = re.compile(r'"(?:[^"\\\n]|\\.)*"')
kCommand = re.compile(r"\btoyrun (?:render|test|bench|stress|report|compare|view|info|export)\b")
kFlag = re.compile(r'(?:^|[\s(\'`])(--[a-z][a-z0-9-]*|-[a-zA-Z](?=\s|$))')


def sources(runner):
    for folder, _, files in os.walk(runner):
        for name in sorted(files):
            if name.endswith((".cpp", ".hpp", ".h", ".c")):
                yield os.path.join(folder, name)


def literals(line):
    code = line.split("//", 1)[0] if not line.lstrip().startswith('"') else line
    return [m.group(0)[1:-1] for m in kLiteral.finditer(code)]


def flag_breaches(path, rel):
    lines = open(path, encoding="utf-8", errors="replace").read().split("\n")
    found = []
    for i, line in enumerate(lines):
        if line.lstrip().startswith("//"):
            continue
        for lit in literals(line):
            m = kFlag.search(lit)
            if not m:
                continue
            window = lines[max(0, i - 2):i + 1]
            if any(kCommand.search(l) for w in window for l in literals(w)):
                continue
            found.append(f"{rel}:{i + 1}: the flag {m.group(1)} in a library below the CLI "
                         f"(name the field; runner/cli's with_flag_names maps it)")
    return found


def main():
    root = sys.argv[1]
    runner = os.path.join(root, "runner")
    breaches = []
    per_folder = {}
    for path in sources(runner):
        rel = os.path.relpath(path, root)
        folder = os.path.dirname(rel)
        per_folder[folder] = per_folder.get(folder, 0) + 1
        if rel.endswith("_test.cpp"):
            continue
        n = open(path, encoding="utf-8", errors="replace").read().count("\n")
        if n > kMaxFileLines:
            breaches.append(f"{rel}: {n} lines, over {kMaxFileLines}: split it by responsibility")
        library = rel.split(os.sep)[1]
        if library not in kFrontEnds:
            breaches.extend(flag_breaches(path, rel))
    for folder, n in sorted(per_folder.items()):
        if n > kMaxFolderSources:
            breaches.append(f"{folder}: {n} sources, over {kMaxFolderSources}: a library of its own")
    for b in breaches:
        print(b)
    print(f"layout: {sum(per_folder.values())} sources in {len(per_folder)} folders, "
          f"{len(breaches)} breaches")
    return 1 if breaches else 0


if __name__ == "__main__":
    sys.exit(main())
