#include "toyrun/harness/ci_shard.hpp"

#include <charconv>
#include <cstdio>
#include <cstdlib>
#include <vector>

namespace toyrun {
namespace {

// One CI's reading of its variables.
struct Found {
  std::string ci;    // "GitLab"
  std::string vars;  // "CI_NODE_INDEX=2 CI_NODE_TOTAL=3"
  int index = 1, count = 1;
  bool weak = false;  // GitLab's CI_NODE_TOTAL=1 without an index: any other CI wins
};

Error usage(const std::string& message) { return make_error(ErrorKind::kUsage, message); }

class Reader {
 public:
  explicit Reader(const EnvLookup& env) : env_(env) {}

  std::optional<std::string> text(const std::string& name) const {
    std::optional<std::string> v = env_(name);
    if (v && v->empty()) return std::nullopt;
    return v;
  }

  // The variable as a whole number from 0 to kMaxShardCount x 1000 (Slurm task IDs may be
  // larger than the count), nullopt when unset.
  Result<std::optional<long long>> number(const std::string& name) const {
    std::optional<std::string> v = text(name);
    if (!v) return std::optional<long long>{};
    long long n = 0;
    const char* end = v->data() + v->size();
    auto [ptr, ec] = std::from_chars(v->data(), end, n);
    if (ec != std::errc() || ptr != end || n < 0 || n > 4000000000LL) {
      return usage(name + "='" + *v + "': expected a whole number");
    }
    return std::optional<long long>{n};
  }

