include(GoogleTest)

# CPU-only unit tests.
add_executable(lockstep_unit_tests test_math.cpp test_image.cpp test_scene.cpp test_geometry.cpp test_core_headers.cpp
  test_models.cpp test_animation.cpp test_gltf.cpp test_3ds.cpp test_ff_primitives.cpp test_ff_plan.cpp test_fuzz_case.cpp test_fused_mad.cpp)
# Exact float transforms: no step may be fused (GNU C++ contracts a * b + c by default).
set_source_files_properties(test_fused_mad.cpp PROPERTIES COMPILE_OPTIONS -ffp-contract=off)
target_link_libraries(lockstep_unit_tests PRIVATE lockstep_core GTest::gtest_main)
# Tests that use ../shared/testdata find it through LOCKSTEP_TESTDATA (default: beside the checkout)
# and skip with a message when it is absent.
set(LOCKSTEP_DEFAULT_TESTDATA "${PROJECT_SOURCE_DIR}/../shared/testdata")
target_compile_definitions(lockstep_unit_tests PRIVATE LOCKSTEP_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  LOCKSTEP_DEFAULT_TESTDATA="${LOCKSTEP_DEFAULT_TESTDATA}")
gtest_discover_tests(lockstep_unit_tests DISCOVERY_TIMEOUT 60)

# Both backends in one binary. One GL driver per process (see docs/design-notes.md), chosen by
# LOCKSTEP_GL_DRIVER; the suite runs once per driver that CI has.
add_executable(lockstep_parity_tests test_parity.cpp test_matrix_parity.cpp test_model_parity.cpp test_file_parity.cpp parity_cases.cpp)
target_link_libraries(lockstep_parity_tests PRIVATE lockstep_core lockstep_gl lockstep_vk GTest::gtest_main)
target_compile_definitions(lockstep_parity_tests PRIVATE LOCKSTEP_TEST_OUTPUT="${CMAKE_BINARY_DIR}/test-output"
  LOCKSTEP_DEFAULT_TESTDATA="${LOCKSTEP_DEFAULT_TESTDATA}")
set(_env "XDG_RUNTIME_DIR=${CMAKE_BINARY_DIR}/xdg-runtime")
file(MAKE_DIRECTORY ${CMAKE_BINARY_DIR}/xdg-runtime)
gtest_discover_tests(lockstep_parity_tests TEST_PREFIX "osmesa." DISCOVERY_TIMEOUT 120
  PROPERTIES ENVIRONMENT "LOCKSTEP_GL_DRIVER=osmesa;${_env}")
gtest_discover_tests(lockstep_parity_tests TEST_PREFIX "egl." DISCOVERY_TIMEOUT 120
  PROPERTIES ENVIRONMENT "LOCKSTEP_GL_DRIVER=egl;${_env}")

