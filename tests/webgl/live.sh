#!/usr/bin/env bash
# webgl/browser_live: re-renders a few probes in headless Chromium (scripts/webgl/render.mjs) and
# compares them with the committed references, so a change to the reference renderer or to the
# browser shows. Exit 77 (CTest: skipped) when something it needs is missing.
#   tests/webgl/live.sh OUT_DIR             # the cases below
#   TOYRUN_WEBGL_LIVE_ALL=1 tests/webgl/live.sh OUT_DIR   # every case
set -u
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
root=$(cd "$here/../.." && pwd)
out=${1:-$root/build/artifacts/webgl-live}
chromium=${TOYRUN_CHROMIUM:-/usr/bin/chromium}
skip() { echo "SKIPPED: $* (the committed references are used without a browser)"; exit 77; }
command -v node >/dev/null 2>&1 || skip "node is not installed (Node.js 18.19 or later: apt-get install nodejs npm)"
[ -x "$chromium" ] || skip "no Chromium at $chromium (apt-get install chromium, or set TOYRUN_CHROMIUM)"
[ -d "$root/scripts/webgl/node_modules/playwright-core" ] ||
  skip "scripts/webgl/node_modules is missing (cd scripts/webgl && npm ci; scripts/install-deps.sh does it)"
filters=()
if [ -z "${TOYRUN_WEBGL_LIVE_ALL:-}" ]; then
  for c in uniforms/fragcoord time/f37 mouse/held date/leap_day texture/linear_repeat \
           texture/mipmap_levels cube/linear buffer/chain_f5 buffer/filters_common \
           semantics/index_clamp semantics/uninit_out undefined/nan video/f201_looped \
           video/bt709_tagged_f75 audio/f45 audio/mic_f100_after_end; do
    filters+=(--filter "$c")
  done
fi
exec node "$root/scripts/webgl/render.mjs" --manifest "$here/probes.json" --out-dir "$out" \
  --check-against "$here/refs" "${filters[@]}"
