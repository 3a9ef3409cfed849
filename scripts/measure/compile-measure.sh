#!/usr/bin/env bash
# Compile (first draw) time of shaders under each option set: one `toyrun render --stats` per
# shader and config, with Mesa's disk cache off, capped by `timeout`. Appends CSV rows to OUT:
#   shader,config,size,rc,wall_s,user_s,maxrss_kb,draw_ms,png_sha,same_as_default,load1,link_ms
# draw_ms is the first draw (LLVM code generation + one frame; at --size 32x32 the frame is
# negligible); link_ms is --stats' "compile" (glCompileShader + glLinkProgram: Mesa's GLSL
# compiler and NIR, where the unrolling happens; glslang runs beside it).
# Usage: scripts/measure/compile-measure.sh OUT.csv SIZE "CONFIG..." SHADER[:DEFINES]...
#   e.g. scripts/measure/compile-measure.sh out/compile.csv 32x32 "default nopt" shaders/heavy/hud_glyphs.glsl
set -u
here="$(cd "$(dirname "$0")" && pwd)"
source "$here/compile-configs.sh"
TOYRUN="${TOYRUN:-/work/base-bin/toyrun}"
CAP="${CAP:-300}"
out="$1"; size="$2"; wanted="$3"; shift 3
mkdir -p "$(dirname "$out")" out/compile-png
[ -s "$out" ] || echo "shader,config,size,rc,wall_s,user_s,maxrss_kb,draw_ms,png_sha,same_as_default,load1,link_ms" > "$out"
export MESA_SHADER_CACHE_DISABLE=true
for spec in "$@"; do
  shader="${spec%%:*}"; defs=""; [ "$spec" != "$shader" ] && defs="${spec#*:}"
  base="$(basename "$shader" .glsl)"
  for c in "${CONFIGS_ALL[@]}"; do
    name="$(config_name "$c")"
    case " $wanted " in *" $name "*) ;; *) continue ;; esac
    png="out/compile-png/${base}_${size}_${name}.png"
    args=(); set -f
    for w in $(config_args "$c"); do [ "$w" = "-D" ] || args+=(-D "$w"); done
    for d in ${defs//,/ }; do args+=(-D "$d"); done
    set +f
    load1="$(cut -d' ' -f1 /proc/loadavg)"
    log="$(env $(config_env "$c") /usr/bin/time -f 'TIME %e %U %M' timeout "$CAP" "$TOYRUN" render "$shader" \
            "${args[@]}" -o "$png" --size "$size" --timeout 0 --stats 2>&1)"
    rc=$?
    t="$(echo "$log" | grep '^TIME' | tail -1)"
    draw="$(echo "$log" | awk '/^draw/ {print $2}')"
    link="$(echo "$log" | awk '/^compile/ {print $2}')"
    sha="-"; [ -f "$png" ] && [ $rc -eq 0 ] && sha="$(sha256sum "$png" | cut -c1-12)"
    same="-"; ref="out/compile-png/${base}_${size}_default.png"
    if [ "$name" != default ] && [ -f "$ref" ] && [ "$sha" != "-" ]; then cmp -s "$png" "$ref" && same=yes || same=no; fi
    echo "$base${defs:+[$defs]},$name,$size,$rc,$(echo $t | cut -d' ' -f2),$(echo $t | cut -d' ' -f3),$(echo $t | cut -d' ' -f4),${draw:-},$sha,$same,$load1,${link:-}" | tee -a "$out"
  done
done
