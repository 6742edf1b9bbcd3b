// app/viewer/tutor.cpp — the panel's content and the CPU rasteriser for ImGui's draw lists.
#include "app/viewer/tutor.h"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "core/math.h"

namespace lockstep::app::viewer {

namespace {

const char* explain(core::OpKind k) {
    switch (k) {
        case core::OpKind::Translate: return "moves the node's frame by (x, y, z): M <- M * T";
        case core::OpKind::Rotate: return "turns the node's frame by angle degrees about (x, y, z): M <- M * R";
        case core::OpKind::Scale: return "scales the node's axes (a mirror: a negative factor): M <- M * S";
        case core::OpKind::Perspective: return "fovy (degrees), aspect = width/height, near, far (both > 0)";
        case core::OpKind::Ortho: return "left, right, bottom, top, near, far of a box (near/far may be negative)";
        case core::OpKind::Frustum: return "left, right, bottom, top at the near plane, near, far";
        case core::OpKind::MultMatrix: return "multiplies by a matrix of the program's own (column-major)";
        case core::OpKind::LoadMatrix: return "replaces the matrix (column-major)";
        case core::OpKind::LookAt: return "eye, centre, up: the camera matrix [C]";
        default: return "";
    }
}

bool draggable(core::OpKind k) {
    return k == core::OpKind::Translate || k == core::OpKind::Rotate || k == core::OpKind::Scale || k == core::OpKind::Perspective ||
           k == core::OpKind::Ortho || k == core::OpKind::Frustum;
}

const char* gl(core::CullMode c) {
    switch (c) {
        case core::CullMode::None: return "off";
        case core::CullMode::Front: return "GL_FRONT";
        case core::CullMode::Back: return "GL_BACK";
        default: return "GL_FRONT_AND_BACK";
    }
}

// --- the CPU rasteriser: ImDrawData -> RGBA, alpha-blended, scissored ---
struct Raster {
    const std::uint8_t* atlas = nullptr;  // RGBA32
    int atlasW = 0, atlasH = 0;

    void triangle(const ImDrawVert& a, const ImDrawVert& b, const ImDrawVert& c, const ImVec4& clip, core::Image& out) const {
        const float x0 = std::max(clip.x, std::min({a.pos.x, b.pos.x, c.pos.x})), x1 = std::min(clip.z, std::max({a.pos.x, b.pos.x, c.pos.x}));
        const float y0 = std::max(clip.y, std::min({a.pos.y, b.pos.y, c.pos.y})), y1 = std::min(clip.w, std::max({a.pos.y, b.pos.y, c.pos.y}));
        const float area = (b.pos.x - a.pos.x) * (c.pos.y - a.pos.y) - (b.pos.y - a.pos.y) * (c.pos.x - a.pos.x);
        if (area == 0.0f) return;
        const int ix0 = std::max(0, int(std::floor(x0))), ix1 = std::min(out.width, int(std::ceil(x1)));
        const int iy0 = std::max(0, int(std::floor(y0))), iy1 = std::min(out.height, int(std::ceil(y1)));
        for (int y = iy0; y < iy1; y++)
            for (int x = ix0; x < ix1; x++) {
                const float px = float(x) + 0.5f, py = float(y) + 0.5f;
                const float w0 = ((b.pos.x - px) * (c.pos.y - py) - (b.pos.y - py) * (c.pos.x - px)) / area;
                const float w1 = ((c.pos.x - px) * (a.pos.y - py) - (c.pos.y - py) * (a.pos.x - px)) / area;
                const float w2 = 1.0f - w0 - w1;
                if (w0 < 0 || w1 < 0 || w2 < 0) continue;
                const float u = w0 * a.uv.x + w1 * b.uv.x + w2 * c.uv.x, v = w0 * a.uv.y + w1 * b.uv.y + w2 * c.uv.y;
                const int tx = std::clamp(int(u * float(atlasW)), 0, atlasW - 1), ty = std::clamp(int(v * float(atlasH)), 0, atlasH - 1);
                const std::uint8_t* t = &atlas[(std::size_t(ty) * atlasW + tx) * 4];
                float col[4];
                for (int k = 0; k < 4; k++) {
                    const float ca = float((a.col >> (8 * k)) & 0xFF), cb = float((b.col >> (8 * k)) & 0xFF), cc = float((c.col >> (8 * k)) & 0xFF);
                    col[k] = (w0 * ca + w1 * cb + w2 * cc) / 255.0f * (float(t[k]) / 255.0f);
                }
                std::uint8_t* d = &out.rgba[(std::size_t(y) * out.width + x) * 4];
                for (int k = 0; k < 3; k++) d[k] = std::uint8_t(std::lround(col[k] * 255.0f * col[3] + float(d[k]) * (1.0f - col[3])));
                d[3] = 255;
            }
    }

