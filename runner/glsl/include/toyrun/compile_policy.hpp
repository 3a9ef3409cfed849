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

// --opt: what the user asked for. full: Mesa's default. fast: GALLIVM_PERF=nopt (same pixels in
// every measurement). nounroll: the user's loops rewritten so that nothing unrolls
// (defeat_unrolling(); pixels within 1/255). auto: decide_compile_policy().
enum class OptRequest { kAuto, kFull, kFast, kNoUnroll };
Result<OptRequest> parse_opt_request(const std::string& text);  // auto|full|fast|nounroll
const char* to_string(OptRequest request);

// LLVM's optimisation level for the whole process (GALLIVM_PERF is read once, at the first
// context). kFull: gallivm's IR passes and LLVM CodeGen -O2. kFast: GALLIVM_PERF=nopt.
enum class LlvmOpt { kFull, kFast };
const char* to_string(LlvmOpt opt);

// How a shader is compiled: the process's LLVM level, and whether its source is rewritten
// (decided per shader, so possible after the context exists).
struct CompileMode {
  LlvmOpt llvm = LlvmOpt::kFull;
  bool no_unroll = false;
  bool operator==(const CompileMode& o) const { return llvm == o.llvm && no_unroll == o.no_unroll; }
};
std::string to_string(const CompileMode& mode);  // "full", "fast", "nounroll", "nounroll+fast"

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
inline constexpr int kKeptLoopTripsGuess = 32;

struct CompileWeight {
  double code_ops = 0;      // the shader's code after unrolling and inlining
  double largest_block = 0; // the largest straight-line region (what LLVM's back end chokes on)
  double rolled_block = 0;  // the same with no loop unrolled: the weight after defeat_unrolling()
  // Ops executed per pixel, roughly: unrolled code once, a kept loop's body times its trip count
  // (at most kKeptLoopTripsGuess: loops that stay loops usually exit early), ifs both sides.
  double executed_ops = 0;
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
// Predicted compile (GL link + first draw) seconds of one shader on llvmpipe, on one core of
// the reference machine, and its frame time (docs/compile-time.md, fitted to shaders/heavy and
// the course scenes).
struct CompileCostModel {
  // seconds = base + coef * block_kops^exp, block_kops = largest block / 1000 (rolled_block for
  // nounroll). Fitted (least squares in log space) to shaders/heavy/*.glsl at 32x32, user CPU
  // seconds of the whole compile, default and GALLIVM_PERF=nopt: within about 2x of the
  // measurements; it tells light (< 1 s) from heavy (> 5 s) reliably.
  double full_base_s = 0.1, full_coef_s = 0.094, full_exp = 1.17;
  double fast_base_s = 0.05, fast_coef_s = 0.040, fast_exp = 1.085;
  // A kFull frame: seconds per executed op and pixel (2 llvmpipe threads; heavy shaders at
  // 400x225: 2.6e-11 to 3.7e-11, hud_glyphs 4e-12).
  double frame_s_per_op_pixel = 3e-11;
  // Frame time against kFull, for heavy shaders (a light one always gets kFull). fast: 0.8-4.6
  // (median about 2; course scenes 1.10-1.18). nounroll: 1.3-6.5 (median about 2.3).
  double fast_frame_factor_heavy = 2.0;
  double nounroll_frame_factor = 2.5;
  // Below this predicted kFull compile time nothing is worth changing.
  double negligible_compile_s = 1.0;
  // Above this predicted kFull compile time a long run that can switch processes starts
  // rewritten and precompiles kFull in a child.
  double precompile_above_s = 10.0;
};

struct CompilePrediction {
  double full_s = 0;      // kFull, as written
  double fast_s = 0;      // GALLIVM_PERF=nopt, as written
  double nounroll_s = 0;  // rewritten by defeat_unrolling(), kFull
  double frame_full_s = 0;  // one kFull frame of `pixels` pixels
};
CompilePrediction predict_compile(const CompileWeight& weight, const CompileCostModel& model = {},
                                  double pixels = 800.0 * 450.0);

// ---------------------------------------------------------------------------------------------
// The workload, known to the process before it creates its context.
enum class Command { kRender, kBench, kTest, kView, kStress, kOther };

struct Workload {
  Command command = Command::kRender;
  // Frames this process will draw with the heaviest program: `render --frames A:B` of a
  // time-dependent shader: B - A + 1 (1 for a static shader, drawn once); bench: warm-up plus
  // the expected repeats; test: the cases that share a program; view: kUnboundedFrames.
  long frames = 1;
  double pixels = 800.0 * 450.0;  // per frame (supersampling included)
  // Seconds of one kFull frame, if known (a previous run); <= 0: predicted from the weight.
  double frame_s = 0;
  // The output must have the pixels Mesa's default gives (golden tests): only kFast, whose
  // pixels were identical in every measurement, may replace kFull.
  bool exact_pixels = false;
  // The command can continue its frames in another process (a render sequence can; bench and
  // test cannot).
  bool can_switch = false;
};
inline constexpr long kUnboundedFrames = 1L << 40;

struct CompileDecision {
  CompileMode mode;  // what this process starts with
  // Also compile the kFull variant in a child process that fills Mesa's disk shader cache while
  // this process draws; the run then continues in a kFull process (a cache hit: no compile).
  // Needs a cache directory per mode (the cache key holds GALLIVM_PERF, and the source, but not
  // LLVM command-line options) and a child that exits only when its cache writes are done.
  bool precompile_full_in_child = false;
  CompilePrediction predicted;
  double break_even_frames = 0;  // frames from which kFull pays its compile against nounroll
  std::string reason;            // one line for --stats and logs
};

// `weight` unset: nothing known about the shader (it is loaded after the context): kFull unless
// the user asked otherwise. A user-set GALLIVM_PERF (user_gallivm_perf non-empty) wins: its
// nopt flag decides the LLVM level and the source is not rewritten.
CompileDecision decide_compile_policy(OptRequest request, const Workload& workload,
                                      const std::optional<CompileWeight>& weight,
                                      const std::string& user_gallivm_perf = {},
                                      const CompileCostModel& model = {});

// The GALLIVM_PERF value to set before the first context: `existing` (the user's, flags
// separated by ',') with "nopt" added for kFast. Returns `existing` unchanged when the user set
// the variable (their choice wins) and an empty string when nothing needs setting.
std::string gallivm_perf_value(const std::string& existing, bool existing_set, LlvmOpt opt);

}  // namespace toyrun
