include(GoogleTest)

# CPU-only unit tests.
add_executable(lockstep_unit_tests test_math.cpp test_image.cpp test_scene.cpp test_geometry.cpp test_core_headers.cpp)
target_link_libraries(lockstep_unit_tests PRIVATE lockstep_core GTest::gtest_main)
target_compile_definitions(lockstep_unit_tests PRIVATE LOCKSTEP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(lockstep_unit_tests DISCOVERY_TIMEOUT 60)

# Both backends in one binary. One GL driver per process (see docs/design-notes.md), chosen by
# LOCKSTEP_GL_DRIVER; the suite runs once per driver that CI has.
add_executable(lockstep_parity_tests test_parity.cpp test_matrix_parity.cpp parity_cases.cpp)
target_link_libraries(lockstep_parity_tests PRIVATE lockstep_core lockstep_gl lockstep_vk GTest::gtest_main)
target_compile_definitions(lockstep_parity_tests PRIVATE LOCKSTEP_TEST_OUTPUT="${CMAKE_BINARY_DIR}/test-output")
set(_env "XDG_RUNTIME_DIR=${CMAKE_BINARY_DIR}/xdg-runtime")
file(MAKE_DIRECTORY ${CMAKE_BINARY_DIR}/xdg-runtime)
gtest_discover_tests(lockstep_parity_tests TEST_PREFIX "osmesa." DISCOVERY_TIMEOUT 120
  PROPERTIES ENVIRONMENT "LOCKSTEP_GL_DRIVER=osmesa;${_env}")
gtest_discover_tests(lockstep_parity_tests TEST_PREFIX "egl." DISCOVERY_TIMEOUT 120
  PROPERTIES ENVIRONMENT "LOCKSTEP_GL_DRIVER=egl;${_env}")

# The command line as a user meets it: exit codes and messages.
add_test(NAME cli COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_cli.sh $<TARGET_FILE:lockstep> ${CMAKE_BINARY_DIR}/test-output/cli)
set_tests_properties(cli PROPERTIES ENVIRONMENT "${_env}")