    void draw(const ImDrawData* dd, core::Image& out) const {
        for (int n = 0; n < dd->CmdListsCount; n++) {
            const ImDrawList* list = dd->CmdLists[n];
            for (const ImDrawCmd& cmd : list->CmdBuffer) {
                if (cmd.UserCallback) continue;
                for (unsigned i = 0; i + 2 < cmd.ElemCount; i += 3) {
                    const ImDrawIdx* idx = &list->IdxBuffer[int(cmd.IdxOffset + i)];
                    triangle(list->VtxBuffer[int(cmd.VtxOffset + idx[0])], list->VtxBuffer[int(cmd.VtxOffset + idx[1])],
                             list->VtxBuffer[int(cmd.VtxOffset + idx[2])], cmd.ClipRect, out);
                }
            }
        }
    }
};

}  // namespace

struct Tutor::Impl {
    ImGuiContext* ctx = nullptr;
    Raster raster;
};

Tutor::Tutor() : impl_(std::make_unique<Impl>()) {
    IMGUI_CHECKVERSION();
    impl_->ctx = ImGui::CreateContext();
    ImGui::SetCurrentContext(impl_->ctx);
    ImGuiIO& io = ImGui::GetIO();
    io.IniFilename = nullptr;  // nothing written beside the user's files
    unsigned char* px = nullptr;
    int w = 0, h = 0;
    io.Fonts->GetTexDataAsRGBA32(&px, &w, &h);
    io.Fonts->SetTexID(ImTextureID(intptr_t(1)));
    impl_->raster = {px, w, h};
    ImGui::StyleColorsDark();
    ImGui::GetStyle().WindowRounding = 0;
}

Tutor::~Tutor() { ImGui::DestroyContext(impl_->ctx); }

bool Tutor::wantsMouse() const {
    ImGui::SetCurrentContext(impl_->ctx);
    return ImGui::GetIO().WantCaptureMouse;
}

void Tutor::draw(ViewState& st, const core::Frame& frame, const TutorInfo& info, const TutorInput& in, double dt, int w, int h, core::Image& out) {
    ImGui::SetCurrentContext(impl_->ctx);
    ImGuiIO& io = ImGui::GetIO();
    io.DisplaySize = ImVec2(float(w), float(h));
    io.DeltaTime = dt > 0 ? float(dt) : 1.0f / 60;
    io.MousePos = ImVec2(in.mouseX, in.mouseY);
    io.MouseDown[0] = in.mouseDown;
    io.MouseWheel = in.wheel;
    ImGui::NewFrame();
    ImGui::SetNextWindowPos(ImVec2(0, 0));
    ImGui::SetNextWindowSize(ImVec2(float(w), float(h)));
    ImGui::Begin("Tutor", nullptr, ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse);

    // --- corner: renderers and frame times ---
    if (!info.glRenderer.empty()) ImGui::Text("GL  %.2f ms  %s", info.glMs, info.glRenderer.c_str());
    if (!info.vkRenderer.empty()) ImGui::Text("VK  %.2f ms  %s", info.vkMs, info.vkRenderer.c_str());
    if (!info.agreement.empty()) ImGui::TextWrapped("GL vs VK: %s", info.agreement.c_str());
    ImGui::Separator();

    // --- the model's controls and its animation ---
    if (ImGui::CollapsingHeader("model: controls and animation", ImGuiTreeNodeFlags_DefaultOpen)) {
        for (const core::Control& c : st.scene().controls) {
            float v = float(st.control(c.name));
            ImGui::SetNextItemWidth(200);
            if (ImGui::SliderFloat(c.name.c_str(), &v, float(c.min), float(c.max))) st.setControl(c.name, v);
            ImGui::SameLine();
            ImGui::TextDisabled("%s %s [%s/%s]", c.description.c_str(), c.unit.c_str(), c.keyDown.c_str(), c.keyUp.c_str());
        }
        ImGui::Checkbox("play", &st.playing);
        ImGui::SameLine();
        float speed = float(st.speed), t = float(st.time);
        ImGui::SetNextItemWidth(120);
        if (ImGui::SliderFloat("speed", &speed, 0.0625f, 16.0f, "x%.3g", ImGuiSliderFlags_Logarithmic)) st.speed = speed;
        ImGui::SameLine();
        ImGui::SetNextItemWidth(120);
        if (ImGui::DragFloat("t (s)", &t, 0.01f)) st.time = t;
    }

    if (frame.draws.empty()) {
        ImGui::Text("(nothing is drawn)");
    } else {
        for (int i = 0; selected < 0 && i < int(frame.draws.size()); i++)
            for (const core::Op& op : frame.draws[std::size_t(i)].chain.back().ops)
                if (op.kind == core::OpKind::Rotate) selected = i;
        selected = std::clamp(selected, 0, int(frame.draws.size()) - 1);
        if (ImGui::BeginCombo("node", frame.draws[std::size_t(selected)].name.c_str())) {
            for (int i = 0; i < int(frame.draws.size()); i++)
                if (ImGui::Selectable(frame.draws[std::size_t(i)].name.c_str(), i == selected)) selected = i;
            ImGui::EndCombo();
        }
        const core::Draw& d = frame.draws[std::size_t(selected)];

        // --- GL: the calls for this node, in the order backend_gl issues them ---
        ImGui::TextColored(ImVec4(0.5f, 0.9f, 1, 1), "OpenGL (backend_gl issues these)");
        ImGui::Text("glMatrixMode(GL_PROJECTION); glLoadIdentity();");
        for (const core::Op& op : frame.projection) ImGui::Text("%s;", core::describe(op).c_str());
        ImGui::TextDisabled("  %s", explain(frame.projection.empty() ? core::OpKind::LoadIdentity : frame.projection.front().kind));
        ImGui::Text("glMatrixMode(GL_MODELVIEW);");
        bool before = st.lightBeforeLookAt;
        if (ImGui::Checkbox("lights before the camera (move with it)", &before)) st.lightBeforeLookAt = before;
        for (int i = 0; i < 8; i++) {
            const core::Light& l = frame.lights[std::size_t(i)];
            if (!l.enabled) continue;
            ImGui::Text("glLoadIdentity(); %s", l.modelview.empty() ? "" : "glLoadMatrixd(C);");
            float p[4] = {l.position.x, l.position.y, l.position.z, l.position.w};
            ImGui::Text("glLightfv(GL_LIGHT%d, GL_POSITION, {%g, %g, %g, %g});", i, p[0], p[1], p[2], p[3]);
            ImGui::PushID(i);
            ImGui::SetNextItemWidth(-1);
            if (ImGui::DragFloat4("##pos", p, 0.05f))
                for (int k = 0; k < 4; k++) st.dragLight(i, "position", k, p[k]);
            ImGui::PopID();
            ImGui::PushTextWrapPos(0);
            ImGui::TextDisabled("  w=1: a point light at (x,y,z); w=0: a direction; transformed by the modelview current now");
            ImGui::PopTextWrapPos();
        }
        const glm::dvec3 eye = st.camera.eye();
        ImGui::Text("glLoadMatrixd(C);  // camera at (%.2f, %.2f, %.2f)", eye.x, eye.y, eye.z);
        for (const core::NodeXform& level : d.chain) {
            ImGui::Text("glPushMatrix();  // %s", level.node.c_str());
            ImGui::PushID(level.node.c_str());
            for (std::size_t k = 0; k < level.ops.size(); k++) {
                const core::Op& op = level.ops[k];
                const int n = core::opArgCount(op.kind);
                if (!draggable(op.kind) || n == 0) {
                    ImGui::Text("  %s;", core::describe(op).c_str());
                    continue;
                }
                double v[6];
                for (int a = 0; a < n; a++) v[a] = op.v[std::size_t(a)];
                ImGui::Text("  %s;", core::describe(op).c_str());
                ImGui::PushID(int(k));
                ImGui::SetNextItemWidth(-1);
                if (ImGui::DragScalarN("##args", ImGuiDataType_Double, v, n, op.kind == core::OpKind::Rotate ? 0.5f : 0.01f, nullptr, nullptr, "%.3g"))
                    for (int a = 0; a < n; a++)
                        if (v[a] != op.v[std::size_t(a)]) st.dragOp(level.node, int(k), a, v[a]);
                ImGui::PopID();
                ImGui::PushTextWrapPos(0);
                ImGui::TextDisabled("    %s", explain(op.kind));
                ImGui::PopTextWrapPos();
            }
            ImGui::PopID();
        }
        {
            bool swapped = std::find(st.swapTranslateRotate.begin(), st.swapTranslateRotate.end(), d.chain.back().node) != st.swapTranslateRotate.end();
            if (ImGui::Checkbox("swap glTranslated and glRotated of this node", &swapped)) st.toggleSwap(d.chain.back().node);
        }
        const char* face = d.front.diffuse == d.back.diffuse ? "GL_FRONT_AND_BACK" : "GL_FRONT";
        struct M { const char* pname; const char* gl; glm::vec4 v; };
        const M mats[] = {{"ambient", "GL_AMBIENT", d.front.ambient}, {"diffuse", "GL_DIFFUSE", d.front.diffuse},
                          {"specular", "GL_SPECULAR", d.front.specular}, {"emission", "GL_EMISSION", d.front.emission}};
        for (const M& m : mats) {
            float c[4] = {m.v.r, m.v.g, m.v.b, m.v.a};
            ImGui::Text("glMaterialfv(%s, %s, {%.3g, %.3g, %.3g, %.3g});", face, m.gl, c[0], c[1], c[2], c[3]);
            ImGui::PushID(m.pname);
            ImGui::SetNextItemWidth(-1);
            if (ImGui::DragFloat4("##m", c, 0.01f, 0.0f, 1.0f))
                for (int k = 0; k < 4; k++)
                    if (c[k] != m.v[k]) st.dragMaterial(d.name, m.pname, k, c[k]);
            ImGui::PopID();
        }
        float shin = d.front.shininess;
        ImGui::Text("glMaterialf(%s, GL_SHININESS, %g);", face, shin);
        ImGui::SetNextItemWidth(-1);
        if (ImGui::DragFloat("##shin", &shin, 0.5f, 0.0f, 128.0f)) st.dragMaterial(d.name, "shininess", 0, shin);
        ImGui::PushTextWrapPos(0);
        ImGui::TextDisabled("  I = Ia*Ka + Id*Kd*max(L.N,0) + Is*Ks*max(H.N,0)^shininess, per vertex");
        ImGui::PopTextWrapPos();
        ImGui::Text("glShadeModel(%s); glCullFace: %s; lighting %s", d.state.shadeModel == core::ShadeModel::Flat ? "GL_FLAT" : "GL_SMOOTH",
                    gl(d.state.cull), d.state.lighting ? "on" : "off");

        // --- Vulkan: the same state as backend_vk receives it ---
        ImGui::Separator();
        ImGui::TextColored(ImVec4(1, 0.7f, 0.4f, 1), "Vulkan (backend_vk, core's math)");
        const core::DrawMatrices dm = core::drawMatrices(frame, d);
        ImGui::TextWrapped("modelview = core::matrixOf(view ops, chain ops), Mesa's float order; uniform block:");
        for (int r = 0; r < 4; r++)
            ImGui::Text("  [%8.3f %8.3f %8.3f %8.3f]", dm.modelview[0][r], dm.modelview[1][r], dm.modelview[2][r], dm.modelview[3][r]);
        ImGui::Text("normal matrix from Mesa's inverse; %s", dm.lengthPreserving ? "length-preserving (object-space lighting possible)" : "general");
        for (int i = 0; i < 8; i++) {
            const core::Light& l = frame.lights[std::size_t(i)];
            if (!l.enabled) continue;
            const core::EyeLight e = core::eyeLight(l);
            ImGui::Text("light %d eye-space position (%.2f, %.2f, %.2f, %.0f)", i, e.position.x, e.position.y, e.position.z, e.position.w);
        }
        ImGui::TextWrapped("light x material products precomputed on the CPU (core/ff/lighting, as Mesa's program constants)");
        ImGui::TextWrapped("pipeline key: cull %s, front face %s, %s shading%s, blend %s, depth test %s, depth writes %s", gl(d.state.cull),
                           d.state.frontFace == core::FrontFace::CCW ? "GL_CCW -> VK_FRONT_FACE_CLOCKWISE" : "GL_CW -> VK_FRONT_FACE_COUNTER_CLOCKWISE",
                           d.state.shadeModel == core::ShadeModel::Flat ? "flat" : "smooth",
                           d.state.shadeModel == core::ShadeModel::Flat ? " (flat varyings + VK_EXT_provoking_vertex LAST)" : "",
                           d.state.blend ? "on" : "off", d.state.depthTest ? "on" : "off", d.state.depthMask ? "on" : "off");
        ImGui::TextWrapped("specialisation constants: lights, two-side %s, local viewer %s, normalize %s", frame.lightModel.twoSide ? "on" : "off",
                           frame.lightModel.localViewer ? "on" : "off", d.state.normalize ? "on" : "off");
    }
    ImGui::End();
    ImGui::Render();
    out.resize(w, h);
    std::fill(out.rgba.begin(), out.rgba.end(), std::uint8_t(0));
    impl_->raster.draw(ImGui::GetDrawData(), out);
}

}  // namespace lockstep::app::viewer