 private:
  const EnvLookup& env_;
};

std::string var(const std::string& name, long long value) {
  return name + "=" + std::to_string(value);
}

// A count from the CI's variable or --shard-count: equal when both are given.
Result<int> pick_count(const std::string& name, std::optional<long long> from_env, int count_flag,
                       const std::string& what_when_none) {
  if (from_env && (*from_env < 1 || *from_env > kMaxShardCount)) {
    return usage(var(name, *from_env) + ": expected a count from 1 to " +
                 std::to_string(kMaxShardCount));
  }
  if (from_env && count_flag > 0 && *from_env != count_flag) {
    return usage("CiShard.count " + std::to_string(count_flag) + " conflicts with " +
                 var(name, *from_env));
  }
  if (from_env) return static_cast<int>(*from_env);
  if (count_flag > 0) return count_flag;
  return usage(what_when_none);
}

// `out` names the variables the macro declares: it cannot be parenthesised.
// NOLINTBEGIN(bugprone-macro-parentheses)
#define TRY_NUMBER(out, reader, name)              \
  auto out##_r = (reader).number(name);            \
  if (!out##_r) return std::move(out##_r).error(); \
  const std::optional<long long> out = *out##_r
// NOLINTEND(bugprone-macro-parentheses)

Result<std::optional<Found>> gitlab(const Reader& r, int count_flag) {
  TRY_NUMBER(index, r, "CI_NODE_INDEX");
  TRY_NUMBER(total, r, "CI_NODE_TOTAL");
  if (!index && !total) return std::optional<Found>{};
  Found f;
  f.ci = "GitLab";
  if (!index) {
    if (*total == 1) {  // every GitLab job without `parallel:`
      f.vars = var("CI_NODE_TOTAL", 1);
      f.weak = true;
      return std::optional<Found>{f};
    }
    return usage(var("CI_NODE_TOTAL", *total) + " is set but CI_NODE_INDEX is not");
  }
  auto count = pick_count(
      "CI_NODE_TOTAL", total, count_flag,
      var("CI_NODE_INDEX", *index) + " is set but CI_NODE_TOTAL is not (nor CiShard.count)");
  if (!count) return std::move(count).error();
  f.vars = var("CI_NODE_INDEX", *index);
  if (total) f.vars.append(1, ' ').append(var("CI_NODE_TOTAL", *total));
  const std::string of =
      total ? var("CI_NODE_TOTAL", *total) : "CiShard.count " + std::to_string(*count);
  if (*index < 1 || *index > *count) {
    return usage(var("CI_NODE_INDEX", *index) + ": out of range for " + of +
                 " (GitLab counts from 1: 1 to " + std::to_string(*count) + ")");
  }
  f.index = static_cast<int>(*index);
  f.count = *count;
  return std::optional<Found>{f};
}

Result<std::optional<Found>> kubernetes(const Reader& r, int count_flag) {
  TRY_NUMBER(index, r, "JOB_COMPLETION_INDEX");
  if (!index) return std::optional<Found>{};
  auto count = pick_count("", std::nullopt, count_flag,
                          var("JOB_COMPLETION_INDEX", *index) +
                              " has no shard count: give CiShard.count N (the Indexed Job's "
                              "completions)");
  if (!count) return std::move(count).error();
  if (*index >= *count) {
    return usage(var("JOB_COMPLETION_INDEX", *index) + ": out of range for CiShard.count " +
                 std::to_string(*count) + " (Kubernetes counts from 0: 0 to " +
                 std::to_string(*count - 1) + ")");
  }
  Found f;
  f.ci = "Kubernetes";
  f.vars = var("JOB_COMPLETION_INDEX", *index);
  f.index = static_cast<int>(*index) + 1;
  f.count = *count;
  return std::optional<Found>{f};
}

Result<std::optional<Found>> slurm(const Reader& r, int count_flag) {
  TRY_NUMBER(id, r, "SLURM_ARRAY_TASK_ID");
  if (!id) return std::optional<Found>{};
  TRY_NUMBER(task_count, r, "SLURM_ARRAY_TASK_COUNT");
  TRY_NUMBER(min_v, r, "SLURM_ARRAY_TASK_MIN");
  TRY_NUMBER(step_v, r, "SLURM_ARRAY_TASK_STEP");
  auto count = pick_count("SLURM_ARRAY_TASK_COUNT", task_count, count_flag,
                          var("SLURM_ARRAY_TASK_ID", *id) +
                              " is set but SLURM_ARRAY_TASK_COUNT is not (nor CiShard.count)");
  if (!count) return std::move(count).error();
  const long long min = min_v.value_or(0);
  const long long step = step_v.value_or(1);
  Found f;
  f.ci = "Slurm";
  f.vars = var("SLURM_ARRAY_TASK_ID", *id);
  if (min_v) f.vars.append(1, ' ').append(var("SLURM_ARRAY_TASK_MIN", min));
  if (step_v) f.vars.append(1, ' ').append(var("SLURM_ARRAY_TASK_STEP", step));
  if (task_count) f.vars.append(1, ' ').append(var("SLURM_ARRAY_TASK_COUNT", *task_count));
  if (step < 1) return usage(var("SLURM_ARRAY_TASK_STEP", step) + ": expected a step from 1");
  const std::string range =
      std::to_string(min) + " to " + std::to_string(min + (*count - 1) * step);
  if (*id < min || (*id - min) % step != 0 || (*id - min) / step >= *count) {
    return usage(var("SLURM_ARRAY_TASK_ID", *id) + ": out of range for " +
                 (min_v ? var("SLURM_ARRAY_TASK_MIN", min) : "SLURM_ARRAY_TASK_MIN unset (0)") +
                 (step_v ? ", " + var("SLURM_ARRAY_TASK_STEP", step) : std::string()) + " and " +
                 std::to_string(*count) + " tasks (" + range +
                 (step > 1 ? " in steps of " + std::to_string(step) : std::string()) + ")");
  }
  f.index = static_cast<int>((*id - min) / step) + 1;
  f.count = *count;
  return std::optional<Found>{f};
}

#undef TRY_NUMBER

std::string describe(const Found& f) {
  return f.vars + " (" + f.ci + ") is shard " + std::to_string(f.index) + "/" +
         std::to_string(f.count);
}

}  // namespace

Result<std::pair<int, int>> parse_shard(const std::string& text) {
  int k = 0, n = 0;
  char extra = 0;
  if (std::sscanf(text.c_str(), "%d/%d%c", &k, &n, &extra) != 2 || n < 1 || k < 1 || k > n) {
    return make_error(ErrorKind::kUsage,
                      "CiShard.index/count " + text + ": expected K/N with 1 <= K <= N, or auto");
  }
  return std::pair{k, n};
}

uint64_t stable_hash(const std::string& name) {
  uint64_t h = 1469598103934665603ull;
  for (unsigned char ch : name) {
    h ^= ch;
    h *= 1099511628211ull;
  }
  return h;
}

bool in_shard(const std::string& name, int index, int count) {
  if (count <= 1) return true;
  return static_cast<int>(stable_hash(name) % static_cast<uint64_t>(count)) == index - 1;
}

EnvLookup process_env() {
  return [](const std::string& name) -> std::optional<std::string> {
    const char* v = std::getenv(name.c_str());
    if (!v) return std::nullopt;
    return std::string(v);
  };
}

Result<CiShard> shard_from_env(const EnvLookup& env, int count_flag) {
  const Reader reader(env);
  std::vector<Found> found;
  for (auto read : {gitlab, kubernetes, slurm}) {
    auto f = read(reader, count_flag);
    if (!f) return std::move(f).error();
    if (*f) found.push_back(**f);
  }
  if (found.size() > 1) {
    std::erase_if(found, [](const Found& f) { return f.weak; });
  }
  if (found.empty()) {
    return usage(
        "no CI shard variables are set (GitLab CI_NODE_INDEX and CI_NODE_TOTAL, Kubernetes "
        "JOB_COMPLETION_INDEX with CiShard.count, Slurm SLURM_ARRAY_TASK_ID and "
        "SLURM_ARRAY_TASK_COUNT); GitHub Actions has none: give CiShard.index/count K/N from the "
        "matrix");
  }
  for (size_t i = 1; i < found.size(); ++i) {
    if (found[i].index != found[0].index || found[i].count != found[0].count) {
      return usage("conflicting shard variables: " + describe(found[0]) + ", " +
                   describe(found[i]));
    }
  }
  const Found& f = found.front();
  if (f.weak && count_flag > 0 && count_flag != 1) {
    return usage("CiShard.count " + std::to_string(count_flag) + " conflicts with " + f.vars +
                 " (a GitLab job without parallel:)");
  }
  CiShard out;
  out.index = f.index;
  out.count = f.count;
  out.source = f.ci + " " + f.vars;
  return out;
}

}  // namespace toyrun
