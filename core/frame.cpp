// core/frame.cpp — names, GL defaults and the per-draw matrices backend_vk needs.
#include "core/frame.h"

#include "core/mesa_matrix.h"

namespace lockstep::core {

const char* compareFuncName(CompareFunc f) {
    switch (f) {
        case CompareFunc::Never: return "GL_NEVER";
        case CompareFunc::Less: return "GL_LESS";
        case CompareFunc::Equal: return "GL_EQUAL";
        case CompareFunc::LessEqual: return "GL_LEQUAL";
        case CompareFunc::Greater: return "GL_GREATER";
        case CompareFunc::NotEqual: return "GL_NOTEQUAL";
        case CompareFunc::GreaterEqual: return "GL_GEQUAL";
        case CompareFunc::Always: return "GL_ALWAYS";
    }
    return "?";
}

const char* submissionName(Submission s) {
    switch (s) {
        case Submission::Immediate: return "immediate";
        case Submission::ArrayElement: return "glArrayElement";
        case Submission::DrawArrays: return "glDrawArrays";
        case Submission::DrawElements: return "glDrawElements";
        case Submission::BufferObject: return "buffer objects";
    }
    return "?";
}

std::shared_ptr<const Texture> finishTexture(Texture t) {
    t.id = newMeshId();  // one id space for everything backends cache
    return std::make_shared<const Texture>(std::move(t));
}

Light gl0() {
    Light l;
    l.enabled = true;
    l.diffuse = glm::vec4(1.0f);
    l.specular = glm::vec4(1.0f);
    return l;
}

DrawMatrices drawMatrices(const Frame& f, const Draw& d) {
    MesaMatrix proj;
    for (const Op& op : f.projection) proj.apply(op);
    MesaMatrix mv;                      // glMatrixMode(GL_MODELVIEW)
    for (const Light& l : f.lights) {   // lights are specified first, each under its own modelview
        if (!l.enabled) continue;
        mv.apply(Op::identity());
        for (const Op& op : l.modelview) mv.apply(op);
        mv.analyse();                   // glLightfv(GL_SPOT_DIRECTION) analyses a dirty matrix
    }
    mv.apply(Op::identity());           // glLoadIdentity keeps Mesa's geometry flags
    for (const Op& op : f.view) mv.apply(op);
    for (const NodeXform& level : d.chain) {
        mv.analyse();                   // glPushMatrix analyses the matrix it copies
        for (const Op& op : level.ops) mv.apply(op);
    }
    mv.analyse();                       // state validation at draw time
    DrawMatrices r;
    r.modelview = mv.value();
    r.projection = proj.value();
    r.mvp = MesaMatrix::product(proj, mv);
    r.inverse = mv.inverse();
    r.lengthPreserving = mv.lengthPreserving();
    for (int c = 0; c < 3; c++)
        for (int row = 0; row < 3; row++) r.normal[c][row] = r.inverse[row][c];  // transpose of the inverse
    return r;
}

EyeLight eyeLight(const Light& l) {
    const Mat4 m = matrixOf(l.modelview);
    EyeLight e;
    e.position = transformPoint(m, l.position);  // glLightfv(GL_POSITION): TRANSFORM_POINT
    const float* a = &m[0][0];                   // glLightfv(GL_SPOT_DIRECTION): TRANSFORM_DIRECTION
    const glm::vec3 s = l.spotDirection;
    e.spotDirection = normalize3({a[0] * s[0] + a[4] * s[1] + a[8] * s[2],
                                  a[1] * s[0] + a[5] * s[1] + a[9] * s[2],
                                  a[2] * s[0] + a[6] * s[1] + a[10] * s[2]});
    return e;
}

}  // namespace lockstep::core
