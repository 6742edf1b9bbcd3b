# backend_gl: legacy fixed-function OpenGL. Links no GL library: OSMesa / EGL and GLU are dlopened
# at run time (one GL implementation per process, see gl_context.h); only their headers are used.
add_library(lockstep_gl STATIC gl_api.cpp gl_context.cpp gl_backend.cpp gl_window.cpp)
target_link_libraries(lockstep_gl PUBLIC lockstep_core PRIVATE ${CMAKE_DL_LIBS})
