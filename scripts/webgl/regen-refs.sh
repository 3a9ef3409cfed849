#!/usr/bin/env bash
# Regenerates the committed browser references (tests/webgl/refs/*.png and RENDERER.json) with
# headless Chromium: the system's /usr/bin/chromium (apt-get install chromium) or
# $TOYRUN_CHROMIUM; nothing is downloaded besides the npm packages of package-lock.json.
#   scripts/webgl/regen-refs.sh                     # every case of tests/webgl/probes.json
#   scripts/webgl/regen-refs.sh --filter buffer/    # cases whose name contains the text
# Then look at `git diff --stat tests/webgl/refs`, run `ctest -L webgl`, and commit.
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
root=$(cd "$here/../.." && pwd)
chromium=${TOYRUN_CHROMIUM:-/usr/bin/chromium}
if [ ! -x "$chromium" ]; then
  echo "regen-refs: no Chromium at $chromium (apt-get install chromium, or set TOYRUN_CHROMIUM)" >&2
  exit 77
fi
command -v node >/dev/null || { echo "regen-refs: node (18.19 or later) is needed" >&2; exit 77; }
if [ ! -d "$here/node_modules/playwright-core" ] || [ "$here/package-lock.json" -nt "$here/node_modules" ]; then
  (cd "$here" && npm ci --no-audit --no-fund)
fi
node "$here/render.mjs" --manifest "$root/tests/webgl/probes.json" "$@"
echo "regen-refs: references in tests/webgl/refs ($(git -C "$root" status --porcelain tests/webgl/refs | wc -l) files changed)"
