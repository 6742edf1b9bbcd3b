// core/ff/lighting.cpp — Mesa's fixed-function lighting constants, computed in float in Mesa's order.
// References (read, not copied): Mesa 22 src/mesa/main/light.c (compute_light_positions,
// update_modelview_scale, _mesa_update_tnl_spaces), src/mesa/program/prog_statevars.c
// (STATE_LIGHTPROD, STATE_LIGHTMODEL_SCENECOLOR, STATE_LIGHT_*) and src/mesa/main/ffvertex_prog.c
// (state key). Mesa's matrix flags are modelled once, by core::MesaMatrix (core/mesa_matrix.h).
#include "core/ff/lighting.h"

#include <algorithm>
#include <cmath>

namespace lockstep::core {
namespace {

// Mesa's NORMALIZE_3FV on the xyz of a vec4 (w untouched).
glm::vec4 normalizeXyz(glm::vec4 v) { return glm::vec4(normalize3(glm::vec3(v)), v.w); }

glm::vec4 prod3(const glm::vec4& light, const glm::vec4& mat) {  // STATE_LIGHTPROD: rgb products, a = material a
    return glm::vec4(light.x * mat.x, light.y * mat.y, light.z * mat.z, mat.w);
}

// One enabled light's constants (compute_light_positions, STATE_LIGHT_*, STATE_LIGHTPROD), in
// eye space or, when Mesa lights in object space, transformed back by the modelview.
FFLight lightConstants(const Light& l, const DrawMatrices& dm, bool eyeSpace, const glm::vec3& eyeZ, const Material* const mats[2]) {
    const EyeLight el = eyeLight(l);
    FFLight fl{};
    int kind = 0;
    const bool positional = el.position.w != 0.0f;
    const bool spot = l.spotCutoff != 180.0f;
    const bool attenuated = l.constantAttenuation != 1.0f || l.linearAttenuation != 0.0f || l.quadraticAttenuation != 0.0f;
    if (positional) kind |= kFFLightPositional;
    if (spot) kind |= kFFLightSpot;
    if (attenuated) kind |= kFFLightAttenuated;
    fl.kind = glm::ivec4(kind, 0, 0, 0);

    // compute_light_positions: _Position.
    glm::vec4 pos = el.position;
    if (!eyeSpace) {
        // TRANSFORM_POINT(inverse modelview, EyePosition); inverse 3x3 = transpose of the normal matrix.
        // (Only directional lights get here; the translation column meets w = 0.)
        const glm::mat3& N = dm.normal;
        const glm::vec4 e = el.position;
        glm::vec4 o;
        for (int i = 0; i < 3; ++i) o[i] = N[i][0] * e.x + N[i][1] * e.y + N[i][2] * e.z + 0.0f * e.w;
        o.w = e.w;
        pos = o;
    }
    if (positional) {
        const float wInv = 1.0f / pos.w;
        pos.x *= wInv; pos.y *= wInv; pos.z *= wInv;
        fl.position = pos;
    } else {
        fl.position = normalizeXyz(pos);                       // STATE_LIGHT_POSITION_NORMALIZED
        glm::vec3 h = normalize3(glm::vec3(pos));              // STATE_LIGHT_HALF_VECTOR
        h = glm::vec3(h.x + eyeZ.x, h.y + eyeZ.y, h.z + eyeZ.z);
        fl.halfVector = glm::vec4(normalize3(h), 1.0f);
    }

    // STATE_LIGHT_SPOT_DIR_NORMALIZED: _NormSpotDirection, _CosCutoff.
    float cosCutoff = 0.0f;
    if (spot) {
        cosCutoff = std::cos(float(double(l.spotCutoff) * M_PI / 180.0));
        if (cosCutoff < 0.0f) cosCutoff = 0.0f;
    }
    // compute_light_positions normalises the stored direction (NORMALIZE_3FV) and then
    // normalises the result once more; eyeLight() gives the first normalisation. The second
    // moves a unit vector by an ulp now and then (1 LSB at rare pixels without it).
    glm::vec3 sd = el.spotDirection;
    if (eyeSpace) sd = normalize3(sd);
    if (!eyeSpace) {  // TRANSFORM_NORMAL(dir, modelview), then normalised (directional spots only)
        const Mat4& m = dm.modelview;
        sd = normalize3(glm::vec3(sd.x * m[0][0] + sd.y * m[0][1] + sd.z * m[0][2],
                                  sd.x * m[1][0] + sd.y * m[1][1] + sd.z * m[1][2],
                                  sd.x * m[2][0] + sd.y * m[2][1] + sd.z * m[2][2]));
    }
    fl.spot = glm::vec4(sd, cosCutoff);
    fl.attenuation = glm::vec4(l.constantAttenuation, l.linearAttenuation, l.quadraticAttenuation, l.spotExponent);

    for (int s = 0; s < 2; ++s) {
        fl.ambient[s] = prod3(l.ambient, mats[s]->ambient);
        fl.diffuse[s] = prod3(l.diffuse, mats[s]->diffuse);
        fl.specular[s] = prod3(l.specular, mats[s]->specular);
    }
    return fl;
}

}  // namespace

int ffAlphaRef8(float ref) {
    float c = ref < 0.0f ? 0.0f : (ref > 1.0f ? 1.0f : ref);
    return int(std::nearbyint(c * 255.0f));  // default rounding mode: to nearest even
}

int ffLegacyPointSize(float size) {
    const long fixed = std::lrint(size * 256.0f);                // subpixel_snap (util_iround)
    const long width = (fixed + 256 / 2 - 1) & ~long(256 - 1);  // GL legacy points: whole pixels
    return int(std::max(256L, width) >> 8);
}

FFUniforms ffUniforms(const Frame& frame, const Draw& draw) {
    return ffUniforms(frame, draw, drawMatrices(frame, draw));
}

FFUniforms ffUniforms(const Frame& frame, const Draw& draw, const DrawMatrices& dm) {
    FFUniforms u{};
    const RenderState& st = draw.state;
    u.mvp = dm.mvp;
    u.modelview = dm.modelview;
    for (int r = 0; r < 3; ++r) u.normalRows[r] = glm::vec4(dm.normal[0][r], dm.normal[1][r], dm.normal[2][r], 0.0f);
    // The current colour as Mesa hands it to its fragment program with lighting off
    // (prog_statevars.c, STATE_CURRENT_ATTRIB_MAYBE_VP_CLAMPED): SATURATE on the CPU, Mesa's
    // CLAMP macro, so a NaN becomes 0. The shaders that read it clamp it again, which changes
    // nothing; ff.frag's FF_CURRENT_COLOR form uses it as it is, as Mesa's program does.
    for (int c = 0; c < 4; ++c) u.color[c] = st.color[c] > 0.0f ? (st.color[c] > 1.0f ? 1.0f : st.color[c]) : 0.0f;
    u.texMatrix = matrixOf(frame.textureMatrix);
    const Viewport vp = frame.effectiveViewport();
    const float hw = float(vp.width) * 0.5f, hh = float(vp.height) * 0.5f;  // Mesa's _mesa_get_viewport_xform
    u.viewport = glm::vec4(float(vp.x) + hw, float(vp.y) + hh, hw, hh);
    u.rasterViewport = u.viewport;
    u.pointsViewport = u.viewport;
    {   // _mesa_get_viewport_xform: near/far are GLfloat, the scale and translate computed in double
        const double n = double(float(std::clamp(frame.depthNear, 0.0, 1.0))), f = double(float(std::clamp(frame.depthFar, 0.0, 1.0)));
        u.viewportDepth = glm::vec4(float(0.5 * (f - n)), float(0.5 * (n + f)), 0.0f, 0.0f);
    }

    int flags = 0;
    if (st.lighting) flags |= kFFLighting;
    if (st.shadeModel == ShadeModel::Flat) flags |= kFFFlat;
    if (draw.mesh && !draw.mesh->colors.empty()) flags |= kFFVertexColor;
    if (st.alphaTest) flags |= kFFAlphaTest;
    u.flags.z = int(st.alphaFunc);
    u.flags.w = ffAlphaRef8(st.alphaRef);

    if (st.lighting) {
        const LightModel& lm = frame.lightModel;
        const bool twoSide = lm.twoSide;
        if (twoSide) flags |= kFFTwoSide;
        if (lm.localViewer) flags |= kFFLocalViewer;

        // Mesa's _math_matrix_is_length_preserving on the modelview at draw time (core::MesaMatrix,
        // followed call by call in drawMatrices).
        const bool lengthPreserving = dm.lengthPreserving;

        bool anyPositional = false;
        for (const Light& l : frame.lights)
            if (l.enabled && eyeLight(l).position.w != 0.0f) anyPositional = true;
        // _mesa_update_tnl_spaces: eye coordinates for positional lights, local viewer or a
        // modelview that changes lengths; otherwise Mesa lights in object space.
        const bool eyeSpace = anyPositional || lm.localViewer || !lengthPreserving;
        if (eyeSpace) flags |= kFFEyeSpace;

        // update_modelview_scale: 1/|row 2 of the inverse|, from the normal matrix (= inverse transposed).
        float scale = 1.0f;
        if (!lengthPreserving) {
            float f = dm.normal[2][0] * dm.normal[2][0] + dm.normal[2][1] * dm.normal[2][1] + dm.normal[2][2] * dm.normal[2][2];
            if (f < 1e-12f) f = 1.0f;
            scale = eyeSpace ? 1.0f / std::sqrt(f) : std::sqrt(f);
        }
        u.params.z = scale;
        // ffvertex_prog get_transformed_normal: normalize wins; else rescale when need_eye == rescale_normals.
        if (!st.normalize && (eyeSpace == st.rescaleNormal)) flags |= kFFRescale;
        if (st.normalize) flags |= kFFNormalize;

        // material_shininess_is_zero: front (and back with two-side) shininess all zero.
        const bool shinZero = draw.front.shininess == 0.0f && (!twoSide || draw.back.shininess == 0.0f);
        if (shinZero) flags |= kFFShininessZero;
        u.params.x = draw.front.shininess;
        u.params.y = draw.back.shininess;

        // STATE_LIGHTMODEL_SCENECOLOR: lm ambient * material ambient + emission, alpha = diffuse alpha.
        const Material* mats[2] = {&draw.front, &draw.back};
        for (int s = 0; s < 2; ++s) {
            const Material& m = *mats[s];
            glm::vec4 c;
            for (int i = 0; i < 3; ++i) c[i] = lm.ambient[i] * m.ambient[i] + m.emission[i];
            c.w = m.diffuse.w;
            u.sceneColor[s] = c;
        }

        // _EyeZDir: (0,0,1) in eye space, TRANSFORM_NORMAL((0,0,1), modelview) in object space.
        glm::vec3 eyeZ(0.0f, 0.0f, 1.0f);
        if (!eyeSpace) {
            const Mat4& m = dm.modelview;
            const float n0 = 0.0f, n1 = 0.0f, n2 = 1.0f;
            eyeZ = glm::vec3(n0 * m[0][0] + n1 * m[0][1] + n2 * m[0][2],
                             n0 * m[1][0] + n1 * m[1][1] + n2 * m[1][2],
                             n0 * m[2][0] + n1 * m[2][1] + n2 * m[2][2]);
        }

        int n = 0;
        for (const Light& l : frame.lights) {
            if (!l.enabled) continue;
            u.lights[n++] = lightConstants(l, dm, eyeSpace, eyeZ, mats);
        }
        u.flags.y = n;
    }
    u.flags.x = flags;
    return u;
}

}  // namespace lockstep::core
