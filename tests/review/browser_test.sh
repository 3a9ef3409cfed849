#!/usr/bin/env bash
# review/browser: the review page in headless Chromium (browser_test.mjs). Exit 77 (CTest:
# skipped) with the reason when Chromium, node or scripts/webgl/node_modules (toyrun's one browser
# package) is missing.
#   tests/review/browser_test.sh TOYRUN_BINARY WORK_DIR
set -u
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
chromium=${TOYRUN_CHROMIUM:-/usr/bin/chromium}
skip() { echo "SKIPPED: $* (the review page is not checked in a browser)"; exit 77; }
command -v node >/dev/null 2>&1 || skip "node is not installed (Node.js 18.19 or later: apt-get install nodejs npm)"
[ -x "$chromium" ] || skip "no Chromium at $chromium (apt-get install chromium, or set TOYRUN_CHROMIUM)"
[ -d "$here/../../scripts/webgl/node_modules/playwright-core" ] ||
  skip "scripts/webgl/node_modules is missing (cd scripts/webgl && npm ci; scripts/install-deps.sh does it)"
TOYRUN_CHROMIUM=$chromium exec node "$here/browser_test.mjs" "$@"
