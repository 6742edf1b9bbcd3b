// backend_gl/gl_backend.cpp — the frame, issued as the manual's GL calls.
#include "backend_gl/gl_backend.h"

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <unordered_map>
#include <unordered_set>
#include <vector>

#include "backend_gl/gl_api.h"
#include "backend_gl/gl_context.h"
#include "core/ff/plan.h"

namespace lockstep::backend_gl {

using core::Status;

const char* glDriverName(GlDriver d) {
    switch (d) {
    case GlDriver::OSMesa: return "osmesa";
    case GlDriver::Softpipe: return "softpipe";
    case GlDriver::Egl: return "egl";
    case GlDriver::Zink: return "zink";
    }
    return "?";
}

Status parseGlDriver(std::string_view name, GlDriver& out) {
    for (GlDriver d : {GlDriver::OSMesa, GlDriver::Softpipe, GlDriver::Egl, GlDriver::Zink})
        if (name == glDriverName(d)) {
            out = d;
            return {};
        }
    return Status::error("backend_gl: unknown GL driver '" + std::string(name) + "' (valid: osmesa, softpipe, egl, zink)");
}

namespace {

GLenum glMode(core::Prim p) {
    switch (p) {
    case core::Prim::Points: return GL_POINTS;
    case core::Prim::Lines: return GL_LINES;
    case core::Prim::LineLoop: return GL_LINE_LOOP;
    case core::Prim::LineStrip: return GL_LINE_STRIP;
    case core::Prim::Triangles: return GL_TRIANGLES;
    case core::Prim::TriangleStrip: return GL_TRIANGLE_STRIP;
    case core::Prim::TriangleFan: return GL_TRIANGLE_FAN;
    case core::Prim::Quads: return GL_QUADS;
    case core::Prim::QuadStrip: return GL_QUAD_STRIP;
    case core::Prim::Polygon: return GL_POLYGON;
    }
    return GL_TRIANGLES;
}

GLenum glCompare(core::CompareFunc f) {
    switch (f) {
    case core::CompareFunc::Never: return GL_NEVER;
    case core::CompareFunc::Less: return GL_LESS;
    case core::CompareFunc::Equal: return GL_EQUAL;
    case core::CompareFunc::LessEqual: return GL_LEQUAL;
    case core::CompareFunc::Greater: return GL_GREATER;
    case core::CompareFunc::NotEqual: return GL_NOTEQUAL;
    case core::CompareFunc::GreaterEqual: return GL_GEQUAL;
    case core::CompareFunc::Always: return GL_ALWAYS;
    }
    return GL_ALWAYS;
}

GLenum glFactor(core::BlendFactor f) {
    switch (f) {
    case core::BlendFactor::Zero: return GL_ZERO;
    case core::BlendFactor::One: return GL_ONE;
    case core::BlendFactor::SrcAlpha: return GL_SRC_ALPHA;
    case core::BlendFactor::OneMinusSrcAlpha: return GL_ONE_MINUS_SRC_ALPHA;
    case core::BlendFactor::DstAlpha: return GL_DST_ALPHA;
    case core::BlendFactor::OneMinusDstAlpha: return GL_ONE_MINUS_DST_ALPHA;
    case core::BlendFactor::SrcColor: return GL_SRC_COLOR;
    case core::BlendFactor::OneMinusSrcColor: return GL_ONE_MINUS_SRC_COLOR;
    case core::BlendFactor::DstColor: return GL_DST_COLOR;
    case core::BlendFactor::OneMinusDstColor: return GL_ONE_MINUS_DST_COLOR;
    }
    return GL_ONE;
}

GLenum glPolygon(core::PolygonMode m) {
    switch (m) {
    case core::PolygonMode::Fill: return GL_FILL;
    case core::PolygonMode::Line: return GL_LINE;
    case core::PolygonMode::Point: return GL_POINT;
    }
    return GL_FILL;
}

GLint glFilter(core::Texture::Filter f) { return f == core::Texture::Filter::Nearest ? GL_NEAREST : GL_LINEAR; }

GLint glWrap(core::Texture::Wrap w) {
    switch (w) {
    case core::Texture::Wrap::Repeat: return GL_REPEAT;
    case core::Texture::Wrap::ClampToEdge: return GL_CLAMP_TO_EDGE;
    case core::Texture::Wrap::MirroredRepeat: return GL_MIRRORED_REPEAT;
    }
    return GL_REPEAT;
}

GLint glTexEnvMode(core::TexEnv e) {
    switch (e) {
    case core::TexEnv::Modulate: return GL_MODULATE;
    case core::TexEnv::Replace: return GL_REPLACE;
    case core::TexEnv::Decal: return GL_DECAL;
    }
    return GL_MODULATE;
}

GLenum glCull(core::CullMode m) {
    switch (m) {
    case core::CullMode::Front: return GL_FRONT;
    case core::CullMode::FrontAndBack: return GL_FRONT_AND_BACK;
    default: return GL_BACK;
    }
}

bool sameOps(const core::Ops& a, const core::Ops& b) {
    if (a.size() != b.size()) return false;
    for (std::size_t i = 0; i < a.size(); ++i)
        if (a[i].kind != b[i].kind || a[i].v != b[i].v) return false;
    return true;
}

bool sameLevel(const core::NodeXform& a, const core::NodeXform& b) { return a.node == b.node && sameOps(a.ops, b.ops); }

bool sameMaterial(const core::Material& a, const core::Material& b) {
    return a.ambient == b.ambient && a.diffuse == b.diffuse && a.specular == b.specular && a.emission == b.emission &&
           a.shininess == b.shininess;
}

const char* submissionLabel(core::Submission s) {
    switch (s) {
    case core::Submission::Immediate: return "immediate";
    case core::Submission::ArrayElement: return "glArrayElement";
    case core::Submission::DrawArrays: return "glDrawArrays";
    case core::Submission::DrawElements: return "glDrawElements";
    case core::Submission::BufferObject: return "buffer objects";
    }
    return "?";
}

using core::ff::drawLabel;

void* loadProc(void* user, const char* name) { return static_cast<GlContext*>(user)->proc(name); }

int majorVersion(const char* version) { return version ? std::atoi(version) : 0; }

bool hasExtension(const char* list, const char* word) {
    if (!list) return false;
    const std::size_t n = std::strlen(word);
    for (const char* p = list; (p = std::strstr(p, word)); p += n)
        if ((p == list || p[-1] == ' ') && (p[n] == ' ' || p[n] == '\0')) return true;
    return false;
}

}  // namespace

struct GlBackend::Impl {
    struct MeshBuffers {
        GLuint vbo = 0, ibo = 0;
        std::size_t normals = 0, colors = 0, texcoords = 0;  // byte offsets in vbo (positions at 0)
    };
    // Where the vertex arrays come from: client memory or offsets into a bound buffer.
    struct ArraySource {
        const void* positions;
        const void* normals;
        const void* colors;
        const void* texcoords;
        const void* indices;
    };

