add_executable(lockstep main.cpp cmd_render.cpp cmd_list.cpp cmd_conform.cpp cmd_agreement.cpp cmd_export.cpp cmd_contact.cpp report.cpp)
target_link_libraries(lockstep PRIVATE lockstep_core lockstep_gl lockstep_vk CLI11::CLI11 nlohmann_json::nlohmann_json PkgConfig::STB)
target_compile_definitions(lockstep PRIVATE LOCKSTEP_VERSION="${PROJECT_VERSION}")
install(TARGETS lockstep RUNTIME DESTINATION bin)
