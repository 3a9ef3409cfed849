// `toyrun report merge` of batch indexes: the shards of one batch joined into one index.
#include <algorithm>
#include <cstdio>
#include <map>
#include <set>

#include "toyrun/harness/batch_index.hpp"

namespace toyrun::harness {
namespace {

Error input(const std::string& message) { return make_error(ErrorKind::kInput, message); }

std::string shard_text(int k, int n) { return std::to_string(k) + "/" + std::to_string(n); }

struct Shard {
  std::string path;
  IndexRun run;
  std::map<std::string, IndexRecord> records;
};

// One input's shard: its runs (a resumed shard has several) agree on batch and shard.
Result<Shard> read_shard(const IndexInput& in) {
  auto index = parse_index(in.text, in.path);
  if (!index) return std::move(index).error();
  if (index->runs.empty()) return input(in.path + ": no run line: not a toyrun batch index");
  Shard s;
  s.path = in.path;
  s.run = index->runs.front();
  for (const IndexRun& r : index->runs) {
    if (r.batch != s.run.batch || r.shard_index != s.run.shard_index ||
        r.shard_count != s.run.shard_count) {
      return input(in.path + ": runs of two batches or shards in one index (batch " + r.batch +
                   " shard " + shard_text(r.shard_index, r.shard_count) + " after batch " +
                   s.run.batch + " shard " + shard_text(s.run.shard_index, s.run.shard_count) +
                   ")");
    }
  }
  s.records = latest_records(*index);
  return s;
}

Status check_same_batch(const Shard& first, const Shard& s) {
  if (s.run.batch != first.run.batch || s.run.shaders != first.run.shaders) {
    return input(s.path + ": batch " + s.run.batch + " of " + std::to_string(s.run.shaders) +
                 " shaders, not the batch of " + first.path + " (" + first.run.batch + " of " +
                 std::to_string(first.run.shaders) + ")");
  }
  if (s.run.shard_count != first.run.shard_count) {
    return input(s.path + ": shard " + shard_text(s.run.shard_index, s.run.shard_count) + ", but " +
                 first.path + " is shard " +
                 shard_text(first.run.shard_index, first.run.shard_count) +
                 ": the shards of one batch have one count");
  }
  return Status::success();
}

void count(MergedIndex& m, const IndexRecord& r) {
  if (r.status == to_string(BatchStatus::kRendered)) ++m.rendered;
  if (r.status == to_string(BatchStatus::kFailed)) ++m.failed;
  if (r.status == to_string(BatchStatus::kTimedOut)) ++m.timed_out;
  if (r.status == to_string(BatchStatus::kCrashed)) ++m.crashed;
}

}  // namespace

int MergedIndex::exit_code() const {
  if (!missing_shards.empty() || unrecorded > 0) return static_cast<int>(ExitCode::kInput);
  if (failed + timed_out + crashed > 0) return static_cast<int>(ExitCode::kBatch);
  return 0;
}

Result<MergedIndex> merge_indexes(const std::vector<IndexInput>& inputs) {
  std::vector<Shard> shards;
  for (const IndexInput& in : inputs) {
    auto s = read_shard(in);
    if (!s) return std::move(s).error();
    if (!shards.empty()) {
      if (Status st = check_same_batch(shards.front(), *s); !st) return std::move(st).error();
    }
    for (const Shard& other : shards) {
      if (other.run.shard_index == s->run.shard_index) {
        return input(s->path + ": shard " + shard_text(s->run.shard_index, s->run.shard_count) +
                     " is " + other.path + "'s too");
      }
    }
    shards.push_back(std::move(s).value());
  }
  if (shards.empty()) return input("report merge: no batch index given");
  std::sort(shards.begin(), shards.end(),
            [](const Shard& a, const Shard& b) { return a.run.shard_index < b.run.shard_index; });
  MergedIndex m;
  m.shard_count = shards.front().run.shard_count;
  m.run = shards.front().run;
  m.run.shard_index = m.run.shard_count = 1;
  m.run.selected = m.run.skipped = 0;
  std::map<std::string, const Shard*> owner;
  for (const Shard& s : shards) {
    m.shards.push_back(s.run.shard_index);
    for (const auto& [name, record] : s.records) {
      auto [it, fresh] = owner.emplace(name, &s);
      if (!fresh) {
        return input(s.path + ": " + name + " is recorded by " + it->second->path + " too");
      }
      m.records.push_back(record);
      count(m, record);
    }
  }
  for (int k = 1; k <= m.shard_count; ++k) {
    if (std::find(m.shards.begin(), m.shards.end(), k) == m.shards.end()) {
      m.missing_shards.push_back(k);
    }
  }
  m.run.selected = static_cast<long long>(m.records.size());
  m.unrecorded = std::max(0LL, m.run.shaders - m.run.selected);
  return m;
}

std::string merged_index_text(const MergedIndex& m) {
  std::string out = index_line(m.run);
  for (const IndexRecord& r : m.records) out += index_line(r);
  return out;
}

std::string merged_index_summary(const MergedIndex& m) {
  char buf[256];
  std::snprintf(buf, sizeof buf,
                "merged %zu of %d shard%s: %lld of %lld shaders: %lld rendered, %lld failed, "
                "%lld timed out, %lld crashed\n",
                m.shards.size(), m.shard_count, m.shard_count == 1 ? "" : "s", m.run.selected,
                m.run.shaders, m.rendered, m.failed, m.timed_out, m.crashed);
  std::string out = buf;
  for (int k : m.missing_shards) {
    out += "shard " + shard_text(k, m.shard_count) + " has no index\n";
  }
  if (m.unrecorded > 0) {
    out +=
        std::to_string(m.unrecorded) + " shader" + (m.unrecorded == 1 ? "" : "s") +
        " of the batch ha" + (m.unrecorded == 1 ? "s" : "ve") +
        " no record (a shard killed before it finished: run it again, resuming from its index)\n";
  }
  return out;
}

}  // namespace toyrun::harness
