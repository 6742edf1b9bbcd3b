# core: backend-neutral scene, frame, math, image. No GL, Vulkan or window headers (tests/test_core_headers checks).
# 3DS import (core/io/import_3ds.cpp) uses Debian's libassimp-dev (CMake package 'assimp', target assimp::assimp).
find_package(assimp CONFIG REQUIRED)
file(GLOB model_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/models/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/io/*.cpp)
add_library(lockstep_core STATIC
  math.cpp mesh.cpp frame.cpp image.cpp scene.cpp geometry.cpp demo.cpp ff/lighting.cpp ff/primitives.cpp ff/plan.cpp animation.cpp fuzz/fuzz_case.cpp
  ${model_sources})
target_include_directories(lockstep_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(lockstep_core PUBLIC glm::glm PRIVATE PkgConfig::STB nlohmann_json::nlohmann_json assimp::assimp)
target_compile_definitions(lockstep_core PUBLIC GLM_FORCE_CXX17)
