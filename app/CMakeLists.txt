add_executable(lockstep main.cpp cmd_render.cpp cmd_list.cpp cmd_conform.cpp cmd_agreement.cpp cmd_export.cpp cmd_contact.cpp report.cpp
  cmd_fuzz.cpp cmd_digest.cpp diagnose.cpp)
target_link_libraries(lockstep PRIVATE lockstep_core lockstep_gl lockstep_vk CLI11::CLI11 nlohmann_json::nlohmann_json PkgConfig::STB)
target_compile_definitions(lockstep PRIVATE LOCKSTEP_VERSION="${PROJECT_VERSION}")
install(TARGETS lockstep RUNTIME DESTINATION bin)
target_sources(lockstep PRIVATE cmd_info.cpp cmd_anim.cpp animation_run.cpp)
target_sources(lockstep PRIVATE cmd_explain.cpp)
# The viewer: window-free state (app/viewer, also linked by the tests) and the window (cmd_view.cpp).
add_library(lockstep_viewer STATIC viewer/camera.cpp viewer/view_state.cpp viewer/script.cpp viewer/split.cpp)
target_include_directories(lockstep_viewer PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(lockstep_viewer PUBLIC lockstep_core)
if(LOCKSTEP_VIEWER)
  pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
  add_library(lockstep_tutor STATIC viewer/tutor.cpp)
  target_link_libraries(lockstep_tutor PUBLIC lockstep_viewer PRIVATE PkgConfig::IMGUI)
  target_sources(lockstep PRIVATE cmd_view.cpp viewer/tutor_window.cpp)
  # Vulkan's create-info structs are initialised as in backend_vk: {sType}, the rest zero.
  set_source_files_properties(viewer/tutor_window.cpp PROPERTIES COMPILE_OPTIONS -Wno-missing-field-initializers)
  target_link_libraries(lockstep PRIVATE lockstep_tutor PkgConfig::IMGUI ${CMAKE_DL_LIBS})
  # ImGui's OpenGL2 backend in a module of its own, loaded by `view --backend gl` only
  # (app/viewer/imgui_gl2_module.cpp says why): beside the executable, and installed in lib/lockstep.
  add_library(lockstep_imgui_gl2 MODULE viewer/imgui_gl2_module.cpp)
  set_target_properties(lockstep_imgui_gl2 PROPERTIES PREFIX "lib" OUTPUT_NAME lockstep_imgui_gl2 CXX_VISIBILITY_PRESET hidden)
  target_link_libraries(lockstep_imgui_gl2 PRIVATE PkgConfig::IMGUI OpenGL::OpenGL)
  target_link_options(lockstep_imgui_gl2 PRIVATE -Wl,-Bsymbolic -Wl,--exclude-libs,ALL -Wl,--no-undefined -Wl,--no-as-needed)
  add_dependencies(lockstep lockstep_imgui_gl2)
  install(TARGETS lockstep_imgui_gl2 LIBRARY DESTINATION lib/lockstep)
  target_compile_definitions(lockstep PRIVATE LOCKSTEP_VIEWER=1)
  target_link_libraries(lockstep PRIVATE lockstep_viewer glfw)
endif()
# `lockstep conform`: worker processes, baselines, shards, suites (docs/conformance.md).
target_sources(lockstep PRIVATE baseline.cpp conform_json.cpp conform_pool.cpp conform_shard.cpp conform_suite.cpp conform_worker.cpp)
# The first divergent draw, shared by `conform --bisect` and `render --bisect`.
target_sources(lockstep PRIVATE bisect.cpp)
# The run block of a conformance report names the commit (read again at run time when the tree is there).
execute_process(COMMAND git -C ${PROJECT_SOURCE_DIR} describe --always --dirty --tags OUTPUT_VARIABLE LOCKSTEP_GIT_DESCRIBE
  OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT LOCKSTEP_GIT_DESCRIBE)
  set(LOCKSTEP_GIT_DESCRIBE "unknown")
endif()
target_compile_definitions(lockstep PRIVATE LOCKSTEP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# Only the file that reads the commit (commitDescribe, its fallback) gets it, so that a new commit recompiles that one and not all of app/.
set_source_files_properties(cmd_conform.cpp PROPERTIES COMPILE_DEFINITIONS LOCKSTEP_GIT_DESCRIBE="${LOCKSTEP_GIT_DESCRIBE}")
target_sources(lockstep PRIVATE cmd_trace.cpp trace_format.cpp)
# `lockstep bench`: child process per configuration, workloads and report (docs/bench.md).
target_sources(lockstep PRIVATE cmd_bench.cpp ${PROJECT_SOURCE_DIR}/bench/workloads.cpp ${PROJECT_SOURCE_DIR}/bench/report.cpp)
# `lockstep soak`: thousands of frames in one process, memory sampled (docs/robustness.md).
target_sources(lockstep PRIVATE cmd_soak.cpp)