    GlDriver driver = GlDriver::OSMesa;
    std::unique_ptr<GlContext> ctx;
    Gl gl;
    core::DeviceInfo info;
    GLint maxStack = 32, maxRenderbuffer = 0;
    bool midFrameFlush = false;  // setMidFrameFlush()
    static constexpr std::size_t kMidFrameFlushVertices = 3000;  // smaller frames are not cut (as backend_vk's kSplitIndices)
    GLuint fbo = 0, colorRb = 0, depthRb = 0;
    int targetW = 0, targetH = 0;
    bool drawn = false;
    core::FrameTiming timing;  // of the last draw() / readback()
    std::unordered_map<core::MeshId, MeshBuffers> buffers;
    std::unordered_map<std::uint64_t, GLuint> textures;  // by core::Texture::id
    GLuint tempTexture = 0;                              // a texture with id 0, for one draw
    // Last frame that drew each mesh id (checked once, when first seen) and texture id. The caches
    // drop what no frame drew for kKeepFrames, so long runs over many frames do not grow.
    static constexpr std::uint64_t kKeepFrames = 64;
    std::unordered_map<core::MeshId, std::uint64_t> meshFrame;
    std::unordered_map<std::uint64_t, std::uint64_t> textureFrame;
    std::uint64_t frameNo = 0;
    std::vector<const core::NodeXform*> pushed;
    std::vector<std::uint8_t> staging;

    ~Impl() {
        gl.setTrace(nullptr);
        if (ctx) ctx->trace = nullptr;
        if (!ctx || !ctx->makeCurrent().ok()) return;
        for (auto& [id, b] : buffers) deleteBuffers(b);
        for (auto& [id, t] : textures) gl.DeleteTextures(1, &t);
        if (fbo) gl.DeleteFramebuffers(1, &fbo);
        if (colorRb) gl.DeleteRenderbuffers(1, &colorRb);
        if (depthRb) gl.DeleteRenderbuffers(1, &depthRb);
    }

    void deleteBuffers(MeshBuffers& b) {
        if (b.vbo) gl.DeleteBuffers(1, &b.vbo);
        if (b.ibo) gl.DeleteBuffers(1, &b.ibo);
        b.vbo = b.ibo = 0;
    }

    Status check(const std::string& where) {
        return checkLazy([&] { return where; });
    }
    // check() whose message `where()` is built only when GL reports an error (once per draw).
    template <typename Where>
    Status checkLazy(const Where& where) {
        const GLenum e = gl.GetError();
        if (e == GL_NO_ERROR) return {};
        std::string msg = "backend_gl: " + where() + ": " + glErrorName(e);
        for (int i = 0; i < 8; ++i) {  // drain, so the next frame starts clean
            const GLenum more = gl.GetError();
            if (more == GL_NO_ERROR) break;
            msg += ", " + glErrorName(more);
        }
        return Status::error(msg);
    }

