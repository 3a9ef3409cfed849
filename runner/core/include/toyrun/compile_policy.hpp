// How hard llvmpipe will have to work to compile a shader, and which LLVM optimisation level a
// process should ask Mesa for. Pure logic, no GL: the decision has to be made before the first
// GL context exists, because Mesa reads GALLIVM_PERF once per process (lp_build_init).
//
// Background (docs/compile-time.md): llvmpipe compiles the fragment shader inside the first
// draw. NIR force-unrolls loops of at most 32 iterations that index a run-time array with their
// counter (trip count == array size), unrolls other loops whose body is small, and inlines every
// function; gallivm turns ifs into masked straight-line code. Nested unrollable loops therefore
// become one huge basic block, and LLVM's x86 back end (greedy register allocation above all)
// is superlinear in its size: tens of seconds to minutes. GALLIVM_PERF=nopt (CodeGenOpt::None,
// fast register allocation, no IR passes) is several times cheaper to compile and draws frames
// somewhat slower.
#pragma once

#include <optional>
#include <string>

#include "toyrun/result.hpp"

namespace toyrun {

// --opt: what the user asked for.
enum class OptRequest { kAuto, kFull, kFast };
Result<OptRequest> parse_opt_request(const std::string& text);  // "auto" | "full" | "fast"
const char* to_string(OptRequest request);

// What the process will run with. kFull: Mesa's default (gallivm's IR passes, LLVM CodeGen
// -O2). kFast: GALLIVM_PERF=nopt.
enum class LlvmOpt { kFull, kFast };
const char* to_string(LlvmOpt opt);

// ---------------------------------------------------------------------------------------------
// Static estimate of the compile weight, from preprocessed GLSL (macros expanded: run
// preprocess_for_estimate() on a wrapped shader, or pass plain code without macros). It mimics
// NIR's unrolling rules on the source: a `for` loop with constant bounds and at most
// kMaxUnrollIterations iterations, no loop inside it that stays a loop, and no break/return/
// continue in its body is unrolled when (a) it indexes an array that is written at run time with
// its counter and the array has exactly as many elements as the loop iterations ("forced"), or
// (b) body cost x trip count <= kMaxUnrollIterations * kUnrollCostLimit. Function calls are
// inlined; both sides of an if and every case of a switch count (masked SIMD execution).
// Costs are in "ops": roughly one per GLSL operator or built-in call, more for transcendental
// functions and texture lookups.
inline constexpr int kMaxUnrollIterations = 32;  // llvmpipe's max_unroll_iterations
inline constexpr int kUnrollCostLimit = 26;      // NIR's LOOP_UNROLL_LIMIT

struct CompileWeight {
  double code_ops = 0;      // the shader's code after unrolling and inlining
  double largest_block = 0; // the largest straight-line region (what LLVM's back end chokes on)
  int loops_unrolled = 0;   // loop statements that unroll (a loop inlined 5 times counts 5 times)
  int loops_forced = 0;     // ... of which because of array indexing
  int loops_kept = 0;       // loop statements that stay loops
  int functions = 0;        // function definitions seen
};

CompileWeight estimate_compile_weight(const std::string& preprocessed);

// Runs glslang's preprocessor over a full fragment shader (wrap_source()'s text: #version first)
// and returns the expanded code. Errors are the preprocessor's log.
Result<std::string> preprocess_for_estimate(const std::string& wrapped);

// ---------------------------------------------------------------------------------------------
// Source-level "no unrolling": rewrites the user's `for` loops whose counter is declared in the
// loop and starts at some expression E into `for (T i = (E) + toyrun_Zero; ...)` (a float
// counter gets `float(toyrun_Zero)`), where toyrun_Zero is a uniform the prelude declares
// (kZeroUniformDeclaration) and nobody sets: GL initialises it to 0, so the shader computes the
// same values, but neither Mesa's GLSL compiler nor NIR can know a trip count any more and they
// unroll nothing. This bounds both compile stages (the GL link, where NIR unrolls, and the LLVM
// code generation in the first draw). Insertions only: line and column numbers of everything
// before a rewritten initializer are unchanged, and no line is added. Loops inside preprocessor
// directives (macro bodies) and comments are left alone.
inline constexpr const char* kZeroUniformDeclaration = "uniform int toyrun_Zero;";
struct UnrollDefeat {
  std::string code;
  int loops = 0;  // loops rewritten
};
UnrollDefeat defeat_unrolling(const std::string& code);

// ---------------------------------------------------------------------------------------------
// Predicted compile (first draw) seconds of one shader on llvmpipe, on one core of the
// reference machine (docs/compile-time.md: fitted to shaders/heavy and the course scenes).
struct CompileCostModel {
  // seconds = base + coef * block_kops^exp, block_kops = CompileWeight::largest_block / 1000.
  // Fitted (least squares in log space) to shaders/heavy/*.glsl measured at 32x32, user CPU
  // seconds of the whole compile (GL link + first draw), default and GALLIVM_PERF=nopt.
  // Within about 2x of the measurements; it ranks light (< 1 s) against heavy (> 5 s) reliably.
  double full_base_s = 0.1, full_coef_s = 0.094, full_exp = 1.17;
  double fast_base_s = 0.05, fast_coef_s = 0.040, fast_exp = 1.085;
  // Frames drawn with kFast take this much longer than with kFull (course scenes at 800x450:
  // +10 to +13%; docs/compile-time.md).
  double fast_frame_penalty = 0.12;
  // Below this predicted kFull compile time nothing is worth changing.
  double negligible_compile_s = 1.0;
  // Above this predicted kFull compile time a long run that can switch processes starts with
  // kFast and precompiles kFull in a child.
  double precompile_above_s = 10.0;
};

struct CompilePrediction {
  double full_s = 0;
  double fast_s = 0;
};
CompilePrediction predict_compile(const CompileWeight& weight, const CompileCostModel& model = {});

// ---------------------------------------------------------------------------------------------
// The workload, known to the process before it creates its context.
enum class Command { kRender, kBench, kTest, kView, kStress, kOther };

struct Workload {
  Command command = Command::kRender;
  // Frames this process will draw with the heaviest program: `render --frames A:B` of a
  // time-dependent shader: B - A + 1 (1 for a static shader, drawn once); bench: warm-up plus
  // the expected repeats; test: the cases that share a program; view: kUnbounded.
  long frames = 1;
  // Expected seconds of one kFull frame, if known (a previous run, bench's first pass); <= 0:
  // unknown, the policy then uses frame_s_guess.
  double frame_s = 0;
  double frame_s_guess = 0.05;  // a course scene at 800x450 on the reference machine
  // The command can continue its frames in another process (a render sequence can; bench and
  // test cannot): then a long run of a heavy shader starts with kFast.
  bool can_switch = false;
};
inline constexpr long kUnboundedFrames = 1L << 40;

struct CompileDecision {
  LlvmOpt opt = LlvmOpt::kFull;  // what this process starts with
  // Also compile the kFull variant in a child process that fills Mesa's disk shader cache
  // (whose key includes GALLIVM_PERF) while this process draws with kFast; a later process (or
  // a re-exec of this one for the remaining frames) then starts with kFull at no compile cost.
  bool precompile_full_in_child = false;
  CompilePrediction predicted;
  double break_even_frames = 0;  // frames after which kFull's saved frame time pays its compile
  std::string reason;            // one line for --stats and logs
};

// `weight` unset: nothing known about the shader (the process loads it later): kFull unless the
// user asked otherwise. A user-set GALLIVM_PERF (user_gallivm_perf non-empty) always wins.
CompileDecision decide_compile_policy(OptRequest request, const Workload& workload,
                                      const std::optional<CompileWeight>& weight,
                                      const std::string& user_gallivm_perf = {},
                                      const CompileCostModel& model = {});

// The GALLIVM_PERF value to set before the first context: `existing` (the user's, flags
// separated by ',') with "nopt" added for kFast. Returns `existing` unchanged when the user set
// the variable (their choice wins) and an empty string when nothing needs setting.
std::string gallivm_perf_value(const std::string& existing, bool existing_set, LlvmOpt opt);

}  // namespace toyrun
