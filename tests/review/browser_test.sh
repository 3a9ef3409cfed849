#!/usr/bin/env bash
# review/browser: the review page in headless Chromium (browser_test.mjs). Exit 77 (CTest:
# skipped) with the reason when Chromium, node or tests/review/node_modules is missing.
#   tests/review/browser_test.sh TOYRUN_BINARY WORK_DIR
set -u
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
chromium=${TOYRUN_CHROMIUM:-/usr/bin/chromium}
skip() { echo "SKIPPED: $* (the review page is not checked in a browser)"; exit 77; }
command -v node >/dev/null 2>&1 || skip "node is not installed (Node.js 20 or later: apt-get install nodejs npm)"
[ -x "$chromium" ] || skip "no Chromium at $chromium (apt-get install chromium, or set TOYRUN_CHROMIUM)"
[ -d "$here/node_modules/playwright-core" ] ||
  skip "tests/review/node_modules is missing (cd tests/review && npm ci; scripts/install-deps.sh does it)"
TOYRUN_CHROMIUM=$chromium exec node "$here/browser_test.mjs" "$@"
