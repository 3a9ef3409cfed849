#include "toyrun/harness/ci_shard.hpp"

#include <gtest/gtest.h>

#include <map>
#include <set>

#include "toyrun/harness/golden_manifest.hpp"

namespace toyrun {
namespace {

using Env = std::map<std::string, std::string>;

EnvLookup lookup(const Env& env) {
  return [env](const std::string& name) -> std::optional<std::string> {
    auto it = env.find(name);
    if (it == env.end()) return std::nullopt;
    return it->second;
  };
}

std::pair<int, int> shard(const Env& env, int count_flag = 0) {
  auto s = shard_from_env(lookup(env), count_flag);
  EXPECT_TRUE(s.ok()) << (s ? "" : s.error().message);
  if (!s) return {0, 0};
  return {s->index, s->count};
}

std::string error(const Env& env, int count_flag = 0) {
  auto s = shard_from_env(lookup(env), count_flag);
  if (s) return "no error: shard " + std::to_string(s->index) + "/" + std::to_string(s->count);
  EXPECT_EQ(s.error().kind, ErrorKind::kUsage);
  return s.error().message;
}

TEST(CiShard, GitLabIndexIsOneBased) {
  EXPECT_EQ(shard({{"CI_NODE_INDEX", "1"}, {"CI_NODE_TOTAL", "3"}}), std::pair(1, 3));
  EXPECT_EQ(shard({{"CI_NODE_INDEX", "3"}, {"CI_NODE_TOTAL", "3"}}), std::pair(3, 3));
  auto s = shard_from_env(lookup({{"CI_NODE_INDEX", "2"}, {"CI_NODE_TOTAL", "3"}}));
  ASSERT_TRUE(s.ok());
  EXPECT_EQ(s->source, "GitLab CI_NODE_INDEX=2 CI_NODE_TOTAL=3");
  EXPECT_EQ(error({{"CI_NODE_INDEX", "0"}, {"CI_NODE_TOTAL", "3"}}),
            "CI_NODE_INDEX=0: out of range for CI_NODE_TOTAL=3 (GitLab counts from 1: 1 to 3)");
  EXPECT_EQ(error({{"CI_NODE_INDEX", "4"}, {"CI_NODE_TOTAL", "3"}}),
            "CI_NODE_INDEX=4: out of range for CI_NODE_TOTAL=3 (GitLab counts from 1: 1 to 3)");
}

TEST(CiShard, GitLabJobWithoutParallelIsTheWholeSuite) {
  // GitLab sets CI_NODE_TOTAL=1 in every job; CI_NODE_INDEX only under `parallel:`.
  EXPECT_EQ(shard({{"CI_NODE_TOTAL", "1"}}), std::pair(1, 1));
  // ... so another CI's index wins over it (a Slurm job started from a GitLab job).
  EXPECT_EQ(
      shard(
          {{"CI_NODE_TOTAL", "1"}, {"SLURM_ARRAY_TASK_ID", "2"}, {"SLURM_ARRAY_TASK_COUNT", "4"}}),
      std::pair(3, 4));
  EXPECT_EQ(error({{"CI_NODE_TOTAL", "3"}}), "CI_NODE_TOTAL=3 is set but CI_NODE_INDEX is not");
  EXPECT_EQ(error({{"CI_NODE_INDEX", "2"}}),
            "CI_NODE_INDEX=2 is set but CI_NODE_TOTAL is not (nor CiShard.count)");
  EXPECT_EQ(error({{"CI_NODE_TOTAL", "1"}}, 3),
            "CiShard.count 3 conflicts with CI_NODE_TOTAL=1 (a GitLab job without parallel:)");
}

TEST(CiShard, KubernetesIndexIsZeroBasedAndNeedsTheCount) {
  EXPECT_EQ(shard({{"JOB_COMPLETION_INDEX", "0"}}, 3), std::pair(1, 3));
  EXPECT_EQ(shard({{"JOB_COMPLETION_INDEX", "2"}}, 3), std::pair(3, 3));
  EXPECT_EQ(error({{"JOB_COMPLETION_INDEX", "2"}}),
            "JOB_COMPLETION_INDEX=2 has no shard count: give CiShard.count N (the Indexed Job's "
            "completions)");
  EXPECT_EQ(error({{"JOB_COMPLETION_INDEX", "3"}}, 3),
            "JOB_COMPLETION_INDEX=3: out of range for CiShard.count 3 (Kubernetes counts from 0: "
            "0 to 2)");
}

TEST(CiShard, SlurmIndexCountsFromTheArraysMinimum) {
  // --array=0-3 and --array=1-4 are both four shards.
  const Env zero = {{"SLURM_ARRAY_TASK_MIN", "0"}, {"SLURM_ARRAY_TASK_COUNT", "4"}};
  const Env one = {{"SLURM_ARRAY_TASK_MIN", "1"}, {"SLURM_ARRAY_TASK_COUNT", "4"}};
  for (int k = 0; k < 4; ++k) {
    Env a = zero, b = one;
    a["SLURM_ARRAY_TASK_ID"] = std::to_string(k);
    b["SLURM_ARRAY_TASK_ID"] = std::to_string(k + 1);
    EXPECT_EQ(shard(a), std::pair(k + 1, 4));
    EXPECT_EQ(shard(b), std::pair(k + 1, 4));
  }
  // Without SLURM_ARRAY_TASK_MIN the IDs are taken as 0-based.
  EXPECT_EQ(shard({{"SLURM_ARRAY_TASK_ID", "0"}, {"SLURM_ARRAY_TASK_COUNT", "2"}}),
            std::pair(1, 2));
  // --array=10-40:10: four tasks 10, 20, 30, 40.
  EXPECT_EQ(shard({{"SLURM_ARRAY_TASK_ID", "30"},
                   {"SLURM_ARRAY_TASK_MIN", "10"},
                   {"SLURM_ARRAY_TASK_STEP", "10"},
                   {"SLURM_ARRAY_TASK_COUNT", "4"}}),
            std::pair(3, 4));
  EXPECT_EQ(error({{"SLURM_ARRAY_TASK_ID", "5"},
                   {"SLURM_ARRAY_TASK_MIN", "1"},
                   {"SLURM_ARRAY_TASK_COUNT", "4"}}),
            "SLURM_ARRAY_TASK_ID=5: out of range for SLURM_ARRAY_TASK_MIN=1 and 4 tasks (1 to 4)");
  EXPECT_EQ(error({{"SLURM_ARRAY_TASK_ID", "25"},
                   {"SLURM_ARRAY_TASK_MIN", "10"},
                   {"SLURM_ARRAY_TASK_STEP", "10"},
                   {"SLURM_ARRAY_TASK_COUNT", "4"}}),
            "SLURM_ARRAY_TASK_ID=25: out of range for SLURM_ARRAY_TASK_MIN=10, "
            "SLURM_ARRAY_TASK_STEP=10 and 4 tasks (10 to 40 in steps of 10)");
  EXPECT_EQ(error({{"SLURM_ARRAY_TASK_ID", "1"}}),
            "SLURM_ARRAY_TASK_ID=1 is set but SLURM_ARRAY_TASK_COUNT is not (nor CiShard.count)");
  EXPECT_EQ(shard({{"SLURM_ARRAY_TASK_ID", "1"}}, 2), std::pair(2, 2));
}

TEST(CiShard, NoVariableIsAnErrorNamingWhatIsRead) {
  EXPECT_EQ(error({}),
            "no CI shard variables are set (GitLab CI_NODE_INDEX and CI_NODE_TOTAL, Kubernetes "
            "JOB_COMPLETION_INDEX with CiShard.count, Slurm SLURM_ARRAY_TASK_ID and "
            "SLURM_ARRAY_TASK_COUNT); GitHub Actions has none: give CiShard.index/count K/N from the matrix");
  // An empty variable is unset (a YAML `VAR: ""`, an `export VAR=` in a script).
  EXPECT_EQ(error({{"CI_NODE_INDEX", ""}, {"JOB_COMPLETION_INDEX", ""}}), error({}));
  // --shard-count alone names no shard.
  EXPECT_EQ(error({}, 3), error({}));
}

TEST(CiShard, AValueThatIsNotAWholeNumberIsAnError) {
  for (const char* bad : {"two", "1.0", "-1", " 1", "1 ", "0x2", "+1", "99999999999999999999"}) {
    EXPECT_EQ(error({{"CI_NODE_INDEX", bad}, {"CI_NODE_TOTAL", "3"}}),
              std::string("CI_NODE_INDEX='") + bad + "': expected a whole number");
  }
  EXPECT_EQ(error({{"JOB_COMPLETION_INDEX", "x"}}, 3),
            "JOB_COMPLETION_INDEX='x': expected a whole number");
  EXPECT_EQ(error({{"SLURM_ARRAY_TASK_ID", "1"},
                   {"SLURM_ARRAY_TASK_COUNT", "4"},
                   {"SLURM_ARRAY_TASK_MIN", "a"}}),
            "SLURM_ARRAY_TASK_MIN='a': expected a whole number");
  EXPECT_EQ(error({{"CI_NODE_INDEX", "1"}, {"CI_NODE_TOTAL", "0"}}),
            "CI_NODE_TOTAL=0: expected a count from 1 to 10000");
}

TEST(CiShard, TwoSourcesThatDisagreeAreAnError) {
  EXPECT_EQ(error({{"CI_NODE_INDEX", "2"},
                   {"CI_NODE_TOTAL", "3"},
                   {"SLURM_ARRAY_TASK_ID", "0"},
                   {"SLURM_ARRAY_TASK_COUNT", "3"}}),
            "conflicting shard variables: CI_NODE_INDEX=2 CI_NODE_TOTAL=3 (GitLab) is shard 2/3, "
            "SLURM_ARRAY_TASK_ID=0 SLURM_ARRAY_TASK_COUNT=3 (Slurm) is shard 1/3");
  // Agreeing sources are one shard.
  EXPECT_EQ(
      shard({{"CI_NODE_INDEX", "2"}, {"CI_NODE_TOTAL", "3"}, {"JOB_COMPLETION_INDEX", "1"}}, 3),
      std::pair(2, 3));
  EXPECT_EQ(error({{"CI_NODE_INDEX", "2"}, {"CI_NODE_TOTAL", "3"}}, 4),
            "CiShard.count 4 conflicts with CI_NODE_TOTAL=3");
}

// Each CI's N jobs together select every case once (the split is the hash of --shard K/N).
TEST(CiShard, EachCisShardsCoverTheSuiteOnce) {
  std::vector<Env> gitlab, k8s, slurm;
  for (int i = 0; i < 3; ++i) {
    gitlab.push_back({{"CI_NODE_INDEX", std::to_string(i + 1)}, {"CI_NODE_TOTAL", "3"}});
    k8s.push_back({{"JOB_COMPLETION_INDEX", std::to_string(i)}});
    slurm.push_back({{"SLURM_ARRAY_TASK_ID", std::to_string(i + 1)},
                     {"SLURM_ARRAY_TASK_MIN", "1"},
                     {"SLURM_ARRAY_TASK_COUNT", "3"}});
  }
  for (const auto& jobs : {gitlab, k8s, slurm}) {
    std::multiset<std::string> seen;
    for (const Env& env : jobs) {
      auto s = shard_from_env(lookup(env), 3);
      ASSERT_TRUE(s.ok()) << s.error().message;
      CaseSelection sel;
      sel.shard_index = s->index;
      sel.shard_count = s->count;
      for (int c = 0; c < 100; ++c) {
        GoldenCase gc;
        gc.name = "case" + std::to_string(c) + "/8x8/t0/egl";
        if (is_selected(gc, sel)) seen.insert(gc.name);
      }
    }
    EXPECT_EQ(seen.size(), 100u);
    EXPECT_EQ(std::set<std::string>(seen.begin(), seen.end()).size(), 100u);
  }
}

}  // namespace
}  // namespace toyrun