    void issue(const core::Op& op) {
        const auto& v = op.v;
        switch (op.kind) {
        case core::OpKind::LoadIdentity: gl.LoadIdentity(); break;
        case core::OpKind::Frustum: gl.Frustum(v[0], v[1], v[2], v[3], v[4], v[5]); break;
        case core::OpKind::Perspective: gl.Perspective(v[0], v[1], v[2], v[3]); break;
        case core::OpKind::Ortho: gl.Ortho(v[0], v[1], v[2], v[3], v[4], v[5]); break;
        case core::OpKind::Ortho2D: gl.Ortho2D(v[0], v[1], v[2], v[3]); break;
        case core::OpKind::LookAt: gl.LookAt(v[0], v[1], v[2], v[3], v[4], v[5], v[6], v[7], v[8]); break;
        case core::OpKind::Translate: gl.Translated(v[0], v[1], v[2]); break;
        case core::OpKind::Rotate: gl.Rotated(v[0], v[1], v[2], v[3]); break;
        case core::OpKind::Scale: gl.Scaled(v[0], v[1], v[2]); break;
        case core::OpKind::LoadMatrix: gl.LoadMatrixd(v.data()); break;
        case core::OpKind::MultMatrix: gl.MultMatrixd(v.data()); break;
        }
    }
    void issue(const core::Ops& ops) {
        for (const core::Op& op : ops) issue(op);
    }

