// Measurement aid (not part of toyrun): LD_PRELOAD this into toyrun to pass LLVM command-line
// options to the libLLVM that Mesa's llvmpipe JIT uses, e.g.
//   TOYRUN_LLVM_OPTS="-regalloc=basic" LD_PRELOAD=build/llvm_opts_preload.so toyrun render ...
// llvmpipe links libLLVM-15.so.1 dynamically, so its cl::opt globals are shared with any other
// user of the library in the process; LLVMParseCommandLineOptions sets them before Mesa builds
// its first code-generation pipeline (at the first draw).
// Build: cmake --build build --target llvm_opts_preload (writes build/llvm_opts_preload.so)
#include <dlfcn.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

__attribute__((constructor)) static void toyrun_llvm_opts(void) {
  const char* env = getenv("TOYRUN_LLVM_OPTS");
  if (env == NULL || *env == '\0') return;
  const char* lib = getenv("TOYRUN_LLVM_LIB");
  void* h = dlopen(lib ? lib : "libLLVM-15.so.1", RTLD_NOW | RTLD_GLOBAL);
  if (h == NULL) {
    fprintf(stderr, "llvm_opts_preload: %s\n", dlerror());
    return;
  }
  typedef void (*parse_fn)(int, const char* const*, const char*);
  parse_fn parse = (parse_fn)dlsym(h, "LLVMParseCommandLineOptions");
  if (parse == NULL) {
    fprintf(stderr, "llvm_opts_preload: no LLVMParseCommandLineOptions\n");
    return;
  }
  char* copy = strdup(env);
  const char* argv[64];
  int argc = 0;
  argv[argc++] = "toyrun";
  for (char* tok = strtok(copy, " "); tok != NULL && argc < 63; tok = strtok(NULL, " ")) argv[argc++] = tok;
  parse(argc, argv, "toyrun LLVM options");
  if (getenv("TOYRUN_LLVM_OPTS_VERBOSE")) fprintf(stderr, "llvm_opts_preload: %d options set: %s\n", argc - 1, env);
}
