// app/viewer/tutor.cpp — the panel's content (Dear ImGui widgets); drawn by app/viewer/tutor_window.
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

}  // namespace

struct Tutor::Impl {
    ImGuiContext* ctx = nullptr;
};

Tutor::Tutor() : impl_(std::make_unique<Impl>()) {
    IMGUI_CHECKVERSION();
    impl_->ctx = ImGui::CreateContext();
    ImGui::SetCurrentContext(impl_->ctx);
    ImGuiIO& io = ImGui::GetIO();
    io.IniFilename = nullptr;  // nothing written beside the user's files
    ImGui::StyleColorsDark();
    ImGui::GetStyle().WindowRounding = 0;
}

Tutor::~Tutor() { ImGui::DestroyContext(impl_->ctx); }

bool Tutor::wantsMouse() const {
    ImGui::SetCurrentContext(impl_->ctx);
    return ImGui::GetIO().WantCaptureMouse;
}

ImGuiContext* Tutor::context() const { return impl_->ctx; }

ImDrawData* Tutor::drawData() const {
    ImGui::SetCurrentContext(impl_->ctx);
    return ImGui::GetDrawData();
}

void Tutor::layout(ViewState& st, const core::Frame& frame, const TutorInfo& info, int x, int w, int h) {
    ImGui::SetCurrentContext(impl_->ctx);
    ImGui::NewFrame();
    ImGui::SetNextWindowPos(ImVec2(float(x), 0));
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
}

}  // namespace lockstep::app::viewer
