# core: backend-neutral scene, frame, math, image. No GL, Vulkan or window headers (tests/test_core_headers checks).
add_library(lockstep_core STATIC
  math.cpp mesh.cpp frame.cpp image.cpp scene.cpp geometry.cpp demo.cpp ff_lighting.cpp)
target_include_directories(lockstep_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(lockstep_core PUBLIC glm::glm PRIVATE PkgConfig::STB)
target_compile_definitions(lockstep_core PUBLIC GLM_FORCE_CXX17)
