# workers: worker processes and their pool (a crashing or hanging shader is a result, not a dead run), batches
# of shaders in one `toyrun render` (their shards, JSON Lines index and resume), CI shards
# (ci_shard: the variables of GitLab, Kubernetes, Slurm), diagnostics as JSON.
toyrun_library(workers
  SOURCES src/batch.cpp src/batch_index.cpp src/batch_index_merge.cpp src/batch_workers.cpp
          src/ci_shard.cpp src/diagnostics_json.cpp src/json_number.cpp src/worker.cpp
          src/worker_pool.cpp
  PUBLIC toyrun_core nlohmann_json::nlohmann_json
  TESTS src/batch_test.cpp src/batch_index_test.cpp src/json_number_test.cpp src/worker_test.cpp
        src/worker_pool_test.cpp
  TEST_TARGET harness_tests)
