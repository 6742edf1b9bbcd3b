# Lockstep conformance on GitLab CI: the suite in 4 shards (`parallel: 4` sets CI_NODE_INDEX 1..4
# and CI_NODE_TOTAL=4, which deploy/run-shard.sh reads through `--shard auto`), merged into one
# report artefact. Include it from .gitlab-ci.yml; tests/test_deploy.py runs these commands.
stages: [conform, report]
conform:
  stage: conform
  image: debian:12
  parallel: 4
  script:
    - ./scripts/install-deps.sh
    - cmake -S . -B build -DCMAKE_BUILD_TYPE=RelWithDebInfo -DLOCKSTEP_BENCH=OFF -DLOCKSTEP_TESTS=OFF && cmake --build build -j2 --target lockstep
    - deploy/run-shard.sh
  variables:
    LOCKSTEP_OUT: out/conform
  artifacts:
    when: always
    paths: [out/conform]
report:
  stage: report
  image: debian:12
  needs: [conform]
  when: always
  script:
    - ./scripts/install-deps.sh
    - cmake -S . -B build -DCMAKE_BUILD_TYPE=RelWithDebInfo -DLOCKSTEP_BENCH=OFF -DLOCKSTEP_TESTS=OFF && cmake --build build -j2 --target lockstep
    - deploy/merge.sh
  variables:
    LOCKSTEP_OUT: out/conform
  artifacts:
    when: always
    paths: [out/conform/report]
    reports:
      junit: out/conform/report/junit.xml
