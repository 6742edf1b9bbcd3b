// core/frame.h — the Frame: everything one frame needs, nothing API-specific.
//
// Both backends receive the same Frame. Transforms stay *operations* (core/math.h) so that
// backend_gl can issue the manual's calls literally and let GL compute the matrices, while
// backend_vk evaluates the same ops with core's math. Defaults are GL's initial state.
#pragma once
#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "core/math.h"
#include "core/mesh.h"

namespace lockstep::core {

struct Material {  // glMaterialfv; GL's defaults
    glm::vec4 ambient{0.2f, 0.2f, 0.2f, 1.0f};
    glm::vec4 diffuse{0.8f, 0.8f, 0.8f, 1.0f};
    glm::vec4 specular{0.0f, 0.0f, 0.0f, 1.0f};
    glm::vec4 emission{0.0f, 0.0f, 0.0f, 1.0f};
    float shininess = 0.0f;  // 0..128
};

struct Light {  // glLightfv for GL_LIGHTi; defaults are GL's for lights 1..7 (light 0 differs: see gl0())
    bool enabled = false;
    glm::vec4 ambient{0.0f, 0.0f, 0.0f, 1.0f};
    glm::vec4 diffuse{0.0f, 0.0f, 0.0f, 1.0f};
    glm::vec4 specular{0.0f, 0.0f, 0.0f, 1.0f};
    glm::vec4 position{0.0f, 0.0f, 1.0f, 0.0f};   // w = 0: directional, w = 1: positional
    glm::vec3 spotDirection{0.0f, 0.0f, -1.0f};
    float spotExponent = 0.0f;
    float spotCutoff = 180.0f;                     // 180 = not a spot light
    float constantAttenuation = 1.0f, linearAttenuation = 0.0f, quadraticAttenuation = 0.0f;
    // The modelview under which position and spot direction are specified, as ops from identity
    // (empty = eye space, a light that moves with the camera; the view ops = fixed in the world).
    Ops modelview;
};

struct LightModel {  // glLightModel*
    glm::vec4 ambient{0.2f, 0.2f, 0.2f, 1.0f};
    bool localViewer = false;
    bool twoSide = false;
};

enum class CompareFunc { Never, Less, Equal, LessEqual, Greater, NotEqual, GreaterEqual, Always };
enum class CullMode { None, Front, Back, FrontAndBack };  // None = glDisable(GL_CULL_FACE)
enum class FrontFace { CCW, CW };
enum class ShadeModel { Smooth, Flat };
enum class BlendFactor { Zero, One, SrcAlpha, OneMinusSrcAlpha, DstAlpha, OneMinusDstAlpha, SrcColor, OneMinusSrcColor, DstColor, OneMinusDstColor };
enum class PolygonMode { Fill, Line, Point };
// How backend_gl submits the vertices (all paths must give identical images).
enum class Submission { Immediate, ArrayElement, DrawArrays, DrawElements, BufferObject };

const char* compareFuncName(CompareFunc f);  // "GL_LESS", ...
const char* submissionName(Submission s);    // "immediate", "glArrayElement", ...

struct RenderState {  // per draw; defaults are the usual set-up of the manual (depth test on, lighting on)
    bool depthTest = true;
    CompareFunc depthFunc = CompareFunc::Less;
    bool depthMask = true;
    CullMode cull = CullMode::None;
    FrontFace frontFace = FrontFace::CCW;
    ShadeModel shadeModel = ShadeModel::Smooth;
    bool lighting = true;
    bool normalize = false;       // GL_NORMALIZE
    bool rescaleNormal = false;   // GL_RESCALE_NORMAL
    bool blend = false;
    BlendFactor blendSrc = BlendFactor::SrcAlpha, blendDst = BlendFactor::OneMinusSrcAlpha;
    bool alphaTest = false;
    CompareFunc alphaFunc = CompareFunc::Always;
    float alphaRef = 0.0f;
    float pointSize = 1.0f;
    float lineWidth = 1.0f;
    PolygonMode polygonFront = PolygonMode::Fill, polygonBack = PolygonMode::Fill;
    bool polygonOffsetFill = false, polygonOffsetLine = false, polygonOffsetPoint = false;
    float polygonOffsetFactor = 0.0f, polygonOffsetUnits = 0.0f;  // glPolygonOffset
    glm::vec4 color{1.0f, 1.0f, 1.0f, 1.0f};  // glColor4f when the mesh has no colours
};

// A 2D texture (glTexImage2D with GL_RGBA / GL_UNSIGNED_BYTE). Row 0 is t = 0, as GL uploads it.
struct Texture {
    enum class Filter { Nearest, Linear };
    enum class Wrap { Repeat, ClampToEdge, MirroredRepeat };
    std::uint64_t id = 0;            // unique per content; backends cache by it (see finishTexture)
    std::string name;
    int width = 0, height = 0;
    std::vector<std::uint8_t> rgba;  // width * height * 4
    Filter minFilter = Filter::Linear, magFilter = Filter::Linear;  // no mipmaps
    Wrap wrapS = Wrap::Repeat, wrapT = Wrap::Repeat;
};
std::shared_ptr<const Texture> finishTexture(Texture t);  // assigns an id and freezes it

enum class TexEnv { Modulate, Replace, Decal };  // glTexEnvi(GL_TEXTURE_ENV_MODE)

// One level of the node chain: a node's local transform as ops.
struct NodeXform {
    std::string node;
    Ops ops;
};

struct Draw {
    std::string name;                        // the drawn node
    std::vector<NodeXform> chain;            // root .. drawn node; GL: glPushMatrix per level
    std::shared_ptr<const Mesh> mesh;
    Material front, back;                    // back is used only with two-sided lighting
    RenderState state;
    Submission submission = Submission::BufferObject;
    std::shared_ptr<const Texture> texture;  // optional: GL_TEXTURE_2D enabled with it
    TexEnv texEnv = TexEnv::Modulate;
};

struct Viewport { int x = 0, y = 0, width = 0, height = 0; };  // glViewport; 0x0 = whole target

struct Frame {
    int width = 256, height = 256;           // render target size in pixels
    Viewport viewport;                       // glViewport (0x0 = whole target)
    double depthNear = 0.0, depthFar = 1.0;  // glDepthRange
    glm::vec4 clearColor{0.0f, 0.0f, 0.0f, 1.0f};
    double clearDepth = 1.0;
    Ops projection;                          // GL_PROJECTION ops from identity
    Ops view;                                // GL_MODELVIEW ops from identity: the camera [C]
    Ops textureMatrix;                       // GL_TEXTURE ops from identity (applies to textured draws)
    LightModel lightModel;
    std::array<Light, 8> lights;
    std::vector<Draw> draws;                 // in submission order (transparent ones last, sorted)

