# Lockstep on Debian 12: builds the `lockstep` command and runs one conformance shard.
#   docker build -f deploy/Dockerfile -t lockstep-conform .
#   docker run --rm -e LOCKSTEP_SHARD=0/4 -v "$PWD/out:/src/out" lockstep-conform
# The shard comes from LOCKSTEP_SHARD (default auto: GitLab or Kubernetes Indexed Job variables);
# the results go to /src/out/conform/shard-<index>/ (see deploy/run-shard.sh, docs/conformance.md).
FROM debian:12
ENV DEBIAN_FRONTEND=noninteractive
RUN apt-get update -qq && apt-get install -y -qq --no-install-recommends ca-certificates git && rm -rf /var/lib/apt/lists/*
WORKDIR /src
COPY scripts/install-deps.sh scripts/install-deps.sh
RUN ./scripts/install-deps.sh && rm -rf /var/lib/apt/lists/*
COPY . /src
RUN cmake -S . -B build -DCMAKE_BUILD_TYPE=RelWithDebInfo -DLOCKSTEP_BENCH=OFF -DLOCKSTEP_TESTS=OFF \
 && cmake --build build -j"$(nproc)" --target lockstep
ENV XDG_RUNTIME_DIR=/tmp/xdg-lockstep LOCKSTEP_OUT=/src/out/conform
ENTRYPOINT ["deploy/run-shard.sh"]
