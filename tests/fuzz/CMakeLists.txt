# libFuzzer harnesses for the readers (LOCKSTEP_FUZZ=ON with clang; see docs/robustness.md).
foreach(name gltf 3ds case)
  add_executable(fuzz_${name} fuzz_${name}.cpp)
  target_link_libraries(fuzz_${name} PRIVATE lockstep_core)
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
endforeach()