    Status ensureTarget(int w, int h) {
        if (fbo && w == targetW && h == targetH) return {};
        core::TracePhaseScope setup(gl.trace(), core::TracePhase::Setup);  // kept across frames
        if (fbo) gl.DeleteFramebuffers(1, &fbo);
        if (colorRb) gl.DeleteRenderbuffers(1, &colorRb);
        if (depthRb) gl.DeleteRenderbuffers(1, &depthRb);
        fbo = colorRb = depthRb = 0;
        targetW = targetH = 0;
        gl.GenFramebuffers(1, &fbo);
        gl.BindFramebuffer(GL_FRAMEBUFFER, fbo);
        gl.GenRenderbuffers(1, &colorRb);
        gl.BindRenderbuffer(GL_RENDERBUFFER, colorRb);
        gl.RenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, w, h);
        gl.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, colorRb);
        gl.GenRenderbuffers(1, &depthRb);
        gl.BindRenderbuffer(GL_RENDERBUFFER, depthRb);
        gl.RenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH24_STENCIL8, w, h);
        gl.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depthRb);
        gl.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_STENCIL_ATTACHMENT, GL_RENDERBUFFER, depthRb);
        gl.BindRenderbuffer(GL_RENDERBUFFER, 0);
        const GLenum status = gl.CheckFramebufferStatus(GL_FRAMEBUFFER);
        LOCKSTEP_TRY(check("creating the " + std::to_string(w) + "x" + std::to_string(h) + " FBO"));
        if (status != GL_FRAMEBUFFER_COMPLETE) {
            char b[16];
            std::snprintf(b, sizeof b, "0x%04X", status);
            return Status::error("backend_gl: FBO " + std::to_string(w) + "x" + std::to_string(h) +
                                 " (GL_RGBA8 + GL_DEPTH24_STENCIL8) is incomplete: status " + b);
        }
        targetW = w;
        targetH = h;
        return {};
    }

    // core::ff::checkMesh (the checks backend_vk makes too), once per mesh id.
    template <typename Label>
    Status validate(const core::Mesh& m, const Label& label) {
        if (m.id != 0) {
            auto it = meshFrame.find(m.id);
            if (it != meshFrame.end()) { it->second = frameNo; return {}; }
        }
        if (Status st = core::ff::checkMesh(m); !st) return Status::error("backend_gl: " + label() + ": " + st.message());
        if (m.id != 0) meshFrame.emplace(m.id, frameNo);
        return {};
    }

    // After a finished frame: buffer objects and textures that no frame drew for kKeepFrames.
    void evict() {
        if (++frameNo <= kKeepFrames) return;
        const std::uint64_t before = frameNo - kKeepFrames;
        for (auto it = meshFrame.begin(); it != meshFrame.end();) {
            if (it->second >= before) { ++it; continue; }
            if (auto b = buffers.find(it->first); b != buffers.end()) {
                deleteBuffers(b->second);
                buffers.erase(b);
            }
            it = meshFrame.erase(it);
        }
        for (auto it = textureFrame.begin(); it != textureFrame.end();) {
            if (it->second >= before) { ++it; continue; }
            if (auto t = textures.find(it->first); t != textures.end()) {
                gl.DeleteTextures(1, &t->second);
                textures.erase(t);
            }
            it = textureFrame.erase(it);
        }
    }

    MeshBuffers upload(const core::Mesh& m) {
        MeshBuffers b;
        const std::size_t pos = m.positions.size() * sizeof(glm::vec4);
        const std::size_t nrm = m.normals.size() * sizeof(glm::vec3);
        const std::size_t col = m.colors.size() * sizeof(glm::vec4);
        const std::size_t tex = m.texcoords.size() * sizeof(glm::vec2);
        b.normals = pos;
        b.colors = pos + nrm;
        b.texcoords = pos + nrm + col;
        staging.resize(pos + nrm + col + tex);
        if (pos) std::memcpy(staging.data(), m.positions.data(), pos);
        if (nrm) std::memcpy(staging.data() + b.normals, m.normals.data(), nrm);
        if (col) std::memcpy(staging.data() + b.colors, m.colors.data(), col);
        if (tex) std::memcpy(staging.data() + b.texcoords, m.texcoords.data(), tex);
        gl.GenBuffers(1, &b.vbo);
        gl.BindBuffer(GL_ARRAY_BUFFER, b.vbo);
        gl.BufferData(GL_ARRAY_BUFFER, GLsizeiptr(staging.size()), staging.data(), GL_STATIC_DRAW);
        gl.BindBuffer(GL_ARRAY_BUFFER, 0);
        if (!m.indices.empty()) {
            gl.GenBuffers(1, &b.ibo);
            gl.BindBuffer(GL_ELEMENT_ARRAY_BUFFER, b.ibo);
            gl.BufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(m.indices.size() * sizeof(std::uint32_t)), m.indices.data(),
                          GL_STATIC_DRAW);
            gl.BindBuffer(GL_ELEMENT_ARRAY_BUFFER, 0);
        }
        return b;
    }

    void enableArrays(const core::Mesh& m, const ArraySource& s) {
        gl.EnableClientState(GL_VERTEX_ARRAY);
        gl.VertexPointer(4, GL_FLOAT, 0, s.positions);
        if (!m.normals.empty()) {
            gl.EnableClientState(GL_NORMAL_ARRAY);
            gl.NormalPointer(GL_FLOAT, 0, s.normals);
        }
        if (!m.colors.empty()) {
            gl.EnableClientState(GL_COLOR_ARRAY);
            gl.ColorPointer(4, GL_FLOAT, 0, s.colors);
        }
        if (!m.texcoords.empty()) {
            gl.EnableClientState(GL_TEXTURE_COORD_ARRAY);
            gl.TexCoordPointer(2, GL_FLOAT, 0, s.texcoords);
        }
    }
    void disableArrays(const core::Mesh& m) {
        gl.DisableClientState(GL_VERTEX_ARRAY);
        if (!m.normals.empty()) gl.DisableClientState(GL_NORMAL_ARRAY);
        if (!m.colors.empty()) gl.DisableClientState(GL_COLOR_ARRAY);
        if (!m.texcoords.empty()) gl.DisableClientState(GL_TEXTURE_COORD_ARRAY);
    }

    // glDrawElements when indexed, else glDrawArrays, with arrays from `s`.
    void drawArraysOrElements(const core::Mesh& m, const ArraySource& s) {
        const GLenum mode = glMode(m.mode);
        enableArrays(m, s);
        if (m.indices.empty())
            gl.DrawArrays(mode, 0, GLsizei(m.positions.size()));
        else
            gl.DrawElements(mode, GLsizei(m.indices.size()), GL_UNSIGNED_INT, s.indices);
        disableArrays(m);
    }

    void submit(const core::Mesh& m, core::Submission path) {
        const GLenum mode = glMode(m.mode);
        const std::size_t n = m.vertexCount();
        const bool indexed = !m.indices.empty();
        const ArraySource client{m.positions.data(), m.normals.data(), m.colors.data(), m.texcoords.data(), m.indices.data()};
        switch (path) {
        case core::Submission::Immediate:
            gl.Begin(mode);
            for (std::size_t k = 0; k < n; ++k) {
                const std::size_t i = indexed ? m.indices[k] : k;
                if (!m.normals.empty()) gl.Normal3f(m.normals[i].x, m.normals[i].y, m.normals[i].z);
                if (!m.colors.empty()) gl.Color4f(m.colors[i].r, m.colors[i].g, m.colors[i].b, m.colors[i].a);
                if (!m.texcoords.empty()) gl.TexCoord2f(m.texcoords[i].s, m.texcoords[i].t);
                gl.Vertex4f(m.positions[i].x, m.positions[i].y, m.positions[i].z, m.positions[i].w);
            }
            gl.End();
            break;
        case core::Submission::ArrayElement:
            enableArrays(m, client);
            gl.Begin(mode);
            for (std::size_t k = 0; k < n; ++k) gl.ArrayElement(GLint(indexed ? m.indices[k] : k));
            gl.End();
            disableArrays(m);
            break;
        case core::Submission::DrawArrays:    // indexed meshes: glDrawElements (see gl_backend.h)
        case core::Submission::DrawElements:  // non-indexed meshes: glDrawArrays
            drawArraysOrElements(m, client);
            break;
        case core::Submission::BufferObject: {
            MeshBuffers temp;
            MeshBuffers* b = &temp;
            if (m.id != 0) {
                auto it = buffers.find(m.id);
                if (it == buffers.end()) {
                    core::TracePhaseScope setup(gl.trace(), core::TracePhase::Setup);  // cached across frames
                    it = buffers.emplace(m.id, upload(m)).first;
                }
                b = &it->second;
            } else {
                temp = upload(m);
            }
            auto off = [](std::size_t o) { return reinterpret_cast<const void*>(o); };
            gl.BindBuffer(GL_ARRAY_BUFFER, b->vbo);
            if (b->ibo) gl.BindBuffer(GL_ELEMENT_ARRAY_BUFFER, b->ibo);
            drawArraysOrElements(m, ArraySource{off(0), off(b->normals), off(b->colors), off(b->texcoords), off(0)});
            gl.BindBuffer(GL_ARRAY_BUFFER, 0);
            if (b->ibo) gl.BindBuffer(GL_ELEMENT_ARRAY_BUFFER, 0);
            if (m.id == 0) deleteBuffers(temp);
            break;
        }
        }
    }

    template <typename Label>
    Status validateTexture(const core::Texture& t, const Label& label) {
        if (Status st = core::ff::checkTexture(t); !st) return Status::error("backend_gl: " + label() + ": " + st.message());
        return {};
    }

    // glGenTextures + glTexImage2D(GL_RGBA8) + its filter and wrap parameters, cached per Texture::id
    // (id 0: a temporary texture, deleted after the draw). Leaves the texture bound.
    void bindTexture(const core::Texture& t) {
        if (t.id != 0) {
            textureFrame[t.id] = frameNo;
            auto it = textures.find(t.id);
            if (it != textures.end()) {
                gl.BindTexture(GL_TEXTURE_2D, it->second);
                return;
            }
        }
        // A cached texture is set-up work; a temporary one belongs to the frame.
        core::TracePhaseScope setup(t.id != 0 ? gl.trace() : nullptr, core::TracePhase::Setup);
        GLuint name = 0;
        gl.GenTextures(1, &name);
        gl.BindTexture(GL_TEXTURE_2D, name);
        gl.PixelStorei(GL_UNPACK_ALIGNMENT, 1);
        gl.TexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, t.width, t.height, 0, GL_RGBA, GL_UNSIGNED_BYTE, t.rgba.data());
        gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, glFilter(t.minFilter));  // no mipmaps
        gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, glFilter(t.magFilter));
        gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, glWrap(t.wrapS));
        gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, glWrap(t.wrapT));
        if (t.id != 0) textures.emplace(t.id, name);
        else tempTexture = name;
    }

    void materials(GLenum face, const core::Material& m) {
        gl.Materialfv(face, GL_AMBIENT, &m.ambient[0]);
        gl.Materialfv(face, GL_DIFFUSE, &m.diffuse[0]);
        gl.Materialfv(face, GL_SPECULAR, &m.specular[0]);
        gl.Materialfv(face, GL_EMISSION, &m.emission[0]);
        gl.Materialf(face, GL_SHININESS, m.shininess);
    }

    void enable(GLenum cap, bool on) { on ? gl.Enable(cap) : gl.Disable(cap); }

    void state(const core::Draw& d) {
        const core::RenderState& s = d.state;
        enable(GL_DEPTH_TEST, s.depthTest);
        gl.DepthFunc(glCompare(s.depthFunc));
        gl.DepthMask(s.depthMask ? GL_TRUE : GL_FALSE);
        enable(GL_CULL_FACE, s.cull != core::CullMode::None);
        if (s.cull != core::CullMode::None) gl.CullFace(glCull(s.cull));
        gl.FrontFace(s.frontFace == core::FrontFace::CCW ? GL_CCW : GL_CW);
        gl.ShadeModel(s.shadeModel == core::ShadeModel::Smooth ? GL_SMOOTH : GL_FLAT);
        enable(GL_LIGHTING, s.lighting);
        enable(GL_NORMALIZE, s.normalize);
        enable(GL_RESCALE_NORMAL, s.rescaleNormal);
        enable(GL_BLEND, s.blend);
        if (s.blend) gl.BlendFunc(glFactor(s.blendSrc), glFactor(s.blendDst));
        enable(GL_ALPHA_TEST, s.alphaTest);
        if (s.alphaTest) gl.AlphaFunc(glCompare(s.alphaFunc), s.alphaRef);
        gl.PointSize(s.pointSize);
        gl.LineWidth(s.lineWidth);
        if (s.polygonFront == s.polygonBack) {
            gl.PolygonMode(GL_FRONT_AND_BACK, glPolygon(s.polygonFront));
        } else {
            gl.PolygonMode(GL_FRONT, glPolygon(s.polygonFront));
            gl.PolygonMode(GL_BACK, glPolygon(s.polygonBack));
        }
        enable(GL_POLYGON_OFFSET_FILL, s.polygonOffsetFill);
        enable(GL_POLYGON_OFFSET_LINE, s.polygonOffsetLine);
        enable(GL_POLYGON_OFFSET_POINT, s.polygonOffsetPoint);
        if (s.polygonOffsetFill || s.polygonOffsetLine || s.polygonOffsetPoint)
            gl.PolygonOffset(s.polygonOffsetFactor, s.polygonOffsetUnits);
        if (d.texture) {
            gl.Enable(GL_TEXTURE_2D);
            bindTexture(*d.texture);
            gl.TexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, glTexEnvMode(d.texEnv));
            if (d.mesh->texcoords.empty()) gl.TexCoord2f(core::ff::kCurrentTexcoord.s, core::ff::kCurrentTexcoord.t);  // for every path
        } else {
            gl.Disable(GL_TEXTURE_2D);
        }
        if (sameMaterial(d.front, d.back)) {
            materials(GL_FRONT_AND_BACK, d.front);
        } else {
            materials(GL_FRONT, d.front);
            materials(GL_BACK, d.back);
        }
        if (d.mesh->colors.empty()) gl.Color4fv(&s.color[0]);
        if (d.mesh->normals.empty()) gl.Normal3f(core::ff::kCurrentNormal.x, core::ff::kCurrentNormal.y, core::ff::kCurrentNormal.z);  // GL's initial normal
    }

    void lights(const core::Frame& f) {
        const core::LightModel& lm = f.lightModel;
        gl.LightModelfv(GL_LIGHT_MODEL_AMBIENT, &lm.ambient[0]);
        gl.LightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, lm.localViewer ? GL_TRUE : GL_FALSE);
        gl.LightModeli(GL_LIGHT_MODEL_TWO_SIDE, lm.twoSide ? GL_TRUE : GL_FALSE);
        for (int i = 0; i < 8; ++i) {
            const core::Light& l = f.lights[std::size_t(i)];
            const GLenum id = GLenum(GL_LIGHT0 + i);
            if (!l.enabled) {
                gl.Disable(id);
                continue;
            }
            gl.Enable(id);
            gl.LoadIdentity();
            issue(l.modelview);
            gl.Lightfv(id, GL_AMBIENT, &l.ambient[0]);
            gl.Lightfv(id, GL_DIFFUSE, &l.diffuse[0]);
            gl.Lightfv(id, GL_SPECULAR, &l.specular[0]);
            gl.Lightfv(id, GL_POSITION, &l.position[0]);
            gl.Lightfv(id, GL_SPOT_DIRECTION, &l.spotDirection[0]);
            gl.Lightf(id, GL_SPOT_EXPONENT, l.spotExponent);
            gl.Lightf(id, GL_SPOT_CUTOFF, l.spotCutoff);
            gl.Lightf(id, GL_CONSTANT_ATTENUATION, l.constantAttenuation);
            gl.Lightf(id, GL_LINEAR_ATTENUATION, l.linearAttenuation);
            gl.Lightf(id, GL_QUADRATIC_ATTENUATION, l.quadraticAttenuation);
        }
    }

    void popAll() {
        while (!pushed.empty()) {
            gl.PopMatrix();
            pushed.pop_back();
        }
    }

    Status draws(const core::Frame& f) {
        // setMidFrameFlush(): vertices of the frame, and of the draws before draw i (0 = no flush due).
        std::size_t total = 0, done = 0;
        if (midFrameFlush)
            for (const core::Draw& d : f.draws) total += d.mesh ? d.mesh->vertexCount() : 0;
        if (total < kMidFrameFlushVertices) total = 0;
        for (std::size_t i = 0; i < f.draws.size(); ++i) {
            const core::Draw& d = f.draws[i];
            if (total && done * 2 >= total) {
                gl.Flush();
                total = 0;
            }
            if (total && d.mesh) done += d.mesh->vertexCount();
            auto label = [&] { return drawLabel(i, d); };  // built only for a message
            if (core::Trace* t = gl.trace()) t->beginNode(d.name);  // the draw's calls, chain pops and pushes included
            if (!d.mesh) return Status::error("backend_gl: " + label() + " has no mesh");
            if (d.chain.size() > std::size_t(maxStack - 1))
                return Status::error("backend_gl: " + label() + ": node chain has " + std::to_string(d.chain.size()) +
                                     " levels; GL's modelview stack holds " + std::to_string(maxStack) +
                                     " matrices, so at most " + std::to_string(maxStack - 1) + " levels can be pushed over the view");
            LOCKSTEP_TRY(validate(*d.mesh, label));
            if (d.texture) LOCKSTEP_TRY(validateTexture(*d.texture, label));
            std::size_t common = 0;
            while (common < pushed.size() && common < d.chain.size() && sameLevel(*pushed[common], d.chain[common])) ++common;
            while (pushed.size() > common) {
                gl.PopMatrix();
                pushed.pop_back();
            }
            for (std::size_t j = common; j < d.chain.size(); ++j) {
                gl.PushMatrix();
                issue(d.chain[j].ops);
                pushed.push_back(&d.chain[j]);
            }
            state(d);
            submit(*d.mesh, d.submission);
            if (tempTexture) {
                gl.DeleteTextures(1, &tempTexture);
                tempTexture = 0;
            }
            LOCKSTEP_TRY(checkLazy([&] { return label() + " (mesh '" + d.mesh->name + "', " + submissionLabel(d.submission) + ")"; }));
            if (core::Trace* t = gl.trace()) t->endNode();
        }
        return {};
    }
};

