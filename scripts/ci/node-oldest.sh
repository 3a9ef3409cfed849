#!/usr/bin/env bash
# CI leg: the browser tests (label browser: review/browser and webgl/browser_live) under the
# oldest Node.js that scripts/install-deps.sh can install, Debian 12's own nodejs 18, whatever
# Node.js the machine has. First every engines.node range of scripts/webgl/package-lock.json
# must accept Node.js 18.19.0 (Ubuntu 24.04's is 18.19.1, Debian 12's 18.20.4); then Debian's
# nodejs 18 package (from the Debian archive apt already uses: apt-get download, unpacked under
# BUILD/node-oldest, nothing installed) runs the browser tests of the build in BUILD.
#   scripts/ci/node-oldest.sh [BUILD]        (default build)
set -euo pipefail
cd "$(dirname "$0")/../.."
build=${1:-build}
oldest=18.19.0
node scripts/ci/engines.mjs scripts/webgl/package-lock.json "$oldest"

sys_major=$(node -p 'process.versions.node.split(".")[0]' 2>/dev/null || echo none)
# Runs the browser tests; they must run, not skip (a skip would hide a Node.js that cannot).
run_browser_tests() {
  local log
  log=$(mktemp)
  "$@" ctest --test-dir "$build" -L browser --output-on-failure 2>&1 | tee "$log"
  local rc=${PIPESTATUS[0]}
  if grep -q 'Skipped\|SKIPPED' "$log"; then
    echo "node-oldest: a browser test skipped: it must run here" >&2
    rc=1
  fi
  rm -f "$log"
  return "$rc"
}
if [ "$sys_major" = 18 ]; then
  echo "node-oldest: the machine's node is $(node --version) already"
  run_browser_tests env
  exit
fi
# The lowest nodejs 18 the configured archives offer.
version=$(apt-cache madison nodejs | awk -F'|' '{gsub(/ /,"",$2); print $2}' | grep '^18\.' |
          sort -V | head -n 1 || true)
if [ -z "$version" ]; then
  [ "$(id -u)" -eq 0 ] && apt-get update -q >/dev/null
  version=$(apt-cache madison nodejs | awk -F'|' '{gsub(/ /,"",$2); print $2}' | grep '^18\.' |
            sort -V | head -n 1 || true)
fi
[ -n "$version" ] || { echo "node-oldest: no nodejs 18 in the apt archives" >&2; exit 1; }
dir=$(realpath -m "$build/node-oldest")
libnode=$(apt-cache show "nodejs=$version" | awk '/^Depends:/ {print}' | grep -o 'libnode[0-9]*' | head -n 1)
if [ ! -x "$dir/root/usr/bin/node" ] || [ "$(cat "$dir/version" 2>/dev/null)" != "$version" ]; then
  rm -rf "$dir" && mkdir -p "$dir/debs"
  # apt-get download writes into the current folder; as root it warns that _apt cannot write there.
  (cd "$dir/debs" && apt-get download -q "nodejs=$version" "$libnode=$version" 2>&1 | grep -v '^W: Download is performed unsandboxed' || true)
  for deb in "$dir"/debs/*.deb; do dpkg-deb -x "$deb" "$dir/root"; done
  echo "$version" > "$dir/version"
fi
# What Debian's nodejs needs beside itself: shared libraries (libuv, c-ares, ICU: present
# wherever chromium is) and the builtins it reads from /usr/share/nodejs (node-acorn,
# node-cjs-module-lexer, node-undici: plain JavaScript). Installed from Debian when missing, as
# `apt-get install nodejs` would.
needs=$(for p in "nodejs=$version" "$libnode=$version"; do
          apt-cache show "$p" | awk -F': ' '/^Depends:/ {print $2; exit}'
        done | tr ',' '\n' | sed 's/(.*)//; s/|.*//; s/ //g' | grep -E '^(lib|node-)' | grep -v "^$libnode$" | sort -u)
missing=()
for p in $needs; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "node-oldest: installing what Debian's nodejs needs: ${missing[*]}"
  sudo_cmd=()
  [ "$(id -u)" -eq 0 ] || sudo_cmd=(sudo)
  DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -q --no-install-recommends "${missing[@]}"
fi
mkdir -p "$dir/bin"
cat > "$dir/bin/node" <<SH
#!/bin/sh
LD_LIBRARY_PATH="$dir/root/usr/lib/x86_64-linux-gnu\${LD_LIBRARY_PATH:+:\$LD_LIBRARY_PATH}" exec "$dir/root/usr/bin/node" "\$@"
SH
chmod +x "$dir/bin/node"
echo "node-oldest: browser tests under Debian's nodejs $version ($("$dir/bin/node" --version))"
run_browser_tests env PATH="$dir/bin:$PATH"
