// tests/parity_cases.cpp — the foundation's parity cases: each a Frame built by hand.
#include "tests/parity_cases.h"

#include "core/demo.h"
#include "core/geometry.h"
#include "core/scene.h"

namespace lockstep::tests {

using namespace core;

namespace {

constexpr int kSize = 96;

Frame baseFrame() {
    Frame f;
    f.width = f.height = kSize;
    f.clearColor = {0.1f, 0.1f, 0.2f, 1.0f};
    f.projection = {Op::perspective(40, 1.0, 1, 20)};
    f.view = {Op::lookAt({0, 0, 5}, {0, 0, 0}, {0, 1, 0})};
    return f;
}

std::shared_ptr<const Mesh> triangle(glm::vec3 a, glm::vec3 b, glm::vec3 c, glm::vec4 ca, glm::vec4 cb, glm::vec4 cc) {
    Mesh m;
    m.mode = Prim::Triangles;
    m.positions = {glm::vec4(a, 1), glm::vec4(b, 1), glm::vec4(c, 1)};
    m.colors = {ca, cb, cc};
    const glm::vec3 n = glm::normalize(glm::cross(b - a, c - a));
    m.normals = {n, n, n};
    return finish(std::move(m));
}

Draw unlit(std::string name, std::shared_ptr<const Mesh> mesh, Ops ops = {}) {
    Draw d;
    d.name = std::move(name);
    d.mesh = std::move(mesh);
    d.state.lighting = false;
    d.chain = {{d.name, std::move(ops)}};
    return d;
}

Draw lit(std::string name, std::shared_ptr<const Mesh> mesh, Material m, Ops ops = {}) {
    Draw d;
    d.name = std::move(name);
    d.mesh = std::move(mesh);
    d.front = d.back = m;
    d.chain = {{d.name, std::move(ops)}};
    return d;
}

Material shiny(glm::vec3 c, float shininess = 20) {  // the manual's example material shape
    Material m;
    m.ambient = m.diffuse = glm::vec4(c, 1);
    m.specular = {0.9f, 0.9f, 0.9f, 1};
    m.shininess = shininess;
    return m;
}

Light directional(glm::vec3 dir) {
    Light l = gl0();
    l.position = glm::vec4(dir, 0);
    l.ambient = {0.1f, 0.1f, 0.1f, 1};
    l.diffuse = {0.6f, 0.6f, 0.6f, 1};
    l.specular = {0.5f, 0.5f, 0.5f, 1};
    return l;
}

Light positional(glm::vec3 pos) {
    Light l = directional({0, 0, 1});
    l.position = glm::vec4(pos, 1);
    return l;
}

const glm::vec4 kRed{1, 0, 0, 1}, kGreen{0, 1, 0, 1}, kBlue{0, 0, 1, 1}, kWhite{1, 1, 1, 1};

// One CCW triangle on the left, one CW triangle on the right.
Frame windingPair(CullMode cull, FrontFace ff) {
    Frame f = baseFrame();
    auto ccw = triangle({-1.8f, -0.8f, 0}, {-0.2f, -0.8f, 0}, {-1.0f, 0.8f, 0}, kRed, kRed, kRed);
    auto cw = triangle({0.2f, -0.8f, 0}, {1.0f, 0.8f, 0}, {1.8f, -0.8f, 0}, kGreen, kGreen, kGreen);
    for (auto& d : {unlit("ccw", ccw), unlit("cw", cw)}) {
        Draw x = d;
        x.state.cull = cull;
        x.state.frontFace = ff;
        f.draws.push_back(x);
    }
    return f;
}

ParityCase make(std::string name, std::string what, Frame f) {
    ParityCase c;
    c.name = std::move(name);
    c.what = std::move(what);
    c.frame = std::move(f);
    return c;
}

}  // namespace

std::vector<ParityCase> parityCases() {
    std::vector<ParityCase> cases;
    const int mid = kSize / 2;

    {   // The manual's clear: yellow colour, depth 1.
        Frame f = baseFrame();
        f.clearColor = {1, 1, 0, 1};
        ParityCase c = make("clear_only", "glClearColor(1,1,0,1); glClear(COLOR|DEPTH)", f);
        c.probes = {{mid, mid, {255, 255, 0, 255}}};
        c.minCovered = 0;
        cases.push_back(c);
    }
    {   // The manual's red/green triangles, unlit, one with vertex colours.
        Frame f = baseFrame();
        f.projection = {Op::ortho(-2, 2, -2, 2, -1, 1)};
        f.view = {};
        f.draws.push_back(unlit("rgb", triangle({-1.5f, -1.5f, 0}, {1.5f, -1.5f, 0}, {0, 1.5f, 0}, kRed, kGreen, kBlue)));
        ParityCase c = make("one_triangle", "glOrtho, one smooth-shaded triangle with glColor per vertex", f);
        c.minCovered = 1500;
        cases.push_back(c);
    }
    {   // Two triangles piercing each other: the depth test decides per pixel.
        Frame f = baseFrame();
        f.draws.push_back(unlit("red", triangle({-1.5f, -1, -1}, {1.5f, -1, 1}, {0, 1.2f, 0}, kRed, kRed, kRed)));
        f.draws.push_back(unlit("green", triangle({-1.5f, -1, 1}, {1.5f, -1, -1}, {0, 1.2f, 0}, kGreen, kGreen, kGreen)));
        ParityCase c = make("overlapping_depth", "GL_DEPTH_TEST with GL_LESS: two interpenetrating triangles", f);
        c.minCovered = 1500;
        cases.push_back(c);
    }
    const int left = kSize * 3 / 10, right = kSize * 7 / 10, low = kSize * 6 / 10;
    const glm::ivec4 red{255, 0, 0, 255}, green{0, 255, 0, 255}, bg{26, 26, 51, 255};
    {
        ParityCase c = make("cull_back", "glCullFace(GL_BACK), glFrontFace(GL_CCW): the CW triangle goes", windingPair(CullMode::Back, FrontFace::CCW));
        c.probes = {{left, low, red}, {right, low, bg}};
        cases.push_back(c);
    }
    {
        ParityCase c = make("cull_front", "glCullFace(GL_FRONT): the CCW triangle goes", windingPair(CullMode::Front, FrontFace::CCW));
        c.probes = {{left, low, bg}, {right, low, green}};
        cases.push_back(c);
    }
    {
        ParityCase c = make("cull_front_and_back", "glCullFace(GL_FRONT_AND_BACK): nothing is drawn", windingPair(CullMode::FrontAndBack, FrontFace::CCW));
        c.probes = {{left, low, bg}, {right, low, bg}};
        c.minCovered = 0;
        cases.push_back(c);
    }
    {
        ParityCase c = make("front_face_cw", "glFrontFace(GL_CW) with back-face culling: the CW triangle stays", windingPair(CullMode::Back, FrontFace::CW));
        c.probes = {{left, low, bg}, {right, low, green}};
        cases.push_back(c);
    }
    {   // Flat shading takes the last vertex's colour.
        Frame f = baseFrame();
        Draw d = unlit("flat", triangle({-1.5f, -1.2f, 0}, {1.5f, -1.2f, 0}, {0, 1.5f, 0}, kRed, kGreen, kBlue));
        d.state.shadeModel = ShadeModel::Flat;
        f.draws.push_back(d);
        ParityCase c = make("flat_shading", "glShadeModel(GL_FLAT): the whole face takes the provoking (last) vertex's colour", f);
        c.probes = {{mid, mid, {0, 0, 255, 255}, 0}};
        cases.push_back(c);
    }
    {   // Flat versus smooth on a lit, coarse sphere.
        Frame f = baseFrame();
        f.lights[0] = directional({0.4f, 0.7f, 1});
        Draw smooth = lit("smooth", finish(geometry::sphere(0.9f, 12, 8, true)), shiny({0.5f, 0.5f, 0}), {Op::translate(-1, 0, 0)});
        Draw flat = lit("flat", finish(geometry::sphere(0.9f, 12, 8, true)), shiny({0, 0.5f, 0.5f}), {Op::translate(1, 0, 0)});
        flat.state.shadeModel = ShadeModel::Flat;
        f.draws = {smooth, flat};
        ParityCase c = make("flat_vs_smooth_lit", "Gouraud vs flat shading of a lit sphere, side by side", f);
        c.minCovered = 1500;
        cases.push_back(c);
    }
    {
        Frame f = baseFrame();
        f.lights[0] = directional({-0.5f, 0.6f, 1});
        f.draws.push_back(lit("ball", finish(geometry::sphere(1.3f, 32, 16, true)), shiny({0.5f, 0.5f, 0})));
        ParityCase c = make("directional_light", "one directional light (w=0): ambient, diffuse and specular on a sphere", f);
        c.minCovered = 3000;
        cases.push_back(c);
    }
    {
        Frame f = baseFrame();
        Light l = positional({1.5f, 1.5f, 2});
        l.modelview = f.view;  // fixed in the world: specified after the camera
        f.lights[0] = l;
        f.draws.push_back(lit("ball", finish(geometry::sphere(1.0f, 32, 16, true)), shiny({0.6f, 0.2f, 0.2f})));
        f.draws.push_back(lit("floor", finish(geometry::box({4, 0.1f, 4})), shiny({0.3f, 0.3f, 0.35f}, 5), {Op::translate(0, -1.1, 0)}));
        ParityCase c = make("positional_light", "one positional light (w=1) set under the view matrix, sphere over a floor", f);
        c.minCovered = 3000;
        cases.push_back(c);
    }
    {
        Frame f = baseFrame();
        f.lightModel.localViewer = true;
        Light l = positional({-1, 1, 3});
        f.lights[0] = l;  // eye space: moves with the camera
        f.draws.push_back(lit("ball", finish(geometry::sphere(1.2f, 32, 16, true)), shiny({0.2f, 0.4f, 0.7f}, 60)));
        ParityCase c = make("local_viewer", "GL_LIGHT_MODEL_LOCAL_VIEWER: the half vector uses the real eye direction", f);
        c.minCovered = 3000;
        cases.push_back(c);
    }
    for (bool twoSide : {true, false}) {  // an open tube seen from above: its inside shows back faces
        Frame f = baseFrame();
        f.view = {Op::lookAt({0, 3.5, 3.5}, {0, 0, 0}, {0, 1, 0})};
        f.lightModel.twoSide = twoSide;
        f.lights[0] = directional({0.3f, 1, 0.5f});
        Draw d = lit("tube", finish(geometry::cylinder(1.0f, 1.2f, 32, false, true)), shiny({0.8f, 0.5f, 0.1f}), {Op::translate(0, -0.6, 0)});
        d.back = shiny({0.1f, 0.4f, 0.9f});
        f.draws.push_back(d);
        cases.push_back(make(twoSide ? "two_sided_lighting" : "one_sided_lighting",
                             twoSide ? "GL_LIGHT_MODEL_TWO_SIDE: back faces lit with the back material and flipped normal"
                                     : "two-sided off: back faces lit with the front material and the unflipped normal",
                             f));
        cases.back().minCovered = 2000;
    }
    {
        Frame f = baseFrame();
        f.lights[0] = directional({0.2f, 0.5f, 1});
        Material gold = shiny({0.75f, 0.6f, 0.2f}, 50);
        gold.emission = {0.1f, 0.05f, 0, 1};
        f.draws.push_back(lit("gold", finish(geometry::sphere(0.8f, 24, 12, true)), gold, {Op::translate(-0.9, 0, 0)}));
        f.draws.push_back(lit("plastic", finish(geometry::box({1.2f, 1.2f, 1.2f})), shiny({0.1f, 0.6f, 0.2f}, 8), {Op::translate(0.9, 0, 0), Op::rotate(35, 1, 1, 0)}));
        cases.push_back(make("two_materials", "two objects, each with its own glMaterialfv (one with emission)", f));
        cases.back().minCovered = 2000;
    }
    {   // root turns, child moves and turns, grandchild is scaled unevenly: GL_NORMALIZE needed.
        Frame f = baseFrame();
        f.lights[0] = directional({0.3f, 0.8f, 1});
        const auto cube = finish(geometry::box({0.8f, 0.8f, 0.8f}));
        Draw a = lit("root", cube, shiny({0.7f, 0.2f, 0.2f}));
        a.chain = {{"root", {Op::rotate(25, 0, 1, 0)}}};
        Draw b = lit("child", cube, shiny({0.2f, 0.7f, 0.2f}));
        b.chain = {a.chain[0], {"child", {Op::translate(1.2, 0.3, 0), Op::rotate(40, 0, 0, 1)}}};
        Draw c = lit("grandchild", cube, shiny({0.2f, 0.2f, 0.8f}));
        c.chain = {b.chain[0], b.chain[1], {"grandchild", {Op::translate(0.9, 0, 0), Op::scale(0.6, 1.4, 0.6)}}};
        for (Draw* d : {&a, &b, &c}) d->state.normalize = true;
        a.chain[0].ops.push_back(Op::translate(-1.2, 0, 0));
        b.chain[0] = a.chain[0];
        c.chain[0] = a.chain[0];
        f.draws = {a, b, c};
        cases.push_back(make("three_level_hierarchy", "glPushMatrix/glPopMatrix: a child and grandchild follow their parents; GL_NORMALIZE", f));
        cases.back().minCovered = 1500;
    }
    {   // Every GL submission path must give the same image; each against Vulkan.
        for (Submission s : {Submission::Immediate, Submission::ArrayElement, Submission::DrawArrays, Submission::DrawElements, Submission::BufferObject}) {
            Frame f = baseFrame();
            f.lights[0] = directional({0.3f, 0.6f, 1});
            Draw d = lit("cylinder", finish(geometry::cylinder(0.9f, 1.6f, 20, true, true)), shiny({0.6f, 0.6f, 0.2f}), {Op::translate(0, -0.8, 0), Op::rotate(20, 1, 0, 0)});
            d.submission = s;
            f.draws.push_back(d);
            std::string n = submissionName(s);
            for (char& ch : n) if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
            cases.push_back(make("submission_" + n, std::string("the same lit cylinder submitted by ") + submissionName(s), f));
            cases.back().minCovered = 1500;
        }
    }
    {   // Quads in GL's own mode, smooth and flat.
        Frame f = baseFrame();
        f.lights[0] = directional({0.3f, 0.6f, 1});
        Draw a = lit("smooth-quads", finish(geometry::box({1.2f, 1.2f, 1.2f}, Prim::Quads)), shiny({0.8f, 0.3f, 0.1f}), {Op::translate(-0.9, 0, 0), Op::rotate(30, 1, 1, 0)});
        Draw b = a;
        b.name = "flat-quads";
        b.state.shadeModel = ShadeModel::Flat;
        b.chain = {{"flat-quads", {Op::translate(0.9, 0, 0), Op::rotate(-30, 1, 1, 0)}}};
        f.draws = {a, b};
        cases.push_back(make("quads", "GL_QUADS smooth and flat (llvmpipe's own diagonal per path)", f));
        cases.back().minCovered = 1500;
    }
    {   // Viewport offset and a non-default depth range.
        Frame f = baseFrame();
        f.viewport = {12, 8, 64, 48};
        f.depthNear = 0.2;
        f.depthFar = 0.7;
        f.projection = {Op::frustum(-0.6, 0.6, -0.45, 0.45, 1, 10)};
        f.lights[0] = directional({0, 0.5f, 1});
        f.draws.push_back(lit("ball", finish(geometry::sphere(1.0f, 24, 12, true)), shiny({0.4f, 0.6f, 0.3f})));
        cases.push_back(make("viewport_depth_range", "glViewport(12,8,64,48) and glDepthRange(0.2,0.7) with glFrustum", f));
        cases.back().minCovered = 300;
    }
    {   // The demo scene at several moments.
        const Scene fan = deskFan();
        for (double t : {0.0, 1.3, 2.7, 5.1}) {
            Frame f = evaluate(fan, t, {}, 160, 160);
            char name[32];
            std::snprintf(name, sizeof name, "desk_fan_t%02d", int(t * 10));
            cases.push_back(make(name, "the demo desk fan at t = " + std::to_string(t).substr(0, 3) + " s", f));
            cases.back().minCovered = 3000;
        }
    }
    return cases;
}

}  // namespace lockstep::tests