GlBackend::GlBackend(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
GlBackend::~GlBackend() = default;

core::DeviceInfo GlBackend::device() const { return impl_->info; }
GlDriver GlBackend::driver() const { return impl_->driver; }
void GlBackend::setMidFrameFlush(bool on) { impl_->midFrameFlush = on; }
void GlBackend::setTrace(core::Trace* trace) {
    impl_->gl.setTrace(trace);
    if (impl_->ctx) impl_->ctx->trace = trace;
}

namespace {
double msSince(std::chrono::steady_clock::time_point t0) {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}
}  // namespace

bool GlBackend::lastTiming(core::FrameTiming& out) const {
    out = impl_->timing;
    return true;
}

Status GlBackend::draw(const core::Frame& f) {
    Impl& m = *impl_;
    Gl& gl = m.gl;
    const auto t0 = std::chrono::steady_clock::now();
    m.timing.issueMs = m.timing.waitMs = -1;
    if (f.width <= 0 || f.height <= 0 || f.width > m.maxRenderbuffer || f.height > m.maxRenderbuffer)
        return Status::error("backend_gl: frame size " + std::to_string(f.width) + "x" + std::to_string(f.height) +
                             " is outside 1.." + std::to_string(m.maxRenderbuffer) + " (GL_MAX_RENDERBUFFER_SIZE)");
    gl.newFrame();
    if (core::Trace* t = gl.trace()) t->endNode();
    LOCKSTEP_TRY(m.ctx->makeCurrent());
    m.drawn = false;
    LOCKSTEP_TRY(m.ensureTarget(f.width, f.height));

    // --- target and clear ---
    gl.BindFramebuffer(GL_FRAMEBUFFER, m.fbo);
    gl.Disable(GL_DITHER);
    gl.Disable(GL_COLOR_MATERIAL);
    const core::Viewport vp = f.effectiveViewport();
    gl.Viewport(vp.x, vp.y, vp.width, vp.height);
    gl.DepthRange(f.depthNear, f.depthFar);
    gl.ClearColor(f.clearColor.r, f.clearColor.g, f.clearColor.b, f.clearColor.a);
    gl.ClearDepth(f.clearDepth);
    gl.DepthMask(GL_TRUE);  // glClear honours the depth mask left by the previous frame
    gl.Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

    // --- projection, lights, camera ---
    gl.MatrixMode(GL_PROJECTION);
    gl.LoadIdentity();
    m.issue(f.projection);
    gl.MatrixMode(GL_TEXTURE);
    gl.LoadIdentity();
    m.issue(f.textureMatrix);
    gl.MatrixMode(GL_MODELVIEW);
    m.lights(f);
    gl.LoadIdentity();
    m.issue(f.view);
    LOCKSTEP_TRY(m.check("frame set-up (viewport, projection, lights, view)"));

    // --- draws, on the matrix stack ---
    m.pushed.clear();
    Status s = m.draws(f);
    if (core::Trace* t = gl.trace()) t->endNode();
    m.popAll();
    LOCKSTEP_TRY(s);
    m.timing.issueMs = msSince(t0);
    const auto t1 = std::chrono::steady_clock::now();
    gl.Finish();
    m.timing.waitMs = msSince(t1);
    LOCKSTEP_TRY(m.check("end of frame"));
    m.drawn = true;
    m.evict();
    return {};
}

Status GlBackend::readback(core::Image& out) {
    Impl& m = *impl_;
    Gl& gl = m.gl;
    if (!m.drawn) return Status::error("backend_gl: readback before a successful draw()");
    const auto t0 = std::chrono::steady_clock::now();
    m.timing.copyMs = m.timing.convertMs = -1;
    LOCKSTEP_TRY(m.ctx->makeCurrent());
    const int w = m.targetW, h = m.targetH;
    std::vector<std::uint8_t> rgba(std::size_t(w) * h * 4);
    std::vector<std::uint32_t> depth(std::size_t(w) * h);
    gl.BindFramebuffer(GL_FRAMEBUFFER, m.fbo);
    gl.PixelStorei(GL_PACK_ALIGNMENT, 1);
    gl.ReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
    gl.ReadPixels(0, 0, w, h, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, depth.data());
    LOCKSTEP_TRY(m.check("glReadPixels"));
    m.timing.copyMs = msSince(t0);
    const auto t1 = std::chrono::steady_clock::now();
    core::imageFromBottomUp(w, h, rgba.data(), depth.data(), 8, out);  // GL rows are bottom-to-top
    m.timing.convertMs = msSince(t1);
    return {};
}

Status GlBackend::evaluateOps(const core::Ops& ops, bool projection, core::Mat4& out) {
    Impl& m = *impl_;
    LOCKSTEP_TRY(m.ctx->makeCurrent());
    m.gl.MatrixMode(projection ? GL_PROJECTION : GL_MODELVIEW);
    m.gl.LoadIdentity();
    m.issue(ops);
    GLfloat v[16];
    m.gl.GetFloatv(projection ? GL_PROJECTION_MATRIX : GL_MODELVIEW_MATRIX, v);
    LOCKSTEP_TRY(m.check(std::string("evaluateOps (") + (projection ? "GL_PROJECTION" : "GL_MODELVIEW") + ")"));
    std::memcpy(&out[0][0], v, sizeof v);
    return {};
}

Status GlBackend::evaluateOpsDouble(const core::Ops& ops, bool projection, double out[16]) {
    Impl& m = *impl_;
    LOCKSTEP_TRY(m.ctx->makeCurrent());
    m.gl.MatrixMode(projection ? GL_PROJECTION : GL_MODELVIEW);
    m.gl.LoadIdentity();
    m.issue(ops);
    m.gl.GetDoublev(projection ? GL_PROJECTION_MATRIX : GL_MODELVIEW_MATRIX, out);
    return m.check(std::string("evaluateOpsDouble (") + (projection ? "GL_PROJECTION" : "GL_MODELVIEW") + ")");
}

Status createGlBackend(GlDriver driver, std::unique_ptr<GlBackend>& out, core::Trace* trace) {
    auto impl = std::make_unique<GlBackend::Impl>();
    impl->driver = driver;
    const std::string name = glDriverName(driver);
    core::TracePhaseScope setup(trace, core::TracePhase::Setup);
    impl->gl.setTrace(trace);
    if (Status s = createGlContext(driver, impl->ctx, trace); !s)
        return Status::error(s.message() + " [driver '" + name + "'" +
                             (driver == GlDriver::Zink ? "; zink needs a working Vulkan driver such as lavapipe" : "") + "]");
    Gl& gl = impl->gl;
    LOCKSTEP_TRY(gl.fn.loadCore(loadProc, impl->ctx.get(), impl->ctx->glu()));

    const char* version = reinterpret_cast<const char*>(gl.GetString(GL_VERSION));
    const char* renderer = reinterpret_cast<const char*>(gl.GetString(GL_RENDERER));
    const char* extensions = reinterpret_cast<const char*>(gl.GetString(GL_EXTENSIONS));
    if (!version || !renderer) return Status::error("backend_gl: " + name + ": glGetString returned null (no current context?)");
    impl->info.api = std::string("OpenGL ") + version;
    impl->info.renderer = renderer;
    impl->info.driver = name;
    if (driver == GlDriver::Zink && !std::strstr(renderer, "zink"))
        return Status::error("backend_gl: zink: GL_RENDERER is '" + std::string(renderer) +
                             "', not zink (MESA_LOADER_DRIVER_OVERRIDE=zink LIBGL_ALWAYS_SOFTWARE=1 did not select zink; "
                             "is a Vulkan driver such as lavapipe installed?)");
    if (driver == GlDriver::Softpipe && !std::strstr(renderer, "softpipe"))
        return Status::error("backend_gl: softpipe: GL_RENDERER is '" + std::string(renderer) + "', not softpipe");

    if (majorVersion(version) >= 3 || hasExtension(extensions, "GL_ARB_framebuffer_object")) {
        gl.fboSuffix = "";
    } else if (hasExtension(extensions, "GL_EXT_framebuffer_object") && hasExtension(extensions, "GL_EXT_packed_depth_stencil")) {
        gl.fboSuffix = "EXT";
    } else {
        return Status::error("backend_gl: " + name + ": GL " + version +
                             " has neither GL 3.0 / ARB_framebuffer_object nor EXT_framebuffer_object + EXT_packed_depth_stencil");
    }
    LOCKSTEP_TRY(gl.fn.loadFbo(loadProc, impl->ctx.get(), gl.fboSuffix));
    gl.GetIntegerv(GL_MAX_MODELVIEW_STACK_DEPTH, &impl->maxStack);
    gl.GetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &impl->maxRenderbuffer);
    LOCKSTEP_TRY(impl->check(name + ": context set-up"));
    out.reset(new GlBackend(std::move(impl)));
    return {};
}

}  // namespace lockstep::backend_gl
