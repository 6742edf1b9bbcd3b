# Lockstep conformance on GitHub Actions: the suite in 4 shards, merged into one report artefact.
# Copy to .github/workflows/conformance.yml. Each shard runs deploy/run-shard.sh with
# LOCKSTEP_SHARD=<matrix.shard>/4; the merge job runs deploy/merge.sh (tests/test_deploy.py checks
# both commands and that the matrix covers 0..N-1).
name: conformance
on:
  push:
  pull_request:
  schedule:
    - cron: "0 3 * * *"
jobs:
  shard:
    runs-on: ubuntu-latest
    container: debian:12
    strategy:
      fail-fast: false
      matrix:
        shard: [0, 1, 2, 3]
    steps:
      - uses: actions/checkout@v4
      - name: Install dependencies
        run: ./scripts/install-deps.sh
      - name: Build
        run: cmake -S . -B build -DCMAKE_BUILD_TYPE=RelWithDebInfo -DLOCKSTEP_BENCH=OFF -DLOCKSTEP_TESTS=OFF && cmake --build build -j2 --target lockstep
      - name: Run shard
        run: deploy/run-shard.sh
        env:
          LOCKSTEP_SHARD: ${{ matrix.shard }}/4
          LOCKSTEP_OUT: out/conform
      - uses: actions/upload-artifact@v4
        with:
          name: conform-shard-${{ matrix.shard }}
          path: out/conform
  merge:
    needs: shard
    if: ${{ !cancelled() }}
    runs-on: ubuntu-latest
    container: debian:12
    steps:
      - uses: actions/checkout@v4
      - name: Install dependencies
        run: ./scripts/install-deps.sh
      - name: Build
        run: cmake -S . -B build -DCMAKE_BUILD_TYPE=RelWithDebInfo -DLOCKSTEP_BENCH=OFF -DLOCKSTEP_TESTS=OFF && cmake --build build -j2 --target lockstep
      - uses: actions/download-artifact@v4
        with:
          pattern: conform-shard-*
          path: out/conform
          merge-multiple: true
      - name: Merge
        run: deploy/merge.sh
        env:
          LOCKSTEP_OUT: out/conform
      - uses: actions/upload-artifact@v4
        if: always()
        with:
          name: conformance-report
          path: out/conform/report
