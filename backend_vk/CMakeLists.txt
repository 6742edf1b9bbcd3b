# backend_vk: Vulkan (lavapipe) backend with fixed-function emulation shaders.
add_library(lockstep_vk STATIC vk_api.cpp vk_context.cpp vk_resources.cpp vk_pipeline.cpp vk_backend.cpp vk_util.cpp vk_swapchain.cpp)
target_include_directories(lockstep_vk PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(lockstep_vk PUBLIC lockstep_core lockstep_shaders Vulkan::Vulkan)
# Vulkan structs are zero-initialised as {sType}; the rest of their fields are meant to be zero.
target_compile_options(lockstep_vk PRIVATE -Wno-missing-field-initializers)
