// backend_gl/gl_backend.h — the legacy fixed-function OpenGL backend.
//
// Issues the lab manual's GL 1.x calls literally and lets GL compute every matrix, light and
// colour: glMatrixMode, glFrustum / gluPerspective / glOrtho / gluOrtho2D / gluLookAt,
// glTranslated / glRotated / glScaled / glLoadMatrixd / glMultMatrixd, glPushMatrix / glPopMatrix,
// glLightfv, glMaterialfv, ... (see draw() for the exact sequence).
//
// Contexts (gl_context.h): OSMesa or EGL surfaceless, one driver per process. No GL library is
// linked; everything is loaded at run time (gl_api.h), so linking lockstep_gl costs nothing until
// createGlBackend is called.
//
// Target: an FBO of frame.width x frame.height with a GL_RGBA8 colour renderbuffer and a
// GL_DEPTH24_STENCIL8 depth-stencil renderbuffer (re-created when the size changes), dither off.
// OSMesa's own buffer (16x16, drawn y-flipped) is never used for images.
//
// Submission paths (core::Submission), for meshes with mode M and n = vertexCount():
//   Immediate     glBegin(M); per vertex [glNormal3f] [glColor4f] [glTexCoord2f] glVertex4f; glEnd,
//                 following the indices when there are any.
//   ArrayElement  client arrays; glBegin(M); glArrayElement(index or i) per vertex; glEnd.
//   DrawArrays    client arrays; glDrawArrays(M, 0, n). An *indexed* mesh cannot be drawn by
//                 glDrawArrays without changing it, so it is drawn with glDrawElements instead
//                 (exactly the DrawElements path): the vertex stream GL sees stays indexed.
//   DrawElements  client arrays; glDrawElements(M, n, GL_UNSIGNED_INT, indices); a non-indexed
//                 mesh uses glDrawArrays(M, 0, n).
//   BufferObject  GL 1.5 buffers cached per Mesh::id (one GL_ARRAY_BUFFER holding positions,
//                 normals, colours, texcoords back to back, one GL_ELEMENT_ARRAY_BUFFER), then
//                 glDrawElements / glDrawArrays with offsets. A mesh with id 0 is uploaded into
//                 temporary buffers for that draw only.
// Measured on Mesa 22.3.6: the paths agree exactly except for smooth-shaded *indexed* GL_QUADS on
// llvmpipe (osmesa, egl): Immediate and ArrayElement (GL sees no indices) split each quad along
// 0-2, the glDrawElements paths along 1-3. Flat quads, non-indexed quads and triangles agree on
// every path; softpipe and zink split along 1-3 on every path.
// Client arrays: glVertexPointer(4, GL_FLOAT), glNormalPointer(GL_FLOAT), glColorPointer(4,
// GL_FLOAT), glTexCoordPointer(2, GL_FLOAT), enabled for the draw and disabled after it.
// A mesh without normals is drawn with the current normal set to GL's default (0,0,1) by
// glNormal3f, so every path sees the same normal; a mesh without colours with glColor4fv(color).
//
// Errors (all as Status, nothing throws): glGetError after the frame set-up, after each draw
// (naming the draw) and after the frame; a chain deeper than GL_MAX_MODELVIEW_STACK_DEPTH - 1
// (31 on Mesa), a null mesh, out-of-range indices, per-vertex arrays of the wrong length, and a
// target larger than GL_MAX_RENDERBUFFER_SIZE are reported before any call for that draw.
// A backend makes its own context current at the start of each call, so several backends of the
// same driver may live in one process (used from one thread at a time).
#pragma once
#include <memory>
#include <string_view>

#include "core/backend.h"
#include "core/math.h"
#include "core/trace.h"

namespace lockstep::backend_gl {

enum class GlDriver {
    OSMesa,    // "osmesa": OSMesa on llvmpipe (GALLIUM_DRIVER left as the environment has it)
    Softpipe,  // "softpipe": OSMesa with GALLIUM_DRIVER=softpipe
    Egl,       // "egl": EGL surfaceless (EGL_MESA_platform_surfaceless), desktop GL compatibility
    Zink,      // "zink": EGL with Mesa's GL-on-Vulkan (on lavapipe); fails unless GL_RENDERER says zink
};

const char* glDriverName(GlDriver d);                            // "osmesa", "softpipe", "egl", "zink"
core::Status parseGlDriver(std::string_view name, GlDriver& out);  // error lists the valid names

class GlBackend : public core::Backend {
public:
    ~GlBackend() override;
    GlBackend(const GlBackend&) = delete;
    GlBackend& operator=(const GlBackend&) = delete;