    Viewport effectiveViewport() const {
        return viewport.width > 0 && viewport.height > 0 ? viewport : Viewport{0, 0, width, height};
    }
};

// GL's defaults for GL_LIGHT0 (diffuse and specular white), for building frames by hand.
Light gl0();

// Everything backend_vk needs that GL computes itself, evaluated by core's math once per draw.
struct DrawMatrices {
    Mat4 modelview;       // view ops then every chain level's ops
    Mat4 projection;
    Mat4 mvp;             // Mesa's _ModelProjectMatrix = projection * modelview
    glm::mat3 normal;     // inverse-transpose of modelview's 3x3, as Mesa's analysis inverts it
    Mat4 inverse;         // Mesa's inverse of the modelview (used for object-space lighting)
    bool lengthPreserving = false;  // Mesa's flags say rotation/translation only: with directional
                                    // lights and no local viewer Mesa then lights in object space
};
// Follows the GL backend's call sequence (glLoadIdentity, view ops, glPushMatrix + ops per chain
// level, draw) on a MesaMatrix so that the inverse is chosen the way Mesa chooses it.
DrawMatrices drawMatrices(const Frame& f, const Draw& d);

// Light i in eye space, as GL stores it after glLightfv under the light's modelview.
struct EyeLight {
    glm::vec4 position;        // eye-space position (w kept)
    glm::vec3 spotDirection;   // eye-space, normalised
};
EyeLight eyeLight(const Light& l);

}  // namespace lockstep::core
