# Sourced by the compile-time measurement scripts: the option sets under test.
# Each config is NAME|ENV...|EXTRA TOYRUN ARGS (ENV and ARGS space-separated, may be empty).
# Needs build/llvm_opts_preload.so for the LLVM-option configs (see llvm_opts_preload.c).
PRELOAD="${PRELOAD:-$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)/build/llvm_opts_preload.so}"
CONFIGS_ALL=(
  "default||"
  "nopt|GALLIVM_PERF=nopt|"
  "rafast|TOYRUN_LLVM_OPTS=-regalloc=fast LD_PRELOAD=$PRELOAD|"
  "nomisched|TOYRUN_LLVM_OPTS=-enable-misched=false LD_PRELOAD=$PRELOAD|"
  "vw128|LP_NATIVE_VECTOR_WIDTH=128|"
  "zero||-D ZERO=min(iFrame,0)"
  "zero_nopt|GALLIVM_PERF=nopt|-D ZERO=min(iFrame,0)"
)
config_name() { echo "${1%%|*}"; }
config_env() { local r="${1#*|}"; echo "${r%%|*}"; }
config_args() { local r="${1#*|}"; echo "${r#*|}"; }
