# shaders: GLSL for backend_vk, compiled to SPIR-V headers at build time (never commit .spv).
set(LOCKSTEP_SHADERS ff.vert ff.frag)
set(generated)
foreach(src ${LOCKSTEP_SHADERS})
  string(REPLACE "." "_" name ${src})            # ff.vert -> ff_vert
  set(out ${CMAKE_CURRENT_BINARY_DIR}/${name}.h)
  add_custom_command(
    OUTPUT ${out}
    COMMAND ${GLSLANG_VALIDATOR} -V --target-env vulkan1.1 --vn ${name}
            --depfile ${CMAKE_CURRENT_BINARY_DIR}/${name}.d
            -o ${out} ${CMAKE_CURRENT_SOURCE_DIR}/${src}
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${src} ${CMAKE_CURRENT_SOURCE_DIR}/ff_common.glsl
    DEPFILE ${CMAKE_CURRENT_BINARY_DIR}/${name}.d
    COMMENT "glslangValidator ${src}"
    VERBATIM)
  list(APPEND generated ${out})
endforeach()

add_library(lockstep_shaders STATIC shaders.cpp ${generated})
target_include_directories(lockstep_shaders PUBLIC ${PROJECT_SOURCE_DIR} PRIVATE ${CMAKE_CURRENT_BINARY_DIR})
