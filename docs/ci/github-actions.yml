# .github/workflows/golden.yml: the golden suite in 4 shards, then one merged report.
# GitHub sets no shard index: the matrix value is passed as --shard K/N (N = the list's length).
name: golden
on: [push, pull_request]
jobs:
  golden:
    runs-on: ubuntu-latest
    container: debian:12
    strategy:
      fail-fast: false
      matrix:
        shard: [1, 2, 3, 4]
    steps:
      - uses: actions/checkout@v4
      - run: scripts/install-deps.sh
      - run: cmake -S . -B build && cmake --build build -j2 --target toyrun
      - run: build/bin/toyrun test --shard ${{ matrix.shard }}/4 -q --json golden-${{ matrix.shard }}.json
      - uses: actions/upload-artifact@v4
        if: always()
        with:
          name: golden-shard-${{ matrix.shard }}
          path: |
            golden-${{ matrix.shard }}.json
            artifacts/golden/
  merge:
    needs: golden
    if: always()
    runs-on: ubuntu-latest
    container: debian:12
    steps:
      - uses: actions/checkout@v4
      - run: scripts/install-deps.sh
      - run: cmake -S . -B build && cmake --build build -j2 --target toyrun
      - uses: actions/download-artifact@v4
        with:
          pattern: golden-shard-*
          merge-multiple: true
      - run: build/bin/toyrun report merge golden-*.json --json golden.json --junit golden.xml
      - uses: actions/upload-artifact@v4
        if: always()
        with:
          name: golden-report
          path: |
            golden.json
            golden.xml
