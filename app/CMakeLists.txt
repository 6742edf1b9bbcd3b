add_executable(lockstep main.cpp cmd_render.cpp)
target_link_libraries(lockstep PRIVATE lockstep_core lockstep_gl lockstep_vk CLI11::CLI11)