# The Vulkan backend under the validation layer's best-practices checks (all cases, all models).
add_executable(lockstep_vk_bp_tests test_vk_best_practices.cpp)
target_link_libraries(lockstep_vk_bp_tests PRIVATE lockstep_core lockstep_vk GTest::gtest_main)
target_compile_definitions(lockstep_vk_bp_tests PRIVATE LOCKSTEP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(lockstep_vk_bp_tests TEST_PREFIX "vk." DISCOVERY_TIMEOUT 60 PROPERTIES ENVIRONMENT "${_env}")

# A frame cut into several Vulkan submissions renders what one submission does (models, generated frames).
add_executable(lockstep_vk_resource_tests test_vk_resources.cpp)
target_link_libraries(lockstep_vk_resource_tests PRIVATE lockstep_core lockstep_vk GTest::gtest_main)
gtest_discover_tests(lockstep_vk_resource_tests TEST_PREFIX "vk." DISCOVERY_TIMEOUT 60 PROPERTIES ENVIRONMENT "${_env}")

add_executable(lockstep_vk_submission_tests test_vk_submissions.cpp)
target_link_libraries(lockstep_vk_submission_tests PRIVATE lockstep_core lockstep_vk GTest::gtest_main)
gtest_discover_tests(lockstep_vk_submission_tests TEST_PREFIX "vk." DISCOVERY_TIMEOUT 60 PROPERTIES ENVIRONMENT "${_env}")

# Every model at many times and both control extremes at 512x512 (one GL driver: OSMesa).
add_executable(lockstep_sweep_tests test_model_sweep.cpp ${PROJECT_SOURCE_DIR}/app/diagnose.cpp)
target_link_libraries(lockstep_sweep_tests PRIVATE lockstep_core lockstep_gl lockstep_vk GTest::gtest_main)
gtest_discover_tests(lockstep_sweep_tests TEST_PREFIX "sweep." DISCOVERY_TIMEOUT 120
  PROPERTIES ENVIRONMENT "LOCKSTEP_GL_DRIVER=osmesa;${_env}")

# The command line as a user meets it: exit codes and messages.
add_test(NAME cli COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_cli.sh $<TARGET_FILE:lockstep> ${CMAKE_BINARY_DIR}/test-output/cli)
set_tests_properties(cli PROPERTIES ENVIRONMENT "${_env}")

# Conformance cases: one ctest entry per case file and GL driver (`lockstep conform FILE`). The
# sanitizer build (tests/sanitize/run.sh) runs the same cases as one entry per section folder and
# driver (`lockstep conform DIR`): a conform process and its worker cost seconds to start under
# ASan, and per file that was 61 % of the sanitized suite's time (docs/robustness.md).
file(GLOB_RECURSE case_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cases/*.json)
list(FILTER case_files EXCLUDE REGEX "expectations\\.json$")
if(LOCKSTEP_SANITIZE)
  set(case_sources)
  foreach(f ${case_files})
    get_filename_component(dir ${f} DIRECTORY)
    list(APPEND case_sources ${dir})
  endforeach()
  list(REMOVE_DUPLICATES case_sources)
else()
  set(case_sources ${case_files})
endif()
foreach(f ${case_sources})
  file(RELATIVE_PATH rel ${CMAKE_CURRENT_SOURCE_DIR}/cases ${f})
  string(REGEX REPLACE "\\.json$" "" rel ${rel})
  foreach(driver osmesa egl)
    add_test(NAME case.${driver}.${rel}
             COMMAND lockstep conform --gl-driver ${driver} --jobs 1 --expectations ${CMAKE_CURRENT_SOURCE_DIR}/cases/expectations.json ${f})
    set_tests_properties(case.${driver}.${rel} PROPERTIES ENVIRONMENT "${_env}")
  endforeach()
endforeach()
add_test(NAME lint.cases COMMAND lockstep lint ${CMAKE_CURRENT_SOURCE_DIR}/cases)

# The fuzzer on two classes its default stream reaches rarely (clipped polygon-mode edges and points):
# `lockstep fuzz --focus` draws only the frames that have every named feature, and exits 1 on any
# disagreement (it writes the shrunk case into test-output/fuzz-*). Agreement, not memory: not in
# the sanitizer build.
if(NOT LOCKSTEP_SANITIZE)
  foreach(focus "line_mode_clipped;polygon-mode:GL_LINE;clip:reaches-outside;viewport:sub-rectangle"
                "point_mode_smooth;polygon-mode:GL_POINT;color:per-vertex;projection:frustum")
    list(GET focus 0 fname)
    list(SUBLIST focus 1 -1 features)
    set(fargs)
    foreach(f ${features})
      list(APPEND fargs --focus ${f})
    endforeach()
    add_test(NAME fuzz.focus.${fname}
             COMMAND lockstep fuzz --seed 11 --count 24 --quiet ${fargs} --out ${CMAKE_BINARY_DIR}/test-output/fuzz-${fname})
    set_tests_properties(fuzz.focus.${fname} PROPERTIES ENVIRONMENT "${_env}")
  endforeach()
endif()

# The cases on a simulated CPU without FMA (Mesa's GALLIUM_OVERRIDE_CPU_CAPS=sse4.1 clears AVX and
# FMA for llvmpipe and lavapipe, and backend_vk reads it too): llvmpipe's window mapping is then a
# product and a sum, which ff.vert's legacy points and the clip-points geometry stage must follow.
# Agreement, not memory: not in the sanitizer build.
if(NOT LOCKSTEP_SANITIZE)
  add_test(NAME conform.no-fma COMMAND lockstep conform ${CMAKE_CURRENT_SOURCE_DIR}/cases --jobs 2)
  set_tests_properties(conform.no-fma PROPERTIES ENVIRONMENT "GALLIUM_OVERRIDE_CPU_CAPS=sse4.1;${_env}")
endif()

# The viewer's window-free state: camera [C], key bindings, scripts, the Frame it builds.
add_executable(lockstep_viewer_tests test_camera.cpp test_viewer.cpp)
target_link_libraries(lockstep_viewer_tests PRIVATE lockstep_viewer lockstep_core GTest::gtest_main)
gtest_discover_tests(lockstep_viewer_tests TEST_PREFIX "viewer." DISCOVERY_TIMEOUT 60)

# `lockstep view` in a window under a private Xvfb (test_viewer_xvfb.sh starts and stops it):
# the window's pictures for gl, vk and split against offscreen renders of the same Frame.
if(LOCKSTEP_VIEWER)
  add_executable(lockstep_viewer_window_tests test_viewer_window.cpp)
  target_link_libraries(lockstep_viewer_window_tests PRIVATE lockstep_viewer lockstep_core lockstep_gl lockstep_vk GTest::gtest_main)
  target_include_directories(lockstep_viewer_window_tests PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_definitions(lockstep_viewer_window_tests PRIVATE LOCKSTEP_TEST_OUTPUT="${CMAKE_BINARY_DIR}/test-output"
    LOCKSTEP_BIN="$<TARGET_FILE:lockstep>")
  add_dependencies(lockstep_viewer_window_tests lockstep)
  add_test(NAME viewer.window COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_viewer_xvfb.sh $<TARGET_FILE:lockstep_viewer_window_tests>
           --gtest_filter=-ViewerWindowManaged.*)
  set_tests_properties(viewer.window PROPERTIES ENVIRONMENT "LOCKSTEP_GL_DRIVER=osmesa;${_env}" TIMEOUT 120)
  # Minimising needs a window manager (twm, from install-deps): the same Xvfb with twm running.
  add_test(NAME viewer.window_managed COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_viewer_xvfb.sh --wm
           $<TARGET_FILE:lockstep_viewer_window_tests> --gtest_filter=ViewerWindowManaged.*)
  set_tests_properties(viewer.window_managed PROPERTIES ENVIRONMENT "LOCKSTEP_GL_DRIVER=osmesa;${_env}" TIMEOUT 120)
  add_test(NAME viewer.cli COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_viewer_cli.sh $<TARGET_FILE:lockstep> ${CMAKE_BINARY_DIR}/test-output/viewer-cli)
  set_tests_properties(viewer.cli PROPERTIES ENVIRONMENT "${_env}")
endif()
# `lockstep conform` at scale: selections, statuses, baselines, timeouts, interrupts, shards (docs/conformance.md).
add_test(NAME conform COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_conform.sh $<TARGET_FILE:lockstep> ${CMAKE_BINARY_DIR}/test-output/conform ${PROJECT_SOURCE_DIR})
set_tests_properties(conform PROPERTIES ENVIRONMENT "${_env}")
# deploy/: the Kubernetes Job, the GitHub workflow and the scripts they run, run here as N shards and merged.
add_test(NAME deploy COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_deploy.py $<TARGET_FILE:lockstep> ${CMAKE_BINARY_DIR}/test-output/deploy ${PROJECT_SOURCE_DIR})
set_tests_properties(deploy PROPERTIES ENVIRONMENT "${_env}")
# `lockstep render --bisect`: the first divergent draw of a frame that disagrees, nothing for one that agrees.
add_test(NAME render_bisect COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_render_bisect.sh $<TARGET_FILE:lockstep> ${CMAKE_BINARY_DIR}/test-output/render-bisect)
set_tests_properties(render_bisect PROPERTIES ENVIRONMENT "${_env}")
# The malformed-input corpus (tests/malformed/generate.py): each input's exact exit code and stderr.
add_test(NAME malformed COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/malformed/run.sh $<TARGET_FILE:lockstep> ${CMAKE_BINARY_DIR}/test-output/malformed)
set_tests_properties(malformed PROPERTIES ENVIRONMENT "${_env}")
# The conformance runner's pure parts (statuses, retries, baselines, shards, JSON errors): CPU only.
add_executable(lockstep_conform_unit_tests test_conform_unit.cpp ${PROJECT_SOURCE_DIR}/app/baseline.cpp ${PROJECT_SOURCE_DIR}/app/conform_json.cpp
  ${PROJECT_SOURCE_DIR}/app/conform_shard.cpp ${PROJECT_SOURCE_DIR}/app/report.cpp)
target_link_libraries(lockstep_conform_unit_tests PRIVATE lockstep_core nlohmann_json::nlohmann_json GTest::gtest_main)
gtest_discover_tests(lockstep_conform_unit_tests DISCOVERY_TIMEOUT 60)

# The Vulkan trace holds every call GFXReconstruct captures (skips without gfxreconstruct).
add_test(NAME trace.vk_gfxr COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_vk_trace_gfxr.py $<TARGET_FILE:lockstep> ${CMAKE_BINARY_DIR}/test-output/vk-gfxr)
set_tests_properties(trace.vk_gfxr PROPERTIES SKIP_RETURN_CODE 77)
# docs/seed-to-code.md against ../shared/SEED.md (skipped when SEED.md is not beside the checkout).
add_test(NAME seed_to_code COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_seed_to_code.py ${PROJECT_SOURCE_DIR})
set_tests_properties(seed_to_code PROPERTIES SKIP_RETURN_CODE 77)
# `lockstep explain CASE`: the manual's section, real GL calls, the Vulkan mechanisms, the agreement; bad input exits 2.
add_test(NAME explain COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_explain.sh $<TARGET_FILE:lockstep> ${CMAKE_BINARY_DIR}/test-output/explain ${PROJECT_SOURCE_DIR})
set_tests_properties(explain PROPERTIES ENVIRONMENT "${_env}")
# `lockstep trace`: golden GL traces of two cases (exact; regenerate as test_trace_golden.sh says),
# the desk fan's GL calls against apitrace under EGL (skipped without apitrace), and the command line.
add_test(NAME trace.golden COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_trace_golden.sh $<TARGET_FILE:lockstep> ${CMAKE_BINARY_DIR}/test-output/trace-golden ${PROJECT_SOURCE_DIR})
add_test(NAME trace.apitrace COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_trace_apitrace.sh $<TARGET_FILE:lockstep> ${CMAKE_BINARY_DIR}/test-output/trace-apitrace)
add_test(NAME trace.cli COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_trace_cli.sh $<TARGET_FILE:lockstep> ${CMAKE_BINARY_DIR}/test-output/trace-cli ${PROJECT_SOURCE_DIR})
set_tests_properties(trace.golden trace.apitrace trace.cli PROPERTIES ENVIRONMENT "${_env}")
set_tests_properties(trace.apitrace PROPERTIES SKIP_RETURN_CODE 77)

# `lockstep bench --quick`: every configuration produces numbers (results.json checked).
add_test(NAME bench.quick COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_bench_quick.sh $<TARGET_FILE:lockstep> ${CMAKE_BINARY_DIR}/test-output/bench-quick)
set_tests_properties(bench.quick PROPERTIES ENVIRONMENT "${_env}" TIMEOUT 120 RUN_SERIAL TRUE)
# The children's side of perf's control fifos (render-only profiles, scripts/perf-profile.sh), with a stand-in for perf.
add_test(NAME bench.perf_control COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_bench_perf_control.py $<TARGET_FILE:lockstep> ${CMAKE_BINARY_DIR}/test-output/bench-perf-control)
set_tests_properties(bench.perf_control PROPERTIES ENVIRONMENT "${_env}" TIMEOUT 120)
# The soak, short: frames on both backends, the viewer's loop, conform rounds in one process; RSS flat (scripts/soak.sh is the long one).
add_test(NAME soak COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_soak.sh $<TARGET_FILE:lockstep> ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR}/test-output/soak)
set_tests_properties(soak PROPERTIES ENVIRONMENT "LOCKSTEP_GL_DRIVER=osmesa;${_env}" TIMEOUT 240)
# The sanitizer build (tests/sanitize/run.sh) runs 2-3 times slower: the tests with their own timeout get three times it.
if(LOCKSTEP_SANITIZE)
  set_tests_properties(bench.quick bench.perf_control PROPERTIES TIMEOUT 360)
  if(LOCKSTEP_VIEWER)
    set_tests_properties(viewer.window PROPERTIES TIMEOUT 360)
  endif()
endif()
# The bench report's statistics (paired ratios, fits, the super-linear rule) on made-up results: CPU only.
add_executable(lockstep_bench_report_tests test_bench_report.cpp ${PROJECT_SOURCE_DIR}/bench/report.cpp)
target_include_directories(lockstep_bench_report_tests PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(lockstep_bench_report_tests PRIVATE lockstep_core nlohmann_json::nlohmann_json GTest::gtest_main)
gtest_discover_tests(lockstep_bench_report_tests TEST_PREFIX "bench." DISCOVERY_TIMEOUT 60)
