// Measurement aid: prints toyrun's static compile-weight estimate of shaders (compile_policy.hpp)
// and, with --rewrite DIR, writes each shader with its loops rewritten by defeat_unrolling()
// (the uniform declared on an added first line; line numbers shift by one, which only matters
// for diagnostics) so that the effect of the rewrite can be measured with an unmodified toyrun.
// Build (after building toyrun_core): scripts/build-tools.sh
// Usage: compile-estimate [--csv] [--rewrite DIR] SHADER[:NAME=VALUE,...]...
#include <cstdio>
#include <cstring>
#include <fstream>
#include <string>
#include <vector>

#include "toyrun/compile_policy.hpp"
#include "toyrun/prelude.hpp"
#include "toyrun/source.hpp"

using namespace toyrun;

int main(int argc, char** argv) {
  bool csv = false;
  std::string rewrite_dir;
  std::vector<std::string> specs;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--csv")) csv = true;
    else if (!std::strcmp(argv[i], "--rewrite") && i + 1 < argc) rewrite_dir = argv[++i];
    else specs.push_back(argv[i]);
  }
  if (csv)
    std::printf("shader,code_ops,largest_block,rolled_block,executed_ops,unrolled,forced,kept,"
                "pred_full_s,pred_fast_s,pred_nounroll_s,pred_frame_400x225_s\n");
  for (const std::string& spec : specs) {
    std::string path = spec.substr(0, spec.find(':'));
    std::string defs = spec.size() > path.size() ? spec.substr(path.size() + 1) : "";
    auto src = load_source(path);
    if (!src) {
      std::fprintf(stderr, "%s: %s\n", path.c_str(), src.error().message.c_str());
      return 3;
    }
    PreludeOptions opt;
    for (size_t p = 0; p < defs.size();) {
      size_t e = defs.find(',', p);
      if (e == std::string::npos) e = defs.size();
      if (auto d = parse_define(defs.substr(p, e - p))) opt.defines.push_back(*d);
      p = e + 1;
    }
    auto pre = preprocess_for_estimate(wrap_source(*src, nullptr, opt).text);
    if (!pre) {
      std::fprintf(stderr, "%s: %s\n", path.c_str(), pre.error().message.c_str());
      return 4;
    }
    CompileWeight w = estimate_compile_weight(*pre);
    CompilePrediction p = predict_compile(w, CompileCostModel{}, 400.0 * 225.0);
    std::string name = path.substr(path.rfind('/') + 1) + (defs.empty() ? "" : "[" + defs + "]");
    if (csv)
      std::printf("%s,%.0f,%.0f,%.0f,%.0f,%d,%d,%d,%.2f,%.2f,%.2f,%.3f\n", name.c_str(), w.code_ops,
                  w.largest_block, w.rolled_block, w.executed_ops, w.loops_unrolled,
                  w.loops_forced, w.loops_kept, p.full_s, p.fast_s, p.nounroll_s, p.frame_full_s);
    else
      std::printf("%-28s block %7.0f rolled %5.0f exec %7.0f  unrolled %4d (forced %4d) kept %3d"
                  "  predicted full %6.2f s fast %5.2f s nounroll %5.2f s  frame@400x225 %.3f s\n",
                  name.c_str(), w.largest_block, w.rolled_block, w.executed_ops, w.loops_unrolled,
                  w.loops_forced, w.loops_kept, p.full_s, p.fast_s, p.nounroll_s,
                  p.frame_full_s);
    if (!rewrite_dir.empty()) {
      UnrollDefeat d = defeat_unrolling(src->code);
      std::string out = rewrite_dir + "/" + path.substr(path.rfind('/') + 1);
      std::ofstream f(out);
      f << kZeroUniformDeclaration << "\n" << d.code;
      std::fprintf(stderr, "%s: %d loops rewritten\n", out.c_str(), d.loops);
    }
  }
  return 0;
}
