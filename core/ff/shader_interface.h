// core/ff/shader_interface.h — the interface between core's fixed-function plan and the shaders,
// defined once. This file is both C++ and GLSL: it holds only comments and #defines, and is
// included by core/ff/lighting.h and core/ff/plan.h (C++) and by shaders/ff_common.glsl, ff.vert
// and ff.frag (glslangValidator -I<source root>). Changing a value here changes both sides.
#ifndef LOCKSTEP_FF_SHADER_INTERFACE_H
#define LOCKSTEP_FF_SHADER_INTERFACE_H

#define FF_MAX_LIGHTS 8

// Bits of FFUniforms::flags.x
#define FF_FLAG_LIGHTING 1          // GL_LIGHTING
#define FF_FLAG_TWO_SIDE 2          // GL_LIGHT_MODEL_TWO_SIDE
#define FF_FLAG_LOCAL_VIEWER 4      // GL_LIGHT_MODEL_LOCAL_VIEWER
#define FF_FLAG_NORMALIZE 8         // GL_NORMALIZE
#define FF_FLAG_RESCALE 16          // normals multiplied by params.z (Mesa's STATE_NORMAL_SCALE)
#define FF_FLAG_EYE_SPACE 32        // Mesa's _NeedEyeCoords: normals transformed (else lit in object space)
#define FF_FLAG_SHININESS_ZERO 64   // Mesa's material_shininess_is_zero key: degenerate LIT
#define FF_FLAG_VERTEX_COLOR 128    // lighting off: take the mesh's per-vertex colour (else `color`)
#define FF_FLAG_ALPHA_TEST 256      // alpha test on; func in flags.z, 8-bit reference in flags.w
#define FF_FLAG_FLAT 512            // GL_FLAT (informational; the pipeline picks flat varyings)

// Bits of FFLight::kind.x
#define FF_LIGHT_POSITIONAL 1       // w != 0 (Mesa: !light_eyepos3_is_zero)
#define FF_LIGHT_SPOT 2             // cutoff != 180
#define FF_LIGHT_ATTENUATED 4       // attenuation != (1, 0, 0)

// Specialisation constant ids: Mesa's fixed-function program key (ff.vert 0..23, ff.frag 30..34).
#define FF_SPEC_POSITION_FORM 0     // experiments only (LOCKSTEP_VK_POSITION_FORM)
#define FF_SPEC_LIT 2               // GL_LIGHTING
#define FF_SPEC_NUM_LIGHTS 3        // enabled lights, compacted
#define FF_SPEC_KIND0 4             // FFLight::kind.x of light slot 0; slot i is FF_SPEC_KIND0 + i (4..11)
#define FF_SPEC_EYE 12              // _NeedEyeCoords
#define FF_SPEC_TWO_SIDE 13         // two-sided lighting
#define FF_SPEC_LOCAL_VIEWER 14     // local viewer
#define FF_SPEC_NORMALIZE 15        // GL_NORMALIZE
#define FF_SPEC_RESCALE 16          // normal scale (Mesa's rescale branch)
#define FF_SPEC_SHININESS_ZERO 17   // material_shininess_is_zero
#define FF_SPEC_VERTEX_COLOR 18     // lighting off: per-vertex colours
#define FF_SPEC_TEX_MATRIX 21       // texture matrix not identity (Mesa's texmat_enabled)
#define FF_SPEC_POINT_SIZE 22       // > 0: legacy GL point of this integer size
#define FF_SPEC_POLYGON_POINTS 23   // the points are glPolygonMode(GL_POINT) vertices
#define FF_SPEC_FUSED_VIEWPORT 24   // the draw module's viewport mapping is one fused multiply-add (DeviceLimits::fusedViewport; not in FFKey)
#define FF_SPEC_CURRENT_COLOR 30    // lighting off, no colour array: Mesa reads glColor directly
#define FF_SPEC_ALPHA_FUNC 31       // -1: no alpha test, else core::CompareFunc
#define FF_SPEC_TEX_ENV 32          // FF_TEXTURED: 0 GL_MODULATE, 1 GL_REPLACE, 2 GL_DECAL
#define FF_SPEC_EDGE_PASS 33        // FF_EDGE_FLAGS: 1 GL_LINE, 2 GL_POINT pass over split polygons
#define FF_SPEC_FRONT_ONLY 34       // FF_TWO_SIDE: the front colour whatever the facing (zero-area triangles, see core/ff/plan.cpp)
// ff_clip_points.geom (glPolygonMode GL_POINT of triangles that need clipping; its point size is FF_SPEC_POINT_SIZE)
#define FF_SPEC_GS_CULL 40          // GL's glCullFace: bit 0 front, bit 1 back (Mesa's cull stage)
#define FF_SPEC_GS_FACES 41         // the faces whose polygon mode is GL_POINT in this pass: bit 0 front, bit 1 back
#define FF_SPEC_GS_FRONT_CCW 42     // gallium's front_ccw (window y down): glFrontFace(GL_CW)
#define FF_SPEC_GS_TWO_SIDE 43      // the twoside stage runs (lighting with two-sided lighting)
#define FF_SPEC_GS_OFFSET 44        // the offset stage runs (any polygon offset enable; its factors in viewportDepth.zw)
#define FF_SPEC_GS_FUSED 45         // the vertex stage's viewport mapping is one fused multiply-add (DeviceLimits::fusedViewport)

