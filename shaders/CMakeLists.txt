# shaders: GLSL for backend_vk, compiled to SPIR-V headers at build time (never commit .spv).
# ff.vert and ff.frag are each compiled in 16 interface variants (see ff.frag): bit 0 FF_FLAT,
# bit 1 FF_TWO_SIDE, bit 2 FF_TEXTURED, bit 3 FF_EDGE_FLAGS; the variant number is part of the
# generated name.
set(LOCKSTEP_SHADERS ff.vert ff.frag)
set(generated)
foreach(src ${LOCKSTEP_SHADERS})
  string(REPLACE "." "_" base ${src})            # ff.vert -> ff_vert
  foreach(variant RANGE 15)
    set(defines)
    math(EXPR flat "${variant} & 1")
    math(EXPR twoSide "${variant} & 2")
    math(EXPR textured "${variant} & 4")
    math(EXPR edgeFlags "${variant} & 8")
    if(flat)
      list(APPEND defines -DFF_FLAT=1)
    endif()
    if(twoSide)
      list(APPEND defines -DFF_TWO_SIDE=1)
    endif()
    if(textured)
      list(APPEND defines -DFF_TEXTURED=1)
    endif()
    if(edgeFlags)
      list(APPEND defines -DFF_EDGE_FLAGS=1)
    endif()
    set(name ${base}_${variant})                 # ff_vert_5
    set(out ${CMAKE_CURRENT_BINARY_DIR}/${name}.h)
    add_custom_command(
      OUTPUT ${out}
      COMMAND ${GLSLANG_VALIDATOR} -V --target-env vulkan1.1 -I${PROJECT_SOURCE_DIR} ${defines} --vn ${name}
              --depfile ${CMAKE_CURRENT_BINARY_DIR}/${name}.d
              -o ${out} ${CMAKE_CURRENT_SOURCE_DIR}/${src}
      DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${src} ${CMAKE_CURRENT_SOURCE_DIR}/ff_common.glsl ${PROJECT_SOURCE_DIR}/core/ff/shader_interface.h
      DEPFILE ${CMAKE_CURRENT_BINARY_DIR}/${name}.d
      COMMENT "glslangValidator ${src} (variant ${variant})"
      VERBATIM)
    list(APPEND generated ${out})
  endforeach()
endforeach()

# ff.vert variants 0..7 once more with FF_CLIP_VIEWPORT: wide lines under a widened Vulkan
# viewport, clipped at GL's by gl_ClipDistance (see ff.vert and backend_vk's drawFrame).
foreach(variant RANGE 7)
  set(defines -DFF_CLIP_VIEWPORT=1)
  math(EXPR flat "${variant} & 1")
  math(EXPR twoSide "${variant} & 2")
  math(EXPR textured "${variant} & 4")
  if(flat)
    list(APPEND defines -DFF_FLAT=1)
  endif()
  if(twoSide)
    list(APPEND defines -DFF_TWO_SIDE=1)
  endif()
  if(textured)
    list(APPEND defines -DFF_TEXTURED=1)
  endif()
  set(name ff_vert_clip_${variant})
  set(out ${CMAKE_CURRENT_BINARY_DIR}/${name}.h)
  add_custom_command(
    OUTPUT ${out}
    COMMAND ${GLSLANG_VALIDATOR} -V --target-env vulkan1.1 -I${PROJECT_SOURCE_DIR} ${defines} --vn ${name}
            --depfile ${CMAKE_CURRENT_BINARY_DIR}/${name}.d
            -o ${out} ${CMAKE_CURRENT_SOURCE_DIR}/ff.vert
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/ff.vert ${CMAKE_CURRENT_SOURCE_DIR}/ff_common.glsl ${PROJECT_SOURCE_DIR}/core/ff/shader_interface.h
    DEPFILE ${CMAKE_CURRENT_BINARY_DIR}/${name}.d
    COMMENT "glslangValidator ff.vert (clip-viewport variant ${variant})"
    VERBATIM)
  list(APPEND generated ${out})
endforeach()

add_library(lockstep_shaders STATIC shaders.cpp ${generated})
target_include_directories(lockstep_shaders PUBLIC ${PROJECT_SOURCE_DIR} PRIVATE ${CMAKE_CURRENT_BINARY_DIR})
