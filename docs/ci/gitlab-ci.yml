# .gitlab-ci.yml: the golden suite in 4 shards (`parallel: 4` sets CI_NODE_INDEX 1..4 and
# CI_NODE_TOTAL=4, which --shard auto reads), then one merged report.
stages: [test, report]

golden:
  stage: test
  image: debian:12
  parallel: 4
  script:
    - scripts/install-deps.sh
    - cmake -S . -B build && cmake --build build -j2 --target toyrun
    - build/bin/toyrun test --shard auto -q --json golden-$CI_NODE_INDEX.json
  artifacts:
    when: always
    paths:
      - golden-*.json
      - artifacts/golden/

golden-merge:
  stage: report
  image: debian:12
  needs: [golden]
  when: always
  script:
    - scripts/install-deps.sh
    - cmake -S . -B build && cmake --build build -j2 --target toyrun
    - build/bin/toyrun report merge golden-*.json --json golden.json --junit golden.xml
  artifacts:
    when: always
    paths:
      - golden.json
    reports:
      junit: golden.xml
