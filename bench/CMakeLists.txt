# Benchmarks are not part of `make test`: run `make bench` (or build/bench/lockstep_bench).
add_executable(lockstep_bench bench_frame.cpp)
target_link_libraries(lockstep_bench PRIVATE lockstep_core lockstep_gl lockstep_vk benchmark::benchmark)
