#!/usr/bin/env bash
# Rebuilds the fuzz targets' seed corpora (tests/fuzz/corpus/<target>/) from the project's own
# files: shaders and their includes, golden manifests, JSON exports, small PNGs, the check specs
# the docs use. The result is committed (about 230 KB); run this after adding seeds, then commit.
set -euo pipefail
cd "$(dirname "$0")/../.."
out=tests/fuzz/corpus
rm -rf "$out"
mkdir -p "$out"/{fuzz_source,fuzz_manifest,fuzz_scene_json,fuzz_check,fuzz_png,fuzz_report_merge}

# A seed's name is its path with / as _ (so its origin stays visible).
seed() {  # seed TARGET FILE...
  local target=$1
  shift
  for f in "$@"; do cp "$f" "$out/$target/$(echo "$f" | tr / _)"; done
}

seed fuzz_source shaders/*.glsl shaders/lib/*.glsl tests/data/source/*.glsl \
  tests/webgl/probes/texture_directives.glsl tests/webgl/probes/cube.glsl \
  tests/errors/cases/*.glsl
seed fuzz_manifest tests/golden/*.golden.json
seed fuzz_scene_json tests/webgl/probes/*.json
seed fuzz_report_merge tests/errors/cases/report_*.json
seed fuzz_png tests/webgl/probes/media/a/grid8.png tests/webgl/probes/media/a/blocks16.png \
  tests/webgl/probes/media/a/cube_px.png golden/semantics/texture/128x72/t0.png

# Check specs as the README and docs/golden.md write them.
i=0
for spec in 'ssim>=0.99' 'max_abs<=0.02' 'fraction_over@0.05<=0.001' 'mean_diff.r<=0.01' \
  'rmse<=0.01' 'psnr>=40' 'stddev_diff.a<=0.5' 'max_abs.g<=1e-3'; do
  printf '%s' "$spec" >"$out/fuzz_check/spec$i"
  i=$((i + 1))
done

# PNG variants the project's files lack (16-bit, gray, palette with tRNS), written by
# Python's zlib so the decoder's other paths have a seed.
python3 - "$out/fuzz_png" <<'PY'
import struct, sys, zlib
def png(name, w, h, depth, ctype, row, extra=b"", interlace=0):
    def chunk(t, d): return struct.pack(">I", len(d)) + t + d + struct.pack(">I", zlib.crc32(t + d))
    raw = b"".join(b"\0" + row(y) for y in range(h))
    data = (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", w, h, depth, ctype, 0, 0, interlace))
            + extra + chunk(b"IDAT", zlib.compress(raw)) + chunk(b"IEND", b""))
    open(f"{sys.argv[1]}/{name}", "wb").write(data)
png("gen_rgba16.png", 4, 3, 16, 6, lambda y: bytes((y * 40 + x) % 256 for x in range(4 * 8)))
png("gen_gray8.png", 5, 2, 8, 0, lambda y: bytes(range(y, y + 5)))
png("gen_palette_trns.png", 4, 2, 8, 3, lambda y: bytes([0, 1, 2, 1]),
    extra=b"".join(struct.pack(">I", len(d)) + t + d + struct.pack(">I", zlib.crc32(t + d))
                   for t, d in [(b"PLTE", bytes([255, 0, 0, 0, 255, 0, 0, 0, 255])), (b"tRNS", bytes([128]))]))
PY
# A report with every kind of field toyrun test --json writes (a failed case's checks, metrics,
# artifacts and update command; warnings, a baseline, the shard), as a 2-case run wrote it.
python3 - "$out/fuzz_report_merge" <<'PY'
import json, sys
check = lambda metric, bound, value, ok: {"metric": metric, "channel": "all", bound[0]: bound[1],
    "threshold": 1 / 255, "value": value, "ok": ok, "budget_used": "inf" if not ok else 0.1}
art = ["art/g/8x8/t0/egl/" + k + ".png" for k in ("actual", "golden", "diff")]
case = {"name": "g/8x8/t0/egl", "result": "fail", "manifest": "m.golden.json",
        "golden": "golden/g/8x8/t0.png", "backend": "egl", "renderer": "llvmpipe",
        "time_ms": 335.6, "reused_render": False, "messages": ["rmse 0.0566 > max 0.01"],
        "checks": [check("rmse", ("max", 0.01), 0.0566, False), check("ssim", ("min", 0.99), 0.9998, True)],
        "artifacts": art, "compile_ms": 11.0, "draw_ms": 41.3, "simulate_ms": 0.03,
        "frames_simulated": 0, "warnings": ["a warning"], "attempts": 2, "retry_notes": ["attempt 1: fail"],
        "baseline": {"file": "golden/g/8x8/t0.png", "kind": "primary"},
        "artifacts_relative": {a.split("/")[-1][:-4]: a for a in art},
        "update_command": "toyrun test m.golden.json --update --case g/8x8/t0/egl",
        "metrics": {"max_abs": 0.098, "rmse": 0.0566, "psnr": "inf", "ssim": 0.9998,
                    "fraction_over_1_255": 1.0, "mean_diff": [0, 0, 0.098, 0],
                    "stddev_diff": [0, 0, 0, 0], "worst_pixel": [0, 0]}}
passed = {"name": "h/8x8/t0/egl", "result": "pass", "time_ms": None, "messages": [], "checks": []}
report = {"toyrun_version": "0.1.0", "exit_code": 1,
          "summary": {"cases": 2, "passed": 1, "failed": 1, "errors": 0, "updated": 0, "flaky": 0,
                      "skipped": 0, "wall_ms": 350.0},
          "manifest_errors": ["x.golden.json: not JSON"],
          "devices": {"egl": {"backend": "egl", "vendor": "Mesa", "renderer": "llvmpipe", "version": "4.5"}},
          "cases": [case, passed],
          "shard": {"index": 1, "count": 1, "suite_cases": 2, "suite_id": "15aba844bc568d40"}}
open(f"{sys.argv[1]}/gen_full_report.json", "w").write(json.dumps(report, indent=2) + "\n")
PY
# --sweep values as bench and stress take them (NUL between flags: several sweeps), and include
# chains for fuzz_include (its first byte picks the bounds; the folder holds leaf.glsl,
# twice.glsl, cycle_a.glsl and channel.glsl).
mkdir -p "$out"/{fuzz_sweep,fuzz_include}
i=0
for sweep in 'MAX_STEPS=16,32,64' 'HIT_EPS=1e-2,1e-3,1e-4' 'LIGHT=vec3(0,1,0),vec3(1,1,0)' \
  'K=a\\b,2' 'K=1,,2' '1K=3' 'K=1\n#error' 'A=1,2\0B=3,4,5\0C=6' 'K=1\\'; do
  printf "$sweep" >"$out/fuzz_sweep/sweep$i"
  i=$((i + 1))
done
i=0
for inc in '\x05#include "twice.glsl"\nfloat x;\n' '\x3f#include "leaf.glsl"\n#include "leaf.glsl"\n' \
  '\x40#include "cycle_a.glsl"\n' '\xff#if 0\n#include "missing.glsl"\n#endif\n#include "channel.glsl"\n' \
  '\x02  #  include "twice.glsl" // note\n#include "../leaf.glsl"\n'; do
  printf "$inc" >"$out/fuzz_include/include$i"
  i=$((i + 1))
done
du -sh "$out"
