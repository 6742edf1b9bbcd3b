// shaders/ff_common.glsl — the per-draw block shared by ff.vert and ff.frag (core/ff_lighting.h, std140).
struct FFLight {
    vec4 position;     // positional: _Position (eye or object space); directional: normalised direction
    vec4 halfVector;   // directional lights without local viewer: normalize(normalize(P) + eyeZ)
    vec4 spot;         // xyz normalised spot direction, w cos cutoff
    vec4 attenuation;  // constant, linear, quadratic, spot exponent
    vec4 ambient[2];   // light x material, front / back
    vec4 diffuse[2];
    vec4 specular[2];
    ivec4 kind;        // x: 1 positional, 2 spot, 4 attenuated
};

layout(std140, set = 0, binding = 0) uniform FFBlock {
    mat4 mvp;
    mat4 modelview;
    vec4 normalRows[3];
    vec4 sceneColor[2];
    vec4 params;       // front shininess, back shininess, normal scale, -
    ivec4 flags;       // bits, light count, alpha func, alpha ref (0..255)
    vec4 color;
    mat4 texMatrix;    // GL_TEXTURE matrix
    vec4 viewport;     // xy translate, zw scale: window = ndc * scale + translate
    vec4 rasterViewport;  // the same for the Vulkan viewport of the draw (wider for wide points, see legacyPoint)
    FFLight lights[8];
} u;

const int kLighting = 1, kTwoSide = 2, kLocalViewer = 4, kNormalize = 8, kRescale = 16, kEyeSpace = 32,
          kShininessZero = 64, kVertexColor = 128, kAlphaTest = 256;
const int kPositional = 1, kSpot = 2, kAttenuated = 4;