    std::string_view name() const override { return "gl"; }
    // api = "OpenGL " + GL_VERSION, renderer = GL_RENDERER, driver = glDriverName(driver).
    core::DeviceInfo device() const override;
    // Per frame, literally:
    //   bind FBO; glDisable(GL_DITHER); glDisable(GL_COLOR_MATERIAL); glViewport(effectiveViewport);
    //   glDepthRange; glClearColor; glClearDepth; glDepthMask(GL_TRUE) (glClear obeys the mask the
    //   last draw left); glClear(COLOR | DEPTH);
    //   glMatrixMode(GL_PROJECTION); glLoadIdentity; projection ops;
    //   glMatrixMode(GL_TEXTURE); glLoadIdentity; textureMatrix ops; glMatrixMode(GL_MODELVIEW);
    //   glLightModelfv(AMBIENT); glLightModeli(LOCAL_VIEWER, TWO_SIDE);
    //   per light i: glDisable(GL_LIGHTi), or glEnable; glLoadIdentity; light.modelview ops;
    //     glLightfv AMBIENT, DIFFUSE, SPECULAR, POSITION, SPOT_DIRECTION; glLightf SPOT_EXPONENT,
    //     SPOT_CUTOFF, CONSTANT/LINEAR/QUADRATIC_ATTENUATION;
    //   glLoadIdentity; view ops;
    //   per draw: glPopMatrix down to the common prefix of the pushed chain and the draw's chain
    //     (levels equal in node name and ops), glPushMatrix + ops per new level; render state
    //     (incl. glEnable/glDisable(GL_POLYGON_OFFSET_FILL/LINE/POINT) + glPolygonOffset(factor,
    //     units) when one is on; textured draws: glEnable(GL_TEXTURE_2D), glBindTexture (first use
    //     of a Texture::id: glGenTextures, glTexImage2D(GL_RGBA8, GL_RGBA, GL_UNSIGNED_BYTE) and
    //     glTexParameteri min/mag filter and wrap s/t), glTexEnvi(GL_TEXTURE_ENV_MODE), and
    //     glTexCoord2f(0, 0) when the mesh has no texcoords; else glDisable(GL_TEXTURE_2D));
    //     materials (GL_FRONT_AND_BACK when front == back, else GL_FRONT and GL_BACK); vertices;
    //   glPopMatrix for every level still pushed; glFinish.
    core::Status draw(const core::Frame& frame) override;
    // glPixelStorei(GL_PACK_ALIGNMENT, 1); glReadPixels of the whole target, colour as
    // GL_RGBA / GL_UNSIGNED_BYTE, depth as GL_DEPTH_COMPONENT / GL_UNSIGNED_INT converted by
    // core::depthFromUnorm24(v >> 8); rows flipped to top-to-bottom. Error before any draw().
    core::Status readback(core::Image& out) override;
    // issue = draw() up to glFinish, wait = glFinish, copy = both glReadPixels, convert = flip + depth.
    bool lastTiming(core::FrameTiming& out) const override;

    // Records every GL/GLU call from now on into `trace` (null stops recording). Not owned.
    void setTrace(core::Trace* trace);

    // Matrix parity: glMatrixMode(GL_PROJECTION or GL_MODELVIEW); glLoadIdentity; `ops` literally;
    // glGetFloatv(GL_PROJECTION_MATRIX or GL_MODELVIEW_MATRIX) into `out` (column-major, as glm).
    core::Status evaluateOps(const core::Ops& ops, bool projection, core::Mat4& out);
    // The same, read back as the manual does, with glGetDoublev (column-major).
    core::Status evaluateOpsDouble(const core::Ops& ops, bool projection, double out[16]);

    GlDriver driver() const;

    // Experiment (`lockstep bench --configs osmesa-model+flush`): a glFlush once the draws issued
    // so far hold half the frame's vertices (frames of 3000 or more), the GL counterpart of the
    // Vulkan backend's two submissions. Off by default: the manual's frame ends with one glFinish.
    void setMidFrameFlush(bool on);

private:
    struct Impl;
    explicit GlBackend(std::unique_ptr<Impl> impl);
    std::unique_ptr<Impl> impl_;
    friend core::Status createGlBackend(GlDriver, std::unique_ptr<GlBackend>&, core::Trace*);
};

// Creates the context (loading the driver's libraries on first use in the process), loads the
// function table and picks the FBO entry points (GL 3.0 / ARB_framebuffer_object, else
// EXT_framebuffer_object). Errors name the driver and what failed. With `trace`, the set-up
// calls (context creation, entry-point lookups, glGetString ...) are recorded there in phase
// Setup and the backend keeps recording into it (as setTrace(trace)).
core::Status createGlBackend(GlDriver driver, std::unique_ptr<GlBackend>& out, core::Trace* trace = nullptr);

}  // namespace lockstep::backend_gl
