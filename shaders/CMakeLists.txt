# shaders: GLSL for backend_vk, compiled to SPIR-V headers at build time (never commit .spv).
# Each stage is compiled in interface variants (core/ff/shader_interface.h FF_VARIANT_*): bit 0
# FF_FLAT, bit 1 FF_TWO_SIDE, bit 2 FF_TEXTURED, bit 3 FF_EDGE_FLAGS; the variant number is part
# of the generated name (ff_vert_5). Extra defines (FF_CLIP_VIEWPORT) make a further family.
set(generated)
set(includes "")
set(deps ${CMAKE_CURRENT_SOURCE_DIR}/ff_common.glsl ${PROJECT_SOURCE_DIR}/core/ff/shader_interface.h)

# lockstep_shader(SRC NAME COUNT [EXTRA_DEFINE...]): variants 0 .. COUNT-1 of SRC as NAME_<v>.h.
function(lockstep_shader src name count)
  math(EXPR last "${count} - 1")
  foreach(variant RANGE ${last})
    set(defines ${ARGN})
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
    set(out ${CMAKE_CURRENT_BINARY_DIR}/${name}_${variant}.h)
    add_custom_command(
      OUTPUT ${out}
      COMMAND ${GLSLANG_VALIDATOR} -V --target-env vulkan1.1 -I${PROJECT_SOURCE_DIR} ${defines} --vn ${name}_${variant}
              --depfile ${CMAKE_CURRENT_BINARY_DIR}/${name}_${variant}.d
              -o ${out} ${CMAKE_CURRENT_SOURCE_DIR}/${src}
      DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${src} ${deps}
      DEPFILE ${CMAKE_CURRENT_BINARY_DIR}/${name}_${variant}.d
      COMMENT "glslangValidator ${src} (${name} variant ${variant})"
      VERBATIM)
    list(APPEND generated ${out})
    string(APPEND includes "#include \"${name}_${variant}.h\"\n")
  endforeach()
  set(generated ${generated} PARENT_SCOPE)
  set(includes "${includes}" PARENT_SCOPE)
endfunction()

lockstep_shader(ff.vert ff_vert 16)
lockstep_shader(ff.frag ff_frag 16)
# Wide lines under a widened Vulkan viewport, clipped at GL's by gl_ClipDistance (with edge flags:
# glPolygonMode(GL_LINE) of split polygons).
lockstep_shader(ff.vert ff_vert_clip 16 -DFF_CLIP_VIEWPORT=1)
# glPolygonMode(GL_POINT) of triangles that need clipping: Mesa's clipper and unfilled stage.
lockstep_shader(ff_clip_points.geom ff_clip_points_geom 16)
# glPolygonMode(GL_LINE) of triangles that need clipping under a viewport smaller than the target:
# the same stages emitting lines, and the fragment stage that replays their perspective correction.
lockstep_shader(ff_clip_points.geom ff_clip_lines_geom 16 -DFF_GS_LINES=1)
lockstep_shader(ff.frag ff_frag_persp 8 -DFF_PERSP_REPLAY=1)
# Lighting off and no colour array: the stages without a colour varying (ff.frag FF_CURRENT_COLOR).
lockstep_shader(ff.frag ff_frag_current 16 -DFF_CURRENT_COLOR=1)
lockstep_shader(ff.vert ff_vert_current 16 -DFF_CURRENT_COLOR=1)
lockstep_shader(ff_textbook.vert ff_textbook_vert_current 16 -DFF_CURRENT_COLOR=1)
# The "textbook" vertex stage (--shader textbook): the GL 2.1 equations written plainly.
lockstep_shader(ff_textbook.vert ff_textbook_vert 16)
lockstep_shader(ff_textbook.vert ff_textbook_vert_clip 16 -DFF_CLIP_VIEWPORT=1)

# One header that includes every generated one (shaders.cpp).
file(GENERATE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/ff_spirv_all.h CONTENT "${includes}")

add_library(lockstep_shaders STATIC shaders.cpp ${generated})
target_include_directories(lockstep_shaders PUBLIC ${PROJECT_SOURCE_DIR} PRIVATE ${CMAKE_CURRENT_BINARY_DIR})