// Interface variants (which varyings exist), OR-ed; each is one compiled module of ff.vert/ff.frag
// with the matching -D (shaders/CMakeLists.txt).
#define FF_VARIANT_FLAT 1           // FF_FLAT: the colours are flat varyings
#define FF_VARIANT_TWO_SIDE 2       // FF_TWO_SIDE: a back colour, picked by gl_FrontFacing
#define FF_VARIANT_TEXTURED 4       // FF_TEXTURED: texture coordinate + sampler (set 1)
#define FF_VARIANT_EDGE_FLAGS 8     // FF_EDGE_FLAGS: corner coordinate + internal-edge mask
#define FF_VARIANT_COUNT 16
#define FF_CLIP_VARIANT_COUNT 16    // FF_CLIP_VIEWPORT modules exist for every variant

// The per-draw uniform block (std140: only vec4 / ivec4 / mat4 members and arrays of them), as
// X-macros: V(type, name) for a member, A(type, name, n) for an array. C++ (core/ff/lighting.h)
// and GLSL (shaders/ff_common.glsl) expand them into FFLight / FFUniforms / FFBlock.
#define FF_LIGHT_MEMBERS(V, A)                                                                      \
    V(vec4, position)    /* positional: eye-space position / w; directional: normalised direction */\
    V(vec4, halfVector)  /* directional, no local viewer: normalize(normalize(P) + eyeZ) */         \
    V(vec4, spot)        /* xyz: normalised spot direction (_NormSpotDirection), w: cos cutoff */   \
    V(vec4, attenuation) /* constant, linear, quadratic, spot exponent (STATE_ATTENUATION) */       \
    A(vec4, ambient, 2)  /* light x material, front / back (STATE_LIGHTPROD) */                     \
    A(vec4, diffuse, 2)                                                                             \
    A(vec4, specular, 2)                                                                            \
    V(ivec4, kind)       /* x: FF_LIGHT_* bits */

#define FF_BLOCK_MEMBERS(V, A)                                                                      \
    V(mat4, mvp)              /* projection * modelview, Mesa's _ModelProjectMatrix (matmul4) */    \
    V(mat4, modelview)                                                                              \
    A(vec4, normalRows, 3)    /* rows of STATE_MODELVIEW_MATRIX_INVTRANS 0..2 */                    \
    A(vec4, sceneColor, 2)    /* front/back: lightmodel ambient * material ambient + emission */    \
    V(vec4, params)           /* x front shininess, y back shininess, z normal scale */             \
    V(ivec4, flags)           /* x FF_FLAG_* bits, y lights, z alpha func, w alpha ref 0..255 */    \
    V(vec4, color)            /* glColor when lighting is off and the mesh has no colours */        \
    V(mat4, texMatrix)        /* GL_TEXTURE matrix (Frame::textureMatrix like Mesa's stack) */      \
    V(vec4, viewport)         /* xy translate, zw scale: window = ndc * scale + translate */        \
    V(vec4, rasterViewport)   /* the same for the Vulkan viewport the draw is recorded with */      \
    V(vec4, pointsViewport)   /* the same for the clip-points passes' viewport (their own) */       \
    V(vec4, viewportDepth)    /* x, y: GL's window z scale, translate; z, w: draw offset stage's units, scale */ \
    A(FFLight, lights, FF_MAX_LIGHTS) /* enabled lights, compacted, in GL index order */

#endif
